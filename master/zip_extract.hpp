#pragma once
// Extraction of an untrusted zip (.fmu, .ssp) into a folder the caller owns. Refuses every entry
// that could land outside that folder (absolute names, "..", backslashes, symlinks and other
// special files), encrypted or non-store/deflate entries, and archives that would take the run
// over its extraction budget.
//
// The budget belongs to the whole run, not to one archive: an .ssp whose components all use one
// large FMU extracts it once per component, and every extraction counts. It is enforced twice:
// before anything is written, from the sizes the zip's central directory declares (so an honest
// zip bomb writes nothing), and while writing, by counting the bytes actually written and refusing
// an entry that expands beyond its declared size (so a lying one writes at most one buffer more).
#include <cstdint>
#include <string>
#include <vector>

namespace rotorsim::master {

struct ZipLimits {
    std::uint64_t max_total_bytes = 4ull << 30;  // 4 GiB: far above any FMU we know, far below a zip bomb
    std::uint64_t max_entries = 100000;
};

// What a run may still extract; shared by every extraction of the run (TempDir owns one).
class ExtractionBudget {
public:
    explicit ExtractionBudget(const ZipLimits& limits = {}) : limits_(limits) {}
    const ZipLimits& limits() const { return limits_; }
    std::uint64_t bytes_used() const { return bytes_; }
    std::uint64_t entries_used() const { return entries_; }
    std::uint64_t bytes_left() const { return limits_.max_total_bytes - bytes_; }
    std::uint64_t entries_left() const { return limits_.max_entries - entries_; }
    void spend_bytes(std::uint64_t n) { bytes_ += n; }      // callers check bytes_left() first
    void spend_entries(std::uint64_t n) { entries_ += n; }  // callers check entries_left() first

private:
    ZipLimits limits_;
    std::uint64_t bytes_ = 0, entries_ = 0;
};

// Extracts `zip_path` into the existing, empty folder `dest`, spending from `budget`. Returns the
// entry names extracted. Throws InputError "<display>: <entry>: <what>" (display names the
// archive in messages). What a refused archive wrote is left for the caller's folder cleanup.
std::vector<std::string> extract_zip(const std::string& zip_path, const std::string& dest, const std::string& display,
                                     ExtractionBudget& budget);
// The same with a budget of its own (one archive alone).
std::vector<std::string> extract_zip(const std::string& zip_path, const std::string& dest, const std::string& display,
                                     const ZipLimits& limits = {});

// The check applied to each entry name; exposed for unit tests. Returns "" if acceptable,
// otherwise why not.
std::string unsafe_entry_reason(const std::string& name);

// The check applied to an entry's Unix mode (external attributes >> 16, when the entry was made on
// Unix); exposed for unit tests. An entry with permission bits but no file-type bits (Python's
// zipfile.writestr and several FMU exporters write those) is a regular file, or a folder when its
// name ends in '/', as for unzip, FMPy and fmusim. Returns "" if acceptable, otherwise why not.
std::string unsafe_mode_reason(std::uint32_t unix_mode);

// "4 GiB", "1.5 MiB", "512 bytes": sizes in messages.
std::string describe_bytes(std::uint64_t n);

}  // namespace rotorsim::master
