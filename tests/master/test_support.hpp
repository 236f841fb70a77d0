#pragma once
// Helpers for the master tests: a sandbox (fresh TMPDIR and cwd for each run of the binary),
// running rotorsim-master as a child process, and building (deliberately broken) zips with libzip.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace master_test {

struct Sandbox {
    Sandbox();
    ~Sandbox();
    std::string root, tmp, cwd, files;  // files: inputs the test prepares (outside cwd and tmp)
    // Every path below `dir`, relative, sorted (to assert nothing was left or created).
    static std::vector<std::string> listing(const std::string& dir);
};

struct RunOutput {
    int code = -1;
    std::string out, err;
    long max_rss_kb = 0;  // the child's peak resident set size (wait4's ru_maxrss)
};

// Runs the built rotorsim-master with `args`, cwd = sb.cwd and TMPDIR = sb.tmp.
RunOutput run_master(const Sandbox& sb, const std::vector<std::string>& args);
// The same in two halves, for tests that act on the running master (signals): start it, then
// wait for it and collect its output.
int start_master(const Sandbox& sb, const std::vector<std::string>& args);  // returns the pid
RunOutput wait_master(const Sandbox& sb, int pid);
// Waits up to `seconds` for `dir` to be empty (a clean-up process may finish just after the
// master); returns whether it is.
bool becomes_empty(const std::string& dir, double seconds);

struct ZipEntry {
    std::string name;
    std::string data;
    bool symlink = false;  // stored with Unix mode S_IFLNK, data = link target
    std::optional<unsigned> unix_mode = {};  // the external attributes' Unix mode, if not the usual
};
void write_zip(const std::string& path, const std::vector<ZipEntry>& entries);

std::string read_text(const std::string& path);
void write_text(const std::string& path, const std::string& text);
std::string test_fmu(const std::string& name);      // built .fmu
std::string test_so(const std::string& name);       // its shared library
std::string test_xml(const std::string& name);      // its modelDescription.xml text
// An .fmu with `xml` as modelDescription.xml and the named test library as binaries/linux64/<so_as>.so.
void write_fmu(const std::string& path, const std::string& xml, const std::string& so_from, const std::string& so_as);
std::string replace(std::string s, const std::string& from, const std::string& to);

// The Feedthrough modelDescription (its 12 variables first, indices and value references
// unchanged) followed by `extra` variables shaped like a Modelica export: long hierarchical
// names, descriptions on most, units, mostly locals and parameters, with state/derivative pairs,
// calculated parameters and some outputs (aliases of Feedthrough's output x, value reference 4),
// all listed in ModelStructure as FMI 2.0 requires. About 150 bytes per variable. The test
// library never sees the extra variables except the output aliases it answers for.
std::string large_model_description(std::size_t extra);

// The CSV as rows of fields (simple: no quoted commas in numeric tests).
std::vector<std::vector<std::string>> csv_rows(const std::string& text);

// a followed by b (command-line arguments).
std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b);
// Lines in a text (its newlines).
std::size_t count_lines(const std::string& text);

}  // namespace master_test
