#include "master/mat_writer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <set>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>
#include <matio.h>

#include "master/model_description.hpp"

namespace rotorsim::master {
namespace {

// libmatio reports through a log function (by default printed to stderr): keep its last error
// for our one-line message instead.
std::string& matio_last_error() {
    static std::string last;
    return last;
}

void matio_log(int level, char* message) {
    if (level <= 4 /* errors, critical errors, warnings */) matio_last_error() = message ? message : "";
}

void install_matio_log() {
    static const bool installed = [] {
        Mat_LogInitFunc("rotorsim-master", matio_log);
        return true;
    }();
    (void)installed;
}

std::string matio_reason() {
    std::string r = matio_last_error();
    matio_last_error().clear();
    return r.empty() ? "" : " (" + r + ")";
}

bool is_matlab_keyword(const std::string& s) {
    static const std::set<std::string> keywords{
        "break", "case", "catch", "classdef", "continue", "else", "elseif", "end", "for", "function",
        "global", "if", "otherwise", "parfor", "persistent", "return", "spmd", "switch", "try", "while"};
    return keywords.count(s) != 0;
}

// MATLAB's char is UTF-16 code units; libmatio would keep UTF-8 text's byte count as its length
// in v7.3. Bytes that are not UTF-8 become U+FFFD.
std::vector<mat_uint16_t> utf16_of_utf8(const std::string& s) {
    std::vector<mat_uint16_t> out;
    out.reserve(s.size());
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n;) {
        unsigned long c = p[i];
        std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
        bool ok = len > 0 && i + len <= n;
        if (ok && len > 1) {
            c &= 0xFFu >> (len + 1);
            for (std::size_t k = 1; k < len; ++k) {
                ok = ok && (p[i + k] & 0xC0) == 0x80;
                c = (c << 6) | (p[i + k] & 0x3F);
            }
            static const unsigned long least[] = {0, 0, 0x80, 0x800, 0x10000};
            ok = ok && c >= least[len] && c <= 0x10FFFF && !(c >= 0xD800 && c < 0xE000);
        }
        if (!ok) {
            out.push_back(0xFFFD);
            ++i;
            continue;
        }
        i += len;
        if (c >= 0x10000) {
            c -= 0x10000;
            out.push_back(static_cast<mat_uint16_t>(0xD800 + (c >> 10)));
            out.push_back(static_cast<mat_uint16_t>(0xDC00 + (c & 0x3FF)));
        } else {
            out.push_back(static_cast<mat_uint16_t>(c));
        }
    }
    return out;
}

bool ascii_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

}  // namespace

std::string mat_variable_name(const std::string& column) {
    std::string out;
    out.reserve(column.size() + 2);
    for (char c : column) out += ascii_letter(c) || (c >= '0' && c <= '9') || c == '_' ? c : '_';
    if (out.empty() || !ascii_letter(out.front())) out = "v_" + out;
    if (is_matlab_keyword(out)) out += '_';
    return out;
}

struct MatWriter::File {
    mat_t* mat = nullptr;
    ~File() {
        if (mat) Mat_Close(mat);
    }
};

MatWriter::MatWriter(const std::string& path, MatVersion version) : path_(path), version_(version) {
    install_matio_log();
}

MatWriter::~MatWriter() {
    try {
        close();
    } catch (const std::exception&) {
        // Already failing (this is the exception path): the first error is the one reported.
    }
}

void MatWriter::header(const std::vector<std::string>& columns) {
    std::map<std::string, std::string> taken{{"time", "time"}};  // MAT name -> the column it came from
    for (const auto& c : columns) {
        std::string name = mat_variable_name(c);
        auto [it, fresh] = taken.emplace(name, c);
        if (!fresh)
            throw InputError(fmt::format("{}: column \"{}\": MAT variable \"{}\" is {} (leave one out with "
                                         "--record-only, or write .csv)",
                                         path_, c, name,
                                         it->second == "time" ? "reserved for the time"
                                                              : "taken by column \"" + it->second + "\""));
        Column col;
        col.name = std::move(name);
        columns_.push_back(std::move(col));
    }
    file_ = std::make_unique<File>();
    if (version_ == MatVersion::V73) {
        file_->mat = Mat_CreateVer(path_.c_str(), nullptr, MAT_FT_MAT73);
        if (!file_->mat) {
            // libmatio built without HDF5 refuses 7.3 whatever the path; if v5 works, that was it.
            const std::string why = matio_reason();
            file_->mat = Mat_CreateVer(path_.c_str(), nullptr, MAT_FT_MAT5);
            if (file_->mat) {
                version_ = MatVersion::V5;
                std::fprintf(stderr,
                             "rotorsim-master: note: %s: libmatio could not create a MAT 7.3 file%s (built without "
                             "HDF5?); written as MAT v5\n",
                             path_.c_str(), why.c_str());
            }
        }
    } else {
        file_->mat = Mat_CreateVer(path_.c_str(), nullptr, MAT_FT_MAT5);
    }
    if (!file_->mat)
        throw std::runtime_error(fmt::format("{}: cannot create result file: {}{}", path_, std::strerror(errno),
                                             matio_reason()));
}

void MatWriter::begin_row(double time) {
    // A row left unfinished (cannot happen from the stepping loop, which never fails mid-row) is
    // dropped by truncating to the completed rows here and in close().
    for (auto& c : columns_) {
        c.numbers.resize(std::min(c.numbers.size(), rows_));
        c.strings.resize(std::min(c.strings.size(), rows_));
    }
    time_.resize(rows_);
    time_.push_back(time);
    pos_ = 0;
}

MatWriter::Column& MatWriter::next_column() {
    if (pos_ >= columns_.size()) throw std::logic_error(path_ + ": more values in a row than columns");
    return columns_[pos_++];
}

void MatWriter::real(double v) { next_column().numbers.push_back(v); }
void MatWriter::integer(long v) { next_column().numbers.push_back(static_cast<double>(v)); }
void MatWriter::text(const std::string& v) {
    Column& c = next_column();
    c.text = true;
    c.strings.push_back(v);
}

void MatWriter::end_row() {
    if (pos_ != columns_.size()) throw std::logic_error(path_ + ": fewer values in a row than columns");
    ++rows_;
}

void MatWriter::write_all() {
    mat_t* mat = file_->mat;
    // zlib-compressed for both versions (a v5 file so written is what MATLAB's save -v7 writes).
    auto write = [&](matvar_t* var, const std::string& name) {
        if (!var) throw std::runtime_error(fmt::format("{}: cannot build MAT variable \"{}\"{}", path_, name, matio_reason()));
        const int rc = Mat_VarWrite(mat, var, MAT_COMPRESSION_ZLIB);
        Mat_VarFree(var);
        if (rc != 0)
            throw std::runtime_error(fmt::format("{}: cannot write MAT variable \"{}\"{}", path_, name, matio_reason()));
    };
    auto numbers = [&](const std::string& name, std::vector<double>& v) {
        v.resize(rows_);
        size_t dims[2] = {rows_, 1};
        static double none = 0;  // matio wants a pointer even for 0 x 1
        write(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, v.empty() ? &none : v.data(),
                            MAT_F_DONT_COPY_DATA),
              name);
    };
    numbers("time", time_);
    for (auto& c : columns_) {
        if (!c.text) {
            numbers(c.name, c.numbers);
            continue;
        }
        c.strings.resize(rows_);
        size_t dims[2] = {rows_, 1};
        matvar_t* cell = Mat_VarCreate(c.name.c_str(), MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
        if (!cell) write(cell, c.name);
        for (std::size_t i = 0; i < rows_; ++i) {
            std::vector<mat_uint16_t> units = utf16_of_utf8(c.strings[i]);
            static mat_uint16_t none16 = 0;
            size_t sdims[2] = {1, units.size()};
            matvar_t* s = Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT16, 2, sdims, units.empty() ? &none16 : units.data(), 0);
            if (!s) {
                Mat_VarFree(cell);
                write(nullptr, c.name);
            }
            Mat_VarSetCell(cell, static_cast<int>(i), s);
        }
        write(cell, c.name);
    }
}

void MatWriter::close() {
    if (closed_) return;
    closed_ = true;
    if (!file_ || !file_->mat) return;  // header() never ran or failed: there is no file
    write_all();
    mat_t* mat = file_->mat;
    file_->mat = nullptr;
    if (Mat_Close(mat) != 0)
        throw std::runtime_error(fmt::format("{}: cannot close result file{}", path_, matio_reason()));
    // libmatio gives no descriptor: reopen to make the finished file survive a power cut too.
    const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
        const int e = errno;
        if (fd >= 0) ::close(fd);
        throw std::runtime_error(fmt::format("{}: cannot save result file: {}", path_, std::strerror(e)));
    }
    ::close(fd);
}

}  // namespace rotorsim::master
