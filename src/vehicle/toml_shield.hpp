#pragma once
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
#include <string>
#include <string_view>

namespace rotorsim::vehicle {

// `text` with every character toml++ 3.3.0 cannot take replaced by its stand-in (lines and columns
// unchanged); empty when there is none. Throws model::ModelError "<source>:<line>: ..." for input
// that could make a stand-in ambiguous.
std::string shield_toml_text(std::string_view text, const std::string& source);
// Whether `s` (a parsed key, string value or message) holds a stand-in.
bool has_toml_stand_in(std::string_view s);
// `s` with every stand-in mapped back to its character.
std::string unshield_toml_text(std::string_view s);

}  // namespace rotorsim::vehicle
