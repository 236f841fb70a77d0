#include "vehicle/data_table.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>

#include <toml++/toml.h>

#include "model/model.hpp"

namespace rotorsim::vehicle {

namespace {

// toml++ 3.3.0 (Debian 12) has undefined behaviour on some non-ASCII input: its
// is_non_ascii_horizontal_whitespace() reaches __builtin_unreachable() for U+00A1..U+0499,
// U+2C5E..U+3057 (but U+3000) and U+FB26..U+FEFE (upstream marzer/tomlplusplus issues #190 and
// #295, fixed by PR #305 after 3.3.0), and the parser asks it about every character outside
// strings and comments, after a backslash in a multi-line basic string and after a line-ending
// backslash. Found by tests/fuzz/fuzz_vehicle_data (UBSan: "execution reached an unreachable
// program point"). So before toml++ sees the text, non-ASCII characters are refused in those
// places (outside strings and comments TOML allows none anyway; a backslash escape is ASCII), and
// the few toml++ cannot skip after a line-ending backslash are refused too. Comments and strings
// may hold any character, as before. Scanning stops at the first malformed UTF-8 (toml++ reports
// it and parses no further).
bool toml_3_3_unreachable(char32_t c) {  // the function's own tests, up to its unreachable default
    if (c < 0xA0 || c > 0xFEFF) return false;
    const auto block = (static_cast<std::uint64_t>(c) - 0xA0u) / 0x3FAu;
    if ((std::uint64_t{1} << block) & 0x7FFFFFFFFFFFF75Eu) return false;
    if (c == 0xA0 || c == 0x3000 || c == 0xFEFF) return false;
    return block != 5 && block != 7;
}

// toml++'s horizontal whitespace (it skips these after a line-ending backslash).
bool toml_horizontal_whitespace(char32_t c) {
    return c == ' ' || c == '\t' || c == 0xA0 || c == 0x1680 || c == 0x180E || (c >= 0x2000 && c <= 0x200B) ||
           c == 0x202F || c == 0x205F || c == 0x2060 || c == 0x3000 || c == 0xFEFF;
}

// Decodes the UTF-8 character at `i` (advancing `i`); false at malformed or truncated input.
bool next_char(std::string_view t, std::size_t& i, char32_t& c) {
    const auto b = static_cast<unsigned char>(t[i]);
    const int n = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + static_cast<std::size_t>(n) > t.size()) return false;
    c = n == 1 ? b : n == 2 ? (b & 0x1F) : n == 3 ? (b & 0x0F) : (b & 0x07);
    for (int k = 1; k < n; ++k) {
        const auto x = static_cast<unsigned char>(t[i + static_cast<std::size_t>(k)]);
        if ((x >> 6) != 0x2) return false;
        c = (c << 6) | (x & 0x3F);
    }
    i += static_cast<std::size_t>(n);
    return true;
}

// Throws ModelError "<source>:<line>: ..." where toml++ 3.3.0 would hit its undefined behaviour.
void refuse_toml_3_3_undefined_input(std::string_view t, const std::string& source) {
    enum class In { other, comment, basic, literal, ml_basic, ml_literal } in = In::other;
    int line = 1;
    bool after_backslash = false, skipping = false;  // ml_basic: escape / line-ending backslash
    auto fail = [&](char32_t c, const char* where) {
        char hex[16];
        std::snprintf(hex, sizeof hex, "U+%04X", static_cast<unsigned>(c));
        throw model::ModelError(source + ":" + std::to_string(line) + ": character " + hex + " " + where);
    };
    auto starts = [&](std::size_t i, std::string_view s) { return t.substr(i, s.size()) == s; };
    std::size_t i = starts(0, "\xEF\xBB\xBF") ? 3 : 0;  // a UTF-8 byte order mark, which toml++ skips
    while (i < t.size()) {
        const std::size_t at = i;
        char32_t c = 0;
        if (!next_char(t, i, c)) return;
        if (c == '\n') ++line;
        switch (in) {
        case In::other:
            if (c >= 0x80) fail(c, "outside a string or comment (TOML allows only ASCII there)");
            if (c == '#') in = In::comment;
            else if (c == '"') in = starts(at, "\"\"\"") ? (i = at + 3, In::ml_basic) : In::basic;
            else if (c == '\'') in = starts(at, "'''") ? (i = at + 3, In::ml_literal) : In::literal;
            break;
        case In::comment:
            if (c == '\n') in = In::other;
            break;
        case In::basic:
            if (c == '\\' && i < t.size()) ++i;  // an escape: the next byte is ASCII or toml++ refuses it
            else if (c == '"' || c == '\n') in = In::other;
            break;
        case In::literal:
            if (c == '\'' || c == '\n') in = In::other;
            break;
        case In::ml_basic:
            if (after_backslash) {
                after_backslash = false;
                if (c >= 0x80) fail(c, "after a backslash (not an escape sequence)");
                skipping = c == ' ' || c == '\t' || c == '\r' || c == '\n';
            } else if (skipping) {
                if (c == '\r' || c == '\n' || toml_horizontal_whitespace(c)) break;  // what toml++ skips
                skipping = false;
                if (toml_3_3_unreachable(c))
                    fail(c, "right after a line-ending backslash (not supported by toml++ 3.3)");
                if (c == '\\') after_backslash = true;
                else if (starts(at, "\"\"\"")) i = at + 3, in = In::other;
            } else if (c == '\\') {
                after_backslash = true;
            } else if (starts(at, "\"\"\"")) {
                i = at + 3;
                while (i < t.size() && t[i] == '"' && i < at + 5) ++i;  // up to two quotes of the content
                in = In::other;
            }
            break;
        case In::ml_literal:
            if (starts(at, "'''")) {
                i = at + 3;
                while (i < t.size() && t[i] == '\'' && i < at + 5) ++i;
                in = In::other;
            }
            break;
        }
    }
}

}  // namespace

DataTable::DataTable(std::string_view text, std::string source) : source_(std::move(source)) {
    refuse_toml_3_3_undefined_input(text, source_);
    try {
        root_ = new toml::table(toml::parse(text, source_));
    } catch (const toml::parse_error& e) {
        const auto& where = e.source().begin;
        throw model::ModelError(source_ + ":" + std::to_string(where.line) + ": " + std::string(e.description()));
    }
}

DataTable::~DataTable() { delete root_; }

void DataTable::fail(const std::string& key, const std::string& what) const {
    throw model::ModelError(source_ + ": " + key + ": " + what);
}

bool DataTable::has(const std::string& key) const { return static_cast<bool>(root_->at_path(key)); }

double DataTable::number(const std::string& key) const {
    const auto node = root_->at_path(key);
    if (!node) fail(key, "missing");
    if (auto v = node.value<double>()) {
        if (!std::isfinite(*v)) fail(key, "not finite");
        return *v;
    }
    fail(key, "not a number");
}

double DataTable::angle(const std::string& key_deg) const { return number(key_deg) * std::numbers::pi / 180.0; }

int DataTable::integer(const std::string& key) const {
    const auto node = root_->at_path(key);
    if (!node) fail(key, "missing");
    if (auto v = node.value_exact<int64_t>()) {
        // TOML integers are 64-bit: a value outside int must be an error, not silently wrapped
        // (blades = 4294967299 would otherwise read as 3 and pass every range check).
        if (*v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max())
            fail(key, "out of range (" + std::to_string(*v) + ")");
        return static_cast<int>(*v);
    }
    fail(key, "not an integer");
}

std::string DataTable::text(const std::string& key) const {
    const auto node = root_->at_path(key);
    if (!node) fail(key, "missing");
    if (auto v = node.value<std::string>()) return *v;
    fail(key, "not a string");
}

std::vector<double> DataTable::numbers(const std::string& key) const {
    const auto node = root_->at_path(key);
    if (!node) fail(key, "missing");
    const toml::array* a = node.as_array();
    if (!a) fail(key, "not an array");
    std::vector<double> out;
    for (const auto& e : *a) {
        auto v = e.value<double>();
        if (!v || !std::isfinite(*v)) fail(key, "holds a non-number");
        out.push_back(*v);
    }
    return out;
}

Eigen::Vector3d DataTable::vector3(const std::string& key) const {
    const auto v = numbers(key);
    if (v.size() != 3) fail(key, "needs 3 numbers (x, y, z)");
    return {v[0], v[1], v[2]};
}

std::vector<Eigen::Vector3d> DataTable::vectors3(const std::string& key) const {
    const auto node = root_->at_path(key);
    if (!node) fail(key, "missing");
    const toml::array* a = node.as_array();
    if (!a) fail(key, "not an array");
    std::vector<Eigen::Vector3d> out;
    for (const auto& e : *a) {
        const toml::array* p = e.as_array();
        if (!p || p->size() != 3) fail(key, "needs [x, y, z] entries");
        Eigen::Vector3d v;
        for (int i = 0; i < 3; ++i) {
            auto x = (*p)[static_cast<std::size_t>(i)].value<double>();
            // nan/inf are refused as in numbers(), so the message names the key (fuzzing contract).
            if (!x || !std::isfinite(*x)) fail(key, "holds a non-number");
            v[i] = *x;
        }
        out.push_back(v);
    }
    return out;
}

}  // namespace rotorsim::vehicle
