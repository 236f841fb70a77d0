#pragma once
// One private working folder per run (mkdtemp under $TMPDIR, mode 0700), removed with everything
// in it when the run ends, also when it ends by an exception. FMUs and SSP archives are
// extracted only below it, so a run leaves nothing behind.
#include <string>

namespace rotorsim::master {

class TempDir {
public:
    TempDir();  // throws std::runtime_error if mkdtemp fails
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::string& path() const { return path_; }
    // A fresh, empty subfolder (e.g. one per FMU, so two components never share files or a
    // dlopen handle even when they use the same .fmu).
    std::string make_subdir(const std::string& hint);

private:
    std::string path_;
    int counter_ = 0;
};

// Removes `path` recursively without following symlinks (rm -rf semantics, never outside it).
void remove_tree(const std::string& path);

}  // namespace rotorsim::master
