#include "master/csv_writer.hpp"

#include <cerrno>
#include <exception>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "master/posix_io.hpp"

namespace rotorsim::master {

std::string csv_quote(const std::string& s) {
    bool need = s.empty() ? false : (s.front() == ' ' || s.back() == ' ');
    for (char c : s)
        if (c == ',' || c == '"' || c == '\n' || c == '\r') need = true;
    if (!need) return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

CsvWriter::CsvWriter(const std::string& path) : path_(path.empty() ? "-" : path) {
    if (path_ == "-") {
        fd_ = STDOUT_FILENO;
    } else {
        fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd_ < 0) throw std::runtime_error(path_ + ": cannot create result file: " + std::strerror(errno));
        owned_ = true;
    }
}

CsvWriter::~CsvWriter() {
    try {
        close();
    } catch (const std::exception&) {
        // Already failing (this is the exception path): the first error is the one reported.
    }
}

void CsvWriter::close() {
    if (fd_ < 0) return;
    int fd = fd_;
    fd_ = -1;
    if (!owned_) return;
    const bool synced = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a pipe or special file
    const int sync_errno = errno;
    if (::close(fd) != 0 && errno != EINTR)
        throw std::runtime_error(path_ + ": cannot close result file: " + std::strerror(errno));
    if (!synced) throw std::runtime_error(path_ + ": cannot save result file: " + std::strerror(sync_errno));
}

void CsvWriter::write_line() {
    if (!write_all(fd_, line_.data(), line_.size()))
        throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
}

void CsvWriter::header(const std::vector<std::string>& columns) {
    line_ = "time";
    for (const auto& c : columns) {
        line_ += ',';
        line_ += csv_quote(c);
    }
    line_ += '\n';
    write_line();
}

void CsvWriter::begin_row(double time) {
    line_.clear();
    fmt::format_to(std::back_inserter(line_), "{}", time);
}

// Shortest representation that reads back to the same double, so compare sees what the FMU gave.
void CsvWriter::real(double v) { fmt::format_to(std::back_inserter(line_), ",{}", v); }
void CsvWriter::integer(long v) { fmt::format_to(std::back_inserter(line_), ",{}", v); }
void CsvWriter::text(const std::string& v) {
    line_ += ',';
    // Always quoted so that a string "1" is not mistaken for a number by readers.
    line_ += '"';
    for (char c : v) {
        if (c == '"') line_ += '"';
        line_ += c;
    }
    line_ += '"';
}

void CsvWriter::end_row() {
    line_ += '\n';
    write_line();
}

}  // namespace rotorsim::master
