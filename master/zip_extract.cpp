#include "master/zip_extract.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zip.h>

#include "master/model_description.hpp"
#include "master/posix_io.hpp"

namespace rotorsim::master {
namespace {

struct ZipClose {
    void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileClose {
    void operator()(zip_file_t* f) const { zip_fclose(f); }
};
struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

// Creates every folder of `rel` (a checked, relative path) below `dest`. mkdir never follows a
// symlink for the last component, and no symlinks can exist below dest because we never create one.
void make_parents(const std::string& dest, const std::string& rel, const std::string& display) {
    std::size_t pos = 0;
    while ((pos = rel.find('/', pos)) != std::string::npos) {
        std::string dir = dest + "/" + rel.substr(0, pos);
        if (mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST)
            throw InputError(display + ": " + rel + ": cannot create folder: " + std::strerror(errno));
        struct stat st{};
        if (lstat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
            throw InputError(display + ": " + rel + ": a file and a folder have the same name");
        ++pos;
    }
}

}  // namespace

std::string unsafe_entry_reason(const std::string& name) {
    if (name.empty()) return "empty entry name";
    if (name.find('\0') != std::string::npos) return "NUL in entry name";
    if (name.find('\\') != std::string::npos) return "backslash in entry name (zip paths use '/')";
    if (name.front() == '/') return "absolute path";
    if (name.size() >= 2 && name[1] == ':') return "absolute path (drive letter)";
    std::size_t start = 0;
    while (start <= name.size()) {
        std::size_t end = name.find('/', start);
        if (end == std::string::npos) end = name.size();
        std::string part = name.substr(start, end - start);
        if (part == "..") return "path leaves the extraction folder (\"..\")";
        start = end + 1;
    }
    return "";
}

std::string unsafe_mode_reason(std::uint32_t unix_mode) {
    switch (unix_mode & S_IFMT) {
    case 0:  // permission bits only: a regular file (or a folder, by its name)
    case S_IFREG:
    case S_IFDIR: return "";
    case S_IFLNK: return "symbolic link";
    case S_IFCHR: return "character device";
    case S_IFBLK: return "block device";
    case S_IFIFO: return "named pipe";
    case S_IFSOCK: return "socket";
    default: return "unknown file type";
    }
}

std::string describe_bytes(std::uint64_t n) {
    if (n < 1024) return std::to_string(n) + " bytes";
    const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
    double v = static_cast<double>(n);
    int u = -1;
    while (v >= 1024 && u < 3) {
        v /= 1024;
        ++u;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, v == std::floor(v) ? "%.0f %s" : "%.3g %s", v, units[u]);
    return buf;
}

std::vector<std::string> extract_zip(const std::string& zip_path, const std::string& dest, const std::string& display,
                                     const ZipLimits& limits) {
    ExtractionBudget own(limits);
    return extract_zip(zip_path, dest, display, own);
}

std::vector<std::string> extract_zip(const std::string& zip_path, const std::string& dest, const std::string& display,
                                     ExtractionBudget& budget) {
    int err = 0;
    std::unique_ptr<zip_t, ZipClose> za(zip_open(zip_path.c_str(), ZIP_RDONLY, &err));
    if (!za) {
        zip_error_t ze;
        zip_error_init_with_code(&ze, err);
        std::string what = zip_error_strerror(&ze);
        zip_error_fini(&ze);
        struct stat st{};
        if (stat(zip_path.c_str(), &st) != 0) what = "no such file";
        throw InputError(display + ": not a readable zip archive: " + what);
    }
    const ZipLimits& limits = budget.limits();
    zip_int64_t n = zip_get_num_entries(za.get(), 0);
    if (n < 0) throw InputError(display + ": cannot read the zip directory");
    if (static_cast<std::uint64_t>(n) > budget.entries_left())
        throw InputError(display + ": " + std::to_string(n) + " entries" +
                         (budget.entries_used() ? " (after " + std::to_string(budget.entries_used()) +
                                                      " already extracted in this run)"
                                                : std::string()) +
                         ", more than the limit of " + std::to_string(limits.max_entries));

    // Check every entry before writing anything, so a hostile archive writes nothing at all.
    std::vector<std::uint64_t> declared(static_cast<std::size_t>(n), 0);
    std::uint64_t declared_total = 0;
    for (zip_int64_t i = 0; i < n; ++i) {
        const char* raw = zip_get_name(za.get(), static_cast<zip_uint64_t>(i), ZIP_FL_ENC_RAW);
        std::string name = raw ? raw : "";
        std::string why = unsafe_entry_reason(name);
        if (!why.empty()) throw InputError(display + ": " + name + ": unsafe zip entry: " + why);
        zip_uint8_t opsys = 0;
        zip_uint32_t attr = 0;
        if (zip_file_get_external_attributes(za.get(), static_cast<zip_uint64_t>(i), 0, &opsys, &attr) == 0 &&
            opsys == ZIP_OPSYS_UNIX) {
            why = unsafe_mode_reason(attr >> 16);
            if (!why.empty()) throw InputError(display + ": " + name + ": unsafe zip entry: " + why);
        }
        zip_stat_t st;
        zip_stat_init(&st);
        if (zip_stat_index(za.get(), static_cast<zip_uint64_t>(i), 0, &st) != 0)
            throw InputError(display + ": " + name + ": cannot read zip entry header");
        if ((st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE)
            throw InputError(display + ": " + name + ": encrypted zip entries are not allowed");
        if ((st.valid & ZIP_STAT_COMP_METHOD) && st.comp_method != ZIP_CM_STORE && st.comp_method != ZIP_CM_DEFLATE)
            throw InputError(display + ": " + name + ": compression method " + std::to_string(st.comp_method) +
                             " not allowed (FMI/SSP allow only store and deflate)");
        if (!(st.valid & ZIP_STAT_SIZE)) throw InputError(display + ": " + name + ": zip entry declares no size");
        declared[static_cast<std::size_t>(i)] = st.size;
        // Saturating sum: a hostile directory may declare sizes that overflow 64 bits together.
        declared_total = st.size > UINT64_MAX - declared_total ? UINT64_MAX : declared_total + st.size;
    }
    if (declared_total > budget.bytes_left()) {
        std::string already = budget.bytes_used()
                                  ? "; with the " + describe_bytes(budget.bytes_used()) +
                                        " already extracted in this run that is"
                                  : ",";
        throw InputError(display + ": archive expands to " + describe_bytes(declared_total) + already +
                         " more than the run's extraction limit of " + describe_bytes(limits.max_total_bytes));
    }
    budget.spend_entries(static_cast<std::uint64_t>(n));

    std::vector<std::string> names;
    std::vector<char> buf(1 << 16);
    for (zip_int64_t i = 0; i < n; ++i) {
        std::string name = zip_get_name(za.get(), static_cast<zip_uint64_t>(i), ZIP_FL_ENC_RAW);
        names.push_back(name);
        std::string rel = name;
        bool is_dir = rel.back() == '/';
        if (is_dir) rel.pop_back();
        // "./a" and "a" are different entries but the same file; strip "." parts for the path only.
        std::string clean;
        std::size_t start = 0;
        while (start <= rel.size()) {
            std::size_t end = rel.find('/', start);
            if (end == std::string::npos) end = rel.size();
            std::string part = rel.substr(start, end - start);
            if (!part.empty() && part != ".") clean += (clean.empty() ? "" : "/") + part;
            start = end + 1;
        }
        if (clean.empty()) continue;
        if (is_dir) {
            make_parents(dest, clean + "/", display);
            continue;
        }
        make_parents(dest, clean, display);
        std::string out = dest + "/" + clean;
        Fd fd{::open(out.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600)};
        if (fd.fd < 0) {
            if (errno == EEXIST) throw InputError(display + ": " + name + ": duplicate zip entry");
            throw InputError(display + ": " + name + ": cannot write: " + std::strerror(errno));
        }
        std::unique_ptr<zip_file_t, ZipFileClose> zf(zip_fopen_index(za.get(), static_cast<zip_uint64_t>(i), 0));
        if (!zf) throw InputError(display + ": " + name + ": cannot read entry: " + zip_strerror(za.get()));
        const std::uint64_t size = declared[static_cast<std::size_t>(i)];
        std::uint64_t written = 0;
        for (;;) {
            // Ask for at most one byte more than the entry declares: data beyond it is refused
            // before it is written, so a lying header costs no disk.
            const std::uint64_t want = std::min<std::uint64_t>(buf.size(), size - written + 1);
            zip_int64_t got = zip_fread(zf.get(), buf.data(), want);
            if (got < 0)
                throw InputError(display + ": " + name + ": corrupt entry: " + zip_file_strerror(zf.get()));
            if (got == 0) break;
            written += static_cast<std::uint64_t>(got);
            if (written > size)
                throw InputError(display + ": " + name + ": entry expands beyond the " + describe_bytes(size) +
                                 " its header declares (corrupt or hostile archive)");
            // The declared sizes passed the budget above; the actual bytes are counted all the same.
            if (static_cast<std::uint64_t>(got) > budget.bytes_left())
                throw InputError(display + ": " + name + ": more than the run's extraction limit of " +
                                 describe_bytes(limits.max_total_bytes));
            budget.spend_bytes(static_cast<std::uint64_t>(got));
            if (!write_all(fd.fd, buf.data(), static_cast<std::size_t>(got)))
                throw InputError(display + ": " + name + ": cannot write: " + std::strerror(errno));
        }
    }
    return names;
}

}  // namespace rotorsim::master
