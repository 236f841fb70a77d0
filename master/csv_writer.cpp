#include "master/csv_writer.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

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
        f_ = stdout;
    } else {
        f_ = std::fopen(path_.c_str(), "w");
        if (!f_) throw std::runtime_error(path_ + ": cannot create result file: " + std::strerror(errno));
        owned_ = true;
    }
    last_flush_ = std::chrono::steady_clock::now();
}

CsvWriter::~CsvWriter() { close(); }

void CsvWriter::close() {
    if (!f_) return;
    if (owned_) std::fclose(f_);
    else std::fflush(f_);
    f_ = nullptr;
}

void CsvWriter::header(const std::vector<std::string>& columns) {
    line_ = "time";
    for (const auto& c : columns) {
        line_ += ',';
        line_ += csv_quote(c);
    }
    line_ += '\n';
    std::fputs(line_.c_str(), f_);
    std::fflush(f_);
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
    if (std::fwrite(line_.data(), 1, line_.size(), f_) != line_.size())
        throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
    auto now = std::chrono::steady_clock::now();
    if (now - last_flush_ > std::chrono::milliseconds(100)) {
        std::fflush(f_);
        last_flush_ = now;
    }
}

}  // namespace rotorsim::master
