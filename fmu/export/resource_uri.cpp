#include "export/resource_uri.hpp"

#include <stdexcept>

namespace rotorsim::fmu {

namespace {
int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}
std::string percent_decode(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '%') {
            out += s[i];
            continue;
        }
        const int hi = i + 1 < s.size() ? hex_value(s[i + 1]) : -1;
        const int lo = i + 2 < s.size() ? hex_value(s[i + 2]) : -1;
        if (hi < 0 || lo < 0) throw std::invalid_argument("bad percent-encoding in resource URI '" + s + "'");
        out += static_cast<char>(hi * 16 + lo);
        i += 2;
    }
    return out;
}
}  // namespace

std::string resource_path_from_uri(const char* uri) {
    if (!uri || !*uri) return {};
    std::string s(uri);
    const std::string scheme = "file:";
    if (s.compare(0, scheme.size(), scheme) != 0)
        throw std::invalid_argument("resource location '" + s + "' is not a file: URI");
    std::string rest = s.substr(scheme.size());
    if (rest.compare(0, 2, "//") == 0) {  // authority present: empty or localhost
        rest = rest.substr(2);
        const auto slash = rest.find('/');
        const std::string host = rest.substr(0, slash);
        if (!host.empty() && host != "localhost")
            throw std::invalid_argument("resource location '" + s + "' names a remote host");
        rest = slash == std::string::npos ? "/" : rest.substr(slash);
    }
    std::string path = percent_decode(rest);
    if (path.empty() || path[0] != '/')
        throw std::invalid_argument("resource location '" + s + "' is not an absolute path");
    while (path.size() > 1 && path.back() == '/') path.pop_back();
    return path;
}

}  // namespace rotorsim::fmu
