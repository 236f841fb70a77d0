#pragma once
// Where the stepping loop puts its rows, whatever the file format: one row per communication
// point that is kept, "time" first and then one value per column in header order. A row is
// begin_row, one real/integer/text call per column (the same kind for a column in every row),
// end_row. close() finishes the file and may throw; it is also called on a run's failure path, so
// a writer must keep what the completed rows gave it (a MAT file is written there too).
#include <string>
#include <vector>

namespace rotorsim::master {

class ResultWriter {
public:
    virtual ~ResultWriter() = default;
    virtual void header(const std::vector<std::string>& columns) = 0;  // "time" is implied first
    virtual void begin_row(double time) = 0;
    virtual void real(double v) = 0;
    virtual void integer(long v) = 0;  // Integer, Enumeration and Boolean (0/1) columns
    virtual void text(const std::string& v) = 0;
    virtual void end_row() = 0;
    virtual void close() = 0;  // idempotent
};

}  // namespace rotorsim::master
