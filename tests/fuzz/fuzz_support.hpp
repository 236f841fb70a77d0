#pragma once
// Shared by the fuzz targets: a private scratch folder per fuzz process (mkdtemp, removed at
// exit) for the parsers that only take a path, and the schema location.
#include <cstddef>
#include <cstdint>
#include <string>

namespace rotorsim::fuzz {

// The process's scratch folder (created on first use, removed with everything in it at exit).
const std::string& scratch_dir();
// Writes `size` bytes to `path` (truncating); aborts on I/O failure (not a finding of the parser).
void write_file(const std::string& path, const std::uint8_t* data, std::size_t size);
void write_file(const std::string& path, const std::string& text);
// master/schemas of the source tree; also exported as ROTORSIM_SCHEMA_DIR for schema_dir().
std::string schema_dir();

}  // namespace rotorsim::fuzz
