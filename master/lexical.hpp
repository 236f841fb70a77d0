#pragma once
// Locale-independent parsing of the XSD lexical forms used by FMI and SSP attributes (xs:double,
// xs:int, xs:boolean), shared by the XML readers and the --set option. strtod would follow the
// C locale and accept hex floats and "inf", which the schemas do not.
#include <optional>
#include <string_view>

namespace rotorsim::master {

std::optional<double> parse_xs_double(std::string_view s);
std::optional<int> parse_xs_int(std::string_view s);
std::optional<bool> parse_xs_boolean(std::string_view s);
std::optional<unsigned long> parse_xs_unsigned(std::string_view s);

}  // namespace rotorsim::master
