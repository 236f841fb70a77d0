#include "vehicle/toml_shield.hpp"

#include <cstdint>

#include "model/model.hpp"

namespace rotorsim::vehicle {
namespace {

// The stand-in of character c is U+F0000 + c (private use, plane 15, never whitespace).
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
}  // namespace

std::string shield_toml_text(std::string_view t, const std::string& source) {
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

bool has_toml_stand_in(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        char32_t c = 0;
        if (!next_char(s, i, c)) return false;
        if (is_stand_in(c)) return true;
    }
    return false;
}

std::string unshield_toml_text(std::string_view s) {
    if (!has_toml_stand_in(s)) return std::string(s);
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

}  // namespace rotorsim::vehicle
