#include "fuzz_support.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

#include <ftw.h>
#include <unistd.h>

namespace rotorsim::fuzz {
namespace {

int remove_entry(const char* path, const struct stat*, int, struct FTW*) {
    ::remove(path);
    return 0;
}

struct Scratch {
    std::string path;
    Scratch() {
        const char* tmp = std::getenv("TMPDIR");
        std::string templ = std::string((tmp && *tmp) ? tmp : "/tmp") + "/rotorsim-fuzz-XXXXXX";
        if (!mkdtemp(templ.data())) {
            std::perror("rotorsim fuzz: mkdtemp");
            std::abort();
        }
        path = templ;
    }
    ~Scratch() { nftw(path.c_str(), remove_entry, 16, FTW_DEPTH | FTW_PHYS); }
};

}  // namespace

const std::string& scratch_dir() {
    static Scratch s;
    return s.path;
}

void write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f || (size && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
        std::perror(("rotorsim fuzz: " + path).c_str());
        std::abort();
    }
}

void write_file(const std::string& path, const std::string& text) {
    write_file(path, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

std::string schema_dir() {
    static const bool exported = [] { return setenv("ROTORSIM_SCHEMA_DIR", ROTORSIM_FUZZ_SCHEMA_DIR, 1) == 0; }();
    (void)exported;
    return ROTORSIM_FUZZ_SCHEMA_DIR;
}

}  // namespace rotorsim::fuzz
