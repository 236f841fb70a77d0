// Build tool: zips a staged FMU folder into <Name>.fmu the most conventional way, so that every
// importer's unzip accepts it: deflate, sizes and CRC in the local headers (no streamed data
// descriptors), forward slashes, no links, Unix permissions, and a fixed timestamp so the same
// sources give the same archive bytes.
//   usage: rotorsim_fmu_zip <output.fmu> <staging folder>
#include <zip.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: " << argv[0] << " <output.fmu> <staging folder>\n";
        return 2;
    }
    const fs::path out = argv[1], root = argv[2];
    std::vector<fs::path> entries;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (e.is_symlink()) {
            std::cerr << argv[0] << ": " << e.path() << ": links are not allowed in an FMU\n";
            return 1;
        }
        entries.push_back(fs::relative(e.path(), root));
    }
    std::sort(entries.begin(), entries.end());  // deterministic order; modelDescription.xml is at the root

    fs::remove(out);
    int err = 0;
    zip_t* z = zip_open(out.c_str(), ZIP_CREATE | ZIP_EXCL, &err);
    if (!z) {
        std::cerr << argv[0] << ": cannot create " << out << "\n";
        return 1;
    }
    const time_t fixed_time = 1767225600;  // 2026-01-01T00:00:00Z
    for (const auto& rel : entries) {
        const fs::path abs = root / rel;
        std::string name = rel.generic_string();
        zip_int64_t index;
        unsigned mode;
        if (fs::is_directory(abs)) {
            index = zip_dir_add(z, name.c_str(), ZIP_FL_ENC_UTF_8);
            mode = 040755;
        } else {
            zip_source_t* src = zip_source_file(z, abs.c_str(), 0, -1);
            if (!src) {
                std::cerr << argv[0] << ": " << abs << ": " << zip_strerror(z) << "\n";
                return 1;
            }
            index = zip_file_add(z, name.c_str(), src, ZIP_FL_ENC_UTF_8);
            if (index < 0) zip_source_free(src);
            mode = (fs::status(abs).permissions() & fs::perms::owner_exec) != fs::perms::none ? 0100755 : 0100644;
            if (index >= 0) zip_set_file_compression(z, static_cast<zip_uint64_t>(index), ZIP_CM_DEFLATE, 9);
        }
        if (index < 0) {
            std::cerr << argv[0] << ": cannot add " << name << ": " << zip_strerror(z) << "\n";
            return 1;
        }
        const auto i = static_cast<zip_uint64_t>(index);
        zip_file_set_mtime(z, i, fixed_time, 0);
        zip_file_set_external_attributes(z, i, 0, ZIP_OPSYS_UNIX, static_cast<zip_uint32_t>(mode) << 16);
    }
    if (zip_close(z) != 0) {
        std::cerr << argv[0] << ": cannot write " << out << ": " << zip_strerror(z) << "\n";
        return 1;
    }
    return 0;
}
