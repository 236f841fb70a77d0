#pragma once
// Results as a MATLAB MAT-file (libmatio): one variable per column, named after the column (see
// mat_variable_name), plus `time`, each an N x 1 double (Integer, Enumeration and Boolean values
// as doubles) or, for a String column, an N x 1 cell array of char rows (UTF-16, as MATLAB's own).
//
// A MAT-file is not a stream of rows: the rows are kept in memory (8 bytes per value) and the
// variables written by close(), which the run calls on its failure path too, so a run that fails
// or is interrupted still leaves a complete file with every completed row. A process that is
// killed outright (SIGKILL, or a crash inside an in-process FMU) never gets to close(): the file
// then holds no variables (see master/README.md, "Results").
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "master/result_writer.hpp"

namespace rotorsim::master {

enum class MatVersion {
    V5,   // MAT level 5 with zlib compression (MATLAB's save -v7): MATLAB, Octave, SciPy loadmat
    V73,  // MAT 7.3 (HDF5): MATLAB, h5py/mat73; for variables beyond v5's 2 GiB
};

// The MATLAB variable for a column: every character but ASCII letters, digits and '_' becomes
// '_' ("heli.rotor[1].omega" -> "heli_rotor_1__omega"), a name not starting with a letter gets
// "v_" in front ("_x" -> "v__x"), and a MATLAB keyword gets "_" after it ("end" -> "end_").
std::string mat_variable_name(const std::string& column);

class MatWriter final : public ResultWriter {
public:
    // Nothing is created yet: header() checks the names and creates the file.
    MatWriter(const std::string& path, MatVersion version);
    ~MatWriter() override;
    MatWriter(const MatWriter&) = delete;
    MatWriter& operator=(const MatWriter&) = delete;

    // Throws InputError if two columns (or a column and `time`) give the same variable name.
    void header(const std::vector<std::string>& columns) override;
    void begin_row(double time) override;
    void real(double v) override;
    void integer(long v) override;
    void text(const std::string& v) override;
    void end_row() override;
    void close() override;  // writes every completed row, then fsyncs the file
    const std::string& path() const { return path_; }

    // The version written: V5 when V73 was asked for but this libmatio has no HDF5 support (a
    // note on stderr says so).
    MatVersion version() const { return version_; }

private:
    struct Column {
        std::string name;                 // MAT variable name
        bool text = false;
        std::vector<double> numbers;
        std::vector<std::string> strings;
    };
    void write_all();
    Column& next_column();

    std::string path_;
    MatVersion version_;
    struct File;
    std::unique_ptr<File> file_;
    std::vector<double> time_;
    std::vector<Column> columns_;
    std::size_t rows_ = 0;  // completed rows (a column may hold one more value of an unfinished row)
    std::size_t pos_ = 0;   // next column of the row being assembled
    bool closed_ = false;
};

}  // namespace rotorsim::master
