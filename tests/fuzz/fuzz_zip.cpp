// libFuzzer target: master/zip_extract.hpp extract_zip on an arbitrary archive (an .fmu or .ssp
// is untrusted). Each input is extracted into a fresh mkdtemp folder that is removed afterwards;
// small limits keep a zip bomb from filling the disk. After a successful extraction the folder
// must hold only regular files and folders (no symlink, nothing outside it) within the limits.
#include <cstdint>
#include <cstdlib>
#include <string>

#include <ftw.h>
#include <sys/stat.h>

#include "fuzz_support.hpp"
#include "master/model_description.hpp"
#include "master/temp_dir.hpp"
#include "master/zip_extract.hpp"

using namespace rotorsim::master;

namespace {
std::uint64_t g_bytes = 0;
bool g_bad = false;
int visit(const char*, const struct stat* st, int flag, struct FTW*) {
    if (flag == FTW_SL || flag == FTW_SLN || !(S_ISREG(st->st_mode) || S_ISDIR(st->st_mode))) g_bad = true;
    if (S_ISREG(st->st_mode)) g_bytes += static_cast<std::uint64_t>(st->st_size);
    return 0;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string zip = rotorsim::fuzz::scratch_dir() + "/input.zip";
    rotorsim::fuzz::write_file(zip, data, size);
    std::string dest = rotorsim::fuzz::scratch_dir() + "/x-XXXXXX";
    if (!mkdtemp(dest.data())) std::abort();
    ZipLimits limits;
    limits.max_total_bytes = 1u << 20;  // 1 MiB
    limits.max_entries = 256;
    try {
        auto names = extract_zip(zip, dest, "fuzz.fmu", limits);
        g_bytes = 0;
        g_bad = false;
        nftw(dest.c_str(), visit, 16, FTW_PHYS);
        if (g_bad || g_bytes > limits.max_total_bytes || names.size() > limits.max_entries) std::abort();
    } catch (const InputError&) {
    }
    remove_tree(dest);
    return 0;
}
