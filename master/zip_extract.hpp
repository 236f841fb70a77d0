#pragma once
// Extraction of an untrusted zip (.fmu, .ssp) into a folder the caller owns. Refuses every entry
// that could land outside that folder (absolute names, "..", backslashes, symlinks), encrypted
// or non-store/deflate entries, and archives that decompress to more than a size or entry cap
// (the actual bytes written are counted: the sizes in the zip headers are not trusted).
#include <cstdint>
#include <string>
#include <vector>

namespace rotorsim::master {

struct ZipLimits {
    std::uint64_t max_total_bytes = 4ull << 30;  // 4 GiB: far above any FMU we know, far below a zip bomb
    std::uint64_t max_entries = 100000;
};

// Extracts `zip_path` into the existing, empty folder `dest`. Returns the entry names extracted.
// Throws InputError "<display>: <entry>: <what>" (display names the archive in messages).
std::vector<std::string> extract_zip(const std::string& zip_path, const std::string& dest, const std::string& display,
                                     const ZipLimits& limits = {});

// The check applied to each entry name; exposed for unit tests. Returns "" if acceptable,
// otherwise why not.
std::string unsafe_entry_reason(const std::string& name);

}  // namespace rotorsim::master
