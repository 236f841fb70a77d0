#pragma once
// The result file of a run, its format chosen by the output's extension: ".csv" (and stdout, "-")
// a CSV written row by row, ".mat" a MATLAB MAT-file written at the end; --output-interval puts a
// DecimatingWriter in front of either.
#include <memory>
#include <optional>
#include <string>

#include "master/mat_writer.hpp"
#include "master/result_writer.hpp"

namespace rotorsim::master {

enum class ResultFormat { Csv, Mat };

// By extension, case-insensitive; "" and "-" (stdout) are CSV. nullopt: not a known format.
std::optional<ResultFormat> result_format(const std::string& path);

struct ResultFileOptions {
    MatVersion mat_version = MatVersion::V5;
    std::size_t steps_per_row = 1;  // --output-interval / step; 1 keeps every row
    double step = 0;                // the communication step (with steps_per_row > 1)
    std::string also_csv;           // if not empty, the same rows are also written to this CSV (--expect)
};

// The writer for `path` (format from result_format, which must know it). The file itself is
// created by the constructor (CSV) or by header() (MAT).
std::unique_ptr<ResultWriter> open_result_file(const std::string& path, const ResultFileOptions& opt);

}  // namespace rotorsim::master
