#include "master/sweep/expression.hpp"

#include <cctype>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "master/lexical.hpp"
#include "master/model_description.hpp"  // InputError

namespace rotorsim::master::sweep {

namespace {

struct Function {
    const char* name;
    int arity;
    double (*f1)(double);
    double (*f2)(double, double);
};

double deg(double x) { return x * (180.0 / M_PI); }
double rad(double x) { return x * (M_PI / 180.0); }
double is_nan(double x) { return std::isnan(x) ? 1.0 : 0.0; }
double absolute(double x) { return std::fabs(x); }
double square_root(double x) { return std::sqrt(x); }
double exponential(double x) { return std::exp(x); }
double logarithm(double x) { return std::log(x); }
double sine(double x) { return std::sin(x); }
double cosine(double x) { return std::cos(x); }
double tangent(double x) { return std::tan(x); }
double arctangent2(double y, double x) { return std::atan2(y, x); }
double hypotenuse(double a, double b) { return std::hypot(a, b); }
// min/max of NaN and x is NaN: an undefined metric must not vanish inside a min().
double minimum(double a, double b) { return std::isnan(a) || std::isnan(b) ? NAN : std::fmin(a, b); }
double maximum(double a, double b) { return std::isnan(a) || std::isnan(b) ? NAN : std::fmax(a, b); }

const Function kFunctions[] = {
    {"abs", 1, absolute, nullptr},    {"sqrt", 1, square_root, nullptr}, {"exp", 1, exponential, nullptr},
    {"log", 1, logarithm, nullptr},   {"sin", 1, sine, nullptr},         {"cos", 1, cosine, nullptr},
    {"tan", 1, tangent, nullptr},     {"deg", 1, deg, nullptr},          {"rad", 1, rad, nullptr},
    {"isnan", 1, is_nan, nullptr},    {"atan2", 2, nullptr, arctangent2}, {"hypot", 2, nullptr, hypotenuse},
    {"min", 2, nullptr, minimum},     {"max", 2, nullptr, maximum},
};

bool truth(double x) { return x != 0 && !std::isnan(x); }

}  // namespace

// Recursive descent straight into postfix code.
class ExpressionParser {
public:
    ExpressionParser(Expression& e, const std::string& where) : e_(e), s_(e.text_), where_(where) {}

    void parse() {
        skip_space();
        if (pos_ == s_.size()) fail("empty expression");
        parse_or();
        skip_space();
        if (pos_ != s_.size()) fail(fmt::format("unexpected '{}'", s_[pos_]));
    }

private:
    using Op = Expression::Op;

    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(fmt::format("{}: \"{}\": {} at column {}", where_, s_, what, pos_ + 1));
    }
    void emit(Op op, double number = 0, int index = 0) { e_.program_.push_back({op, number, index}); }
    void skip_space() {
        while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    }
    bool word(const char* w) {  // a keyword followed by a non-name character
        skip_space();
        std::size_t n = std::strlen(w);
        if (s_.compare(pos_, n, w) != 0) return false;
        if (pos_ + n < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_ + n])) || s_[pos_ + n] == '_'))
            return false;
        pos_ += n;
        return true;
    }
    bool symbol(const char* sym) {
        skip_space();
        std::size_t n = std::strlen(sym);
        if (s_.compare(pos_, n, sym) != 0) return false;
        pos_ += n;
        return true;
    }

    void parse_or() {
        parse_and();
        while (word("or") || symbol("||")) {
            parse_and();
            emit(Op::Or);
        }
    }
    void parse_and() {
        parse_not();
        while (word("and") || symbol("&&")) {
            parse_not();
            emit(Op::And);
        }
    }
    void parse_not() {
        skip_space();
        if (word("not") || (pos_ + 1 < s_.size() && s_[pos_] == '!' && s_[pos_ + 1] != '=' && symbol("!"))) {
            parse_not();
            emit(Op::Not);
            return;
        }
        parse_comparison();
    }
    void parse_comparison() {
        parse_sum();
        static const std::pair<const char*, Op> ops[] = {{"<=", Op::Le}, {">=", Op::Ge}, {"==", Op::Eq},
                                                         {"!=", Op::Ne}, {"<", Op::Lt},  {">", Op::Gt}};
        for (const auto& [sym, op] : ops)
            if (symbol(sym)) {
                parse_sum();
                emit(op);
                return;  // a < b < c is not meaningful: refused by the trailing-text check
            }
    }
    void parse_sum() {
        parse_product();
        for (;;) {
            if (symbol("+")) {
                parse_product();
                emit(Op::Add);
            } else if (symbol("-")) {
                parse_product();
                emit(Op::Sub);
            } else {
                return;
            }
        }
    }
    void parse_product() {
        parse_unary();
        for (;;) {
            if (symbol("*")) {
                parse_unary();
                emit(Op::Mul);
            } else if (symbol("/")) {
                parse_unary();
                emit(Op::Div);
            } else {
                return;
            }
        }
    }
    void parse_unary() {
        if (symbol("-")) {
            parse_unary();
            emit(Op::Neg);
            return;
        }
        if (symbol("+")) {
            parse_unary();
            return;
        }
        parse_power();
    }
    void parse_power() {
        parse_primary();
        if (symbol("^")) {
            parse_unary();  // right-associative; -x^2 is -(x^2), 2^-1 allowed
            emit(Op::Pow);
        }
    }
    void parse_primary() {
        skip_space();
        if (pos_ == s_.size()) fail("expression ends too early");
        char c = s_[pos_];
        if (symbol("(")) {
            parse_or();
            if (!symbol(")")) fail("missing ')'");
            return;
        }
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return parse_number();
        if (c == '`') {
            std::size_t end = s_.find('`', pos_ + 1);
            if (end == std::string::npos) fail("missing closing '`'");
            std::string name = s_.substr(pos_ + 1, end - pos_ - 1);
            if (name.empty()) fail("empty name");
            pos_ = end + 1;
            return emit_name(name);
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            std::size_t start = pos_;
            int depth = 0;
            while (pos_ < s_.size()) {
                char d = s_[pos_];
                if (std::isalnum(static_cast<unsigned char>(d)) || d == '_' || d == '.') ++pos_;
                else if (d == '[') ++depth, ++pos_;
                else if (d == ']' && depth > 0) --depth, ++pos_;
                else if (d == ',' && depth > 0) ++pos_;
                else break;
            }
            if (depth != 0) fail("missing ']' in a name");
            std::string name = s_.substr(start, pos_ - start);
            skip_space();
            if (pos_ < s_.size() && s_[pos_] == '(') return parse_call(name);
            return emit_name(name);
        }
        fail(fmt::format("unexpected '{}'", c));
    }
    void parse_number() {
        std::size_t start = pos_;
        while (pos_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.')) ++pos_;
        if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
            std::size_t save = pos_++;
            if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
            if (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
                while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
            } else {
                pos_ = save;
            }
        }
        auto v = parse_xs_double(std::string_view(s_).substr(start, pos_ - start));
        if (!v) {
            pos_ = start;
            fail("not a number");
        }
        emit(Op::Number, *v);
    }
    void parse_call(const std::string& name) {
        const Function* fn = nullptr;
        int id = 0;
        for (const auto& f : kFunctions) {
            if (name == f.name) {
                fn = &f;
                break;
            }
            ++id;
        }
        if (!fn) fail(fmt::format("unknown function {}", name));
        symbol("(");
        parse_or();
        for (int k = 1; k < fn->arity; ++k) {
            if (!symbol(",")) fail(fmt::format("{} takes {} arguments", name, fn->arity));
            parse_or();
        }
        if (!symbol(")")) fail(fmt::format("{} takes {} argument{}; missing ')'", name, fn->arity, fn->arity > 1 ? "s" : ""));
        emit(fn->arity == 1 ? Op::Call1 : Op::Call2, 0, id);
    }
    void emit_name(const std::string& name) {
        for (std::size_t i = 0; i < e_.names_.size(); ++i)
            if (e_.names_[i] == name) return emit(Op::Name, 0, static_cast<int>(i));
        e_.names_.push_back(name);
        emit(Op::Name, 0, static_cast<int>(e_.names_.size() - 1));
    }

    Expression& e_;
    const std::string& s_;
    const std::string& where_;
    std::size_t pos_ = 0;
};

Expression Expression::parse(const std::string& text, const std::string& where) {
    Expression e;
    e.text_ = text;
    ExpressionParser(e, where).parse();
    return e;
}

double Expression::evaluate(const double* values) const {
    double stack[64];
    stack[0] = NAN;  // a parsed expression always leaves one value; this only quiets the compiler
    std::vector<double> big;  // only for an expression nested deeper than 64 operands
    double* st = stack;
    if (program_.size() > 64) {
        big.resize(program_.size());
        st = big.data();
    }
    int sp = 0;
    for (const Node& n : program_) {
        switch (n.op) {
        case Op::Number: st[sp++] = n.number; break;
        case Op::Name: st[sp++] = values[n.index]; break;
        case Op::Neg: st[sp - 1] = -st[sp - 1]; break;
        case Op::Not: st[sp - 1] = truth(st[sp - 1]) ? 0.0 : 1.0; break;
        case Op::Call1: st[sp - 1] = kFunctions[n.index].f1(st[sp - 1]); break;
        default: {
            double b = st[--sp], a = st[sp - 1], r = 0;
            switch (n.op) {
            case Op::Add: r = a + b; break;
            case Op::Sub: r = a - b; break;
            case Op::Mul: r = a * b; break;
            case Op::Div: r = a / b; break;
            case Op::Pow: r = std::pow(a, b); break;
            case Op::Lt: r = a < b; break;
            case Op::Le: r = a <= b; break;
            case Op::Gt: r = a > b; break;
            case Op::Ge: r = a >= b; break;
            case Op::Eq: r = a == b; break;
            case Op::Ne: r = a < b || a > b; break;  // NaN compares false here too
            case Op::And: r = truth(a) && truth(b); break;
            case Op::Or: r = truth(a) || truth(b); break;
            case Op::Call2: r = kFunctions[n.index].f2(a, b); break;
            default: break;
            }
            st[sp - 1] = r;
        }
        }
    }
    return st[0];
}

}  // namespace rotorsim::master::sweep
