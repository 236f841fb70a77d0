#include "master/temp_dir.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <ftw.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rotorsim::master {

TempDir::TempDir(const ZipLimits& limits) : budget_(limits) {
    const char* tmp = std::getenv("TMPDIR");
    std::string base = (tmp && *tmp) ? tmp : "/tmp";
    while (base.size() > 1 && base.back() == '/') base.pop_back();
    std::vector<char> templ(base.begin(), base.end());
    const char suffix[] = "/rotorsim-XXXXXX";
    templ.insert(templ.end(), suffix, suffix + sizeof suffix);  // includes the NUL
    if (!mkdtemp(templ.data()))
        throw std::runtime_error(base + ": cannot create temporary folder: " + std::strerror(errno));
    // The resource URI handed to FMUs must be absolute, and $TMPDIR may be relative.
    char* abs = realpath(templ.data(), nullptr);
    path_ = abs ? abs : templ.data();
    std::free(abs);
}

TempDir::~TempDir() { remove_tree(path_); }

std::string TempDir::make_subdir(const std::string& hint) {
    std::string safe;
    for (char c : hint) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
    if (safe.size() > 64) safe.resize(64);
    std::string p = path_ + "/" + std::to_string(counter_++) + "_" + safe;
    if (mkdir(p.c_str(), 0700) != 0)
        throw std::runtime_error(p + ": cannot create folder: " + std::strerror(errno));
    return p;
}

namespace {
int remove_entry(const char* path, const struct stat*, int, struct FTW*) {
    // FTW_DEPTH gives children before parents; FTW_PHYS never follows a symlink.
    ::remove(path);
    return 0;
}
}  // namespace

void remove_tree(const std::string& path) {
    if (path.empty()) return;
    nftw(path.c_str(), remove_entry, 16, FTW_DEPTH | FTW_PHYS);
}

}  // namespace rotorsim::master
