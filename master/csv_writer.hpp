#pragma once
// Result rows written as they are produced, so a run that fails half-way leaves every row up to
// the failure on disk. Flushed at most every 100 ms during a run (a flush per step would cost a
// syscall per communication step) and on close; an exception closes the file through the
// destructor, so only a crash inside an FMU can lose the last 100 ms.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace rotorsim::master {

class CsvWriter {
public:
    // `path` "-" (or empty) writes to stdout. Throws std::runtime_error if the file cannot be created.
    explicit CsvWriter(const std::string& path);
    ~CsvWriter();
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    void header(const std::vector<std::string>& columns);  // "time" is written first
    void begin_row(double time);
    void real(double v);
    void integer(long v);
    void text(const std::string& v);
    void end_row();
    void close();
    const std::string& path() const { return path_; }

private:
    void put_field(const std::string& s);
    std::FILE* f_ = nullptr;
    bool owned_ = false;
    std::string path_;
    std::string line_;
    std::chrono::steady_clock::time_point last_flush_;
};

// A field quoted when it must be (comma, quote, CR/LF, leading/trailing space).
std::string csv_quote(const std::string& s);

}  // namespace rotorsim::master
