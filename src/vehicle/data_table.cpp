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
// #295, fixed by PR #305 after 3.3.0: "return false"), and the parser asks it about characters in
// many places (after a value, in keys, while scanning ahead over a bare value, after a backslash
// in a multi-line string). Found by tests/fuzz/fuzz_vehicle_data (UBSan: "execution reached an
// unreachable program point"). The shield below gives toml++ those characters as stand-ins it
// handles (U+F0000 + c: private use, plane 15, never whitespace), so it behaves as the fixed
// version does, and maps string values and error messages back: comments and strings keep
// holding any character. Input that could make a stand-in ambiguous (plane-15 characters or
// \U000F escapes) is refused, and so are keys holding such a character (none is ever looked up).
constexpr char32_t kStandInBase = 0xF0000;

bool toml_3_3_unreachable(char32_t c) {  // the function's own tests, up to its unreachable default
    if (c < 0xA0 || c > 0xFEFF) return false;
    const auto block = (static_cast<std::uint64_t>(c) - 0xA0u) / 0x3FAu;
    if ((std::uint64_t{1} << block) & 0x7FFFFFFFFFFFF75Eu) return false;
    if (c == 0xA0 || c == 0x3000 || c == 0xFEFF) return false;
    return block != 5 && block != 7;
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

void append_utf8(std::string& out, char32_t c) {
    if (c < 0x80) {
        out += static_cast<char>(c);
    } else if (c < 0x800) {
        out += static_cast<char>(0xC0 | (c >> 6));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        out += static_cast<char>(0xE0 | (c >> 12));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (c >> 18));
        out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    }
}

bool is_stand_in(char32_t c) { return c >= kStandInBase && toml_3_3_unreachable(c - kStandInBase); }

// The text with every character toml++ 3.3.0 cannot take replaced by its stand-in (lines and
// columns unchanged); empty when there is none. Malformed UTF-8 is copied as it is (toml++
// reports it and parses no further).
std::string shield(std::string_view t, const std::string& source) {
    std::string out;
    int line = 1;
    for (std::size_t i = 0; i < t.size();) {
        const std::size_t at = i;
        char32_t c = 0;
        if (!next_char(t, i, c)) {
            if (!out.empty()) out.append(t.substr(at));
            return out;
        }
        if (c == '\n') ++line;
        if ((c >= kStandInBase && c < kStandInBase + 0x10000) ||
            (c == '\\' && (t.substr(i, 5) == "U000F" || t.substr(i, 5) == "U000f")))
            throw model::ModelError(source + ":" + std::to_string(line) +
                                    ": plane-15 private-use characters are not supported in vehicle data");
        if (toml_3_3_unreachable(c)) {
            if (out.empty()) out.assign(t.substr(0, at));
            append_utf8(out, kStandInBase + c);
        } else if (!out.empty()) {
            out.append(t.substr(at, i - at));
        }
    }
    return out;
}

bool has_stand_in(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        char32_t c = 0;
        if (!next_char(s, i, c)) return false;
        if (is_stand_in(c)) return true;
    }
    return false;
}

std::string unshield(std::string_view s) {
    if (!has_stand_in(s)) return std::string(s);
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t at = i;
        char32_t c = 0;
        if (!next_char(s, i, c)) {
            out.append(s.substr(at));
            break;
        }
        if (is_stand_in(c)) append_utf8(out, c - kStandInBase);
        else out.append(s.substr(at, i - at));
    }
    return out;
}

void unshield(toml::node& n, const std::string& source) {
    if (auto* t = n.as_table()) {
        for (auto&& [k, v] : *t) {
            if (has_stand_in(k.str()))
                throw model::ModelError(source + ":" + std::to_string(k.source().begin.line) + ": key \"" +
                                        unshield(k.str()) + "\": characters like these are not supported in keys");
            unshield(v, source);
        }
    } else if (auto* a = n.as_array()) {
        for (auto& e : *a) unshield(e, source);
    } else if (auto* str = n.as_string()) {
        str->get() = unshield(str->get());
    }
}

}  // namespace

DataTable::DataTable(std::string_view text, std::string source) : source_(std::move(source)) {
    const std::string shielded = shield(text, source_);  // see toml_3_3_unreachable
    try {
        root_ = new toml::table(toml::parse(shielded.empty() ? text : std::string_view(shielded), source_));
    } catch (const toml::parse_error& e) {
        const auto& where = e.source().begin;
        throw model::ModelError(source_ + ":" + std::to_string(where.line) + ": " + unshield(e.description()));
    }
    if (!shielded.empty()) {
        try {
            unshield(*root_, source_);
        } catch (...) {
            delete root_;
            throw;
        }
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
