#pragma once
#include <string>

namespace rotorsim::fmu {

// The resources/ folder as a plain path from the fmuResourceLocation URI an importer passes:
// "file:///abs/path", "file:/abs/path" and "file://localhost/abs/path", percent-encoded or not,
// with or without a trailing slash (importers differ). Returns "" for an empty or null URI;
// throws std::invalid_argument for another scheme or a relative path.
std::string resource_path_from_uri(const char* uri);

}  // namespace rotorsim::fmu
