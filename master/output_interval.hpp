#pragma once
// --output-interval DT: keeps the rows at t0 + j*DT (j = 0, 1, ...) and the last row of the run,
// whichever way the run ends (at stop, ended early by an FMU, failed or interrupted), and drops
// the others. It sits between the stepping loop and the file writer, so the loop hands it every
// row as usual: a dropped row is held until the next one arrives, and close() passes on the one
// still held, which is then the last completed row.
#include <cstddef>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "master/result_writer.hpp"

namespace rotorsim::master {

// Whole number of communication steps `step` in `interval`, or 0 if it is not one (within 1e-9
// relative, as the grid check of step_count).
std::size_t steps_per_output(double interval, double step);

class DecimatingWriter final : public ResultWriter {
public:
    // `interval` a whole multiple of `step` (steps_per_output > 0); `inner` receives the kept rows.
    DecimatingWriter(std::unique_ptr<ResultWriter> inner, double interval, double step);
    ~DecimatingWriter() override;

    void header(const std::vector<std::string>& columns) override { inner_->header(columns); }
    void begin_row(double time) override;
    void real(double v) override { row_.emplace_back(v); }
    void integer(long v) override { row_.emplace_back(v); }
    void text(const std::string& v) override { row_.emplace_back(v); }
    void end_row() override;
    void close() override;  // passes on the held row first, then closes the file

private:
    using Row = std::vector<std::variant<double, long, std::string>>;
    void forward(double time, const Row& row);
    std::unique_ptr<ResultWriter> inner_;
    double interval_, half_step_;
    bool first_ = true;
    double t0_ = 0;
    double next_ = 0;      // time of the next row to keep
    double time_ = 0;      // the row being assembled
    Row row_;
    double held_time_ = 0; // the last complete row, if it was dropped
    Row held_row_;
    bool held_ = false;
    bool closed_ = false;
};

}  // namespace rotorsim::master
