#pragma once
// A small arithmetic and logical expression over named values, for the sweep's metrics
// ("hypot(heli.north - ship.spot_position_north, heli.east - ship.spot_position_east)") and its
// pass criterion ("td_error < 2 and td_sink < 1.5"). Names are result columns or metric names:
// letters, digits, '_', '.', '[', ']' and ',' inside brackets (FMI array names like x[1,2]),
// starting with a letter or '_'; a name that is not that can be written between backquotes.
// Grammar, loosest first: or / and / not / comparison (< <= > >= == !=) / + - / * / /
// unary - / power (^, right-associative) / primary (number, name, function call, parentheses).
// Functions: abs sqrt exp log sin cos tan atan2 hypot min max deg (rad -> deg) rad (deg -> rad)
// and isnan. Truth values are 1 and 0; any non-zero, non-NaN value is true; NaN compares false.
#include <string>
#include <vector>

namespace rotorsim::master::sweep {

class Expression {
public:
    // Throws InputError "<where>: <text>: <what> at column N".
    static Expression parse(const std::string& text, const std::string& where);

    // The names it reads, each once, in order of first appearance.
    const std::vector<std::string>& names() const { return names_; }
    // values[i] is the value of names()[i].
    double evaluate(const double* values) const;
    const std::string& text() const { return text_; }

private:
    enum class Op : unsigned char {
        Number, Name, Neg, Not, Add, Sub, Mul, Div, Pow, Lt, Le, Gt, Ge, Eq, Ne, And, Or, Call1, Call2
    };
    struct Node {
        Op op;
        double number = 0;  // Number
        int index = 0;      // Name: index into names_; Call1/Call2: function id
    };
    friend class ExpressionParser;
    std::string text_;
    std::vector<std::string> names_;
    std::vector<Node> program_;  // postfix
};

}  // namespace rotorsim::master::sweep
