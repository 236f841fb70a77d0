#pragma once
// One private working folder per run (mkdtemp under $TMPDIR, mode 0700), removed with everything
// in it when the run ends, also when it ends by an exception. FMUs and SSP archives are
// extracted only below it, so a run leaves nothing behind. It also carries the run's extraction
// budget, since everything extracted in a run lands in this one folder.
#include <string>

#include "master/zip_extract.hpp"

namespace rotorsim::master {

class TempDir {
public:
    explicit TempDir(const ZipLimits& limits = {});  // throws std::runtime_error if mkdtemp fails
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::string& path() const { return path_; }
    // A fresh, empty subfolder (e.g. one per FMU, so two components never share files or a
    // dlopen handle even when they use the same .fmu).
    std::string make_subdir(const std::string& hint);
    // Every archive extracted for this run spends from this one budget.
    ExtractionBudget& budget() { return budget_; }

private:
    std::string path_;
    int counter_ = 0;
    ExtractionBudget budget_;
};

// Removes `path` recursively without following symlinks (rm -rf semantics, never outside it).
void remove_tree(const std::string& path);

}  // namespace rotorsim::master
