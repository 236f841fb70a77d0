#include "test_support.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zip.h>

namespace fs = std::filesystem;

namespace master_test {

Sandbox::Sandbox() {
    std::string base = (fs::temp_directory_path() / "rotorsim-master-test-XXXXXX").string();
    if (!mkdtemp(base.data())) throw std::runtime_error("mkdtemp failed");
    root = base;
    tmp = root + "/tmp";
    cwd = root + "/cwd";
    files = root + "/files";
    fs::create_directories(tmp);
    fs::create_directories(cwd);
    fs::create_directories(files);
}

Sandbox::~Sandbox() {
    std::error_code ec;
    fs::remove_all(root, ec);
}

std::vector<std::string> Sandbox::listing(const std::string& dir) {
    std::vector<std::string> out;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it)
        out.push_back(fs::relative(it->path(), dir).string());
    std::sort(out.begin(), out.end());
    return out;
}

int start_master(const Sandbox& sb, const std::vector<std::string>& args) {
    const std::string out_file = sb.root + "/stdout.txt", err_file = sb.root + "/stderr.txt";
    pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        if (chdir(sb.cwd.c_str()) != 0) _exit(126);
        setenv("TMPDIR", sb.tmp.c_str(), 1);
        int o = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        int e = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        dup2(o, 1);
        dup2(e, 2);
        std::vector<char*> argv;
        std::string exe = ROTORSIM_MASTER_EXE;
        argv.push_back(exe.data());
        std::vector<std::string> copy = args;
        for (auto& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(exe.c_str(), argv.data());
        _exit(127);
    }
    return pid;
}

RunOutput wait_master(const Sandbox& sb, int pid) {
    const std::string out_file = sb.root + "/stdout.txt", err_file = sb.root + "/stderr.txt";
    int status = 0;
    struct rusage ru {};
    wait4(pid, &status, 0, &ru);
    RunOutput r;
    r.max_rss_kb = ru.ru_maxrss;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = read_text(out_file);
    r.err = read_text(err_file);
    fs::remove(out_file);
    fs::remove(err_file);
    return r;
}

RunOutput run_master(const Sandbox& sb, const std::vector<std::string>& args) {
    return wait_master(sb, start_master(sb, args));
}

bool becomes_empty(const std::string& dir, double seconds) {
    // The clean-up process may be removing entries while we list them: a listing that fails on a
    // vanished entry means "not empty yet".
    auto empty_now = [&] {
        try {
            return Sandbox::listing(dir).empty();
        } catch (const fs::filesystem_error&) {
            return false;
        }
    };
    for (int i = 0; i <= static_cast<int>(seconds * 100); ++i) {
        if (empty_now()) return true;
        usleep(10000);
    }
    return empty_now();
}

void write_zip(const std::string& path, const std::vector<ZipEntry>& entries) {
    int err = 0;
    zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
    if (!z) throw std::runtime_error("zip_open failed for " + path);
    for (const auto& e : entries) {
        zip_int64_t idx = -1;
        if (!e.name.empty() && e.name.back() == '/') {
            idx = zip_dir_add(z, e.name.c_str(), ZIP_FL_ENC_RAW);
            if (idx < 0) throw std::runtime_error("zip_dir_add failed for " + e.name + ": " + zip_strerror(z));
        } else {
            // libzip copies the buffer only at zip_close; keep it alive with a heap copy it frees
            // (it frees none of length 0: pass no buffer then).
            char* buf = nullptr;
            if (!e.data.empty()) {
                buf = static_cast<char*>(std::malloc(e.data.size()));
                std::copy(e.data.begin(), e.data.end(), buf);
            }
            zip_source_t* src = zip_source_buffer(z, buf, e.data.size(), buf ? 1 : 0);
            idx = zip_file_add(z, e.name.c_str(), src, ZIP_FL_ENC_RAW | ZIP_FL_OVERWRITE);
            if (idx < 0) {
                zip_source_free(src);
                throw std::runtime_error("zip_file_add failed for " + e.name + ": " + zip_strerror(z));
            }
        }
        mode_t mode = e.unix_mode ? *e.unix_mode : e.symlink ? (S_IFLNK | 0777) : (S_IFREG | 0644);
        zip_file_set_external_attributes(z, static_cast<zip_uint64_t>(idx), 0, ZIP_OPSYS_UNIX,
                                         static_cast<zip_uint32_t>(mode) << 16);
    }
    if (zip_close(z) != 0) throw std::runtime_error("zip_close failed for " + path);
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void write_text(const std::string& path, const std::string& text) {
    fs::create_directories(fs::path(path).parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

std::string test_fmu(const std::string& name) { return std::string(MASTER_TEST_FMU_DIR) + "/" + name + ".fmu"; }
std::string test_so(const std::string& name) { return std::string(MASTER_TEST_SO_DIR) + "/" + name + ".so"; }
std::string test_xml(const std::string& name) {
    return read_text(std::string(MASTER_TEST_SRC_DIR) + "/fmus/" + name + ".xml");
}

void write_fmu(const std::string& path, const std::string& xml, const std::string& so_from, const std::string& so_as) {
    std::vector<ZipEntry> e{{"modelDescription.xml", xml, false}};
    if (!so_from.empty()) e.push_back({"binaries/linux64/" + so_as + ".so", read_text(test_so(so_from)), false});
    write_zip(path, e);
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
    auto pos = s.find(from);
    if (pos == std::string::npos) throw std::runtime_error("replace: \"" + from + "\" not found");
    return s.replace(pos, from.size(), to);
}

std::string large_model_description(std::size_t extra) {
    static const char* const subsystems[] = {"mainRotor.blade", "tailRotor.blade", "fuselage.panel", "engine.stage",
                                             "gearbox.mesh", "flightControls.actuator", "landingGear.strut"};
    static const char* const units[] = {"rad", "rad/s", "N", "N.m", "kg", "Pa", "K"};
    std::string vars, outputs, derivatives, initial;
    vars.reserve(extra * 160);
    char buf[512];
    std::size_t prev_state = 0;
    for (std::size_t k = 0; k < extra; ++k) {
        const std::size_t index = 13 + k;  // Feedthrough's own variables are 1..12
        const unsigned cls = static_cast<unsigned>(k % 100);
        const std::string name = std::string(subsystems[k % 7]) + "[" + std::to_string(k / 1000 + 1) +
                                 "].elem[" + std::to_string(k % 1000 + 1) + "]";
        const char* unit = units[k % 7];
        const unsigned long vr = 1000 + k;
        if (cls == 0) {  // output: an alias of x (vr 4), the only extra value the library is asked for
            std::snprintf(buf, sizeof buf,
                          "    <ScalarVariable name=\"%s.y\" valueReference=\"4\" description=\"Monitored "
                          "output of the element\" causality=\"output\"><Real unit=\"m\"/></ScalarVariable>\n",
                          name.c_str());
            outputs += "      <Unknown index=\"" + std::to_string(index) + "\" dependencies=\"\"/>\n";
            initial += "      <Unknown index=\"" + std::to_string(index) + "\"/>\n";
        } else if (cls <= 10 && cls % 2 == 1) {  // state, initial exact
            std::snprintf(buf, sizeof buf,
                          "    <ScalarVariable name=\"%s.s\" valueReference=\"%lu\" description=\"Deflection "
                          "state\" initial=\"exact\"><Real unit=\"m\" start=\"0\"/></ScalarVariable>\n",
                          name.c_str(), vr);
            prev_state = index;
        } else if (cls <= 10) {  // derivative of the state just before
            std::snprintf(buf, sizeof buf,
                          "    <ScalarVariable name=\"%s.der_s\" valueReference=\"%lu\" description=\"Deflection "
                          "rate\"><Real unit=\"m/s\" derivative=\"%zu\"/></ScalarVariable>\n",
                          name.c_str(), vr, prev_state);
            derivatives += "      <Unknown index=\"" + std::to_string(index) + "\"/>\n";
            initial += "      <Unknown index=\"" + std::to_string(index) + "\"/>\n";
        } else if (cls <= 35) {  // Real parameter
            std::snprintf(buf, sizeof buf,
                          "    <ScalarVariable name=\"%s.p%u\" valueReference=\"%lu\" description=\"Design "
                          "parameter\" causality=\"parameter\" variability=\"fixed\"><Real unit=\"%s\" "
                          "start=\"%.6g\"/></ScalarVariable>\n",
                          name.c_str(), cls, vr, unit, 0.125 * static_cast<double>(k % 97));
        } else if (cls <= 37) {  // Integer parameter
            std::snprintf(buf, sizeof buf,
                          "    <ScalarVariable name=\"%s.n%u\" valueReference=\"%lu\" causality=\"parameter\" "
                          "variability=\"tunable\"><Integer start=\"3\"/></ScalarVariable>\n",
                          name.c_str(), cls, vr);
        } else if (cls == 38) {  // Boolean parameter
            std::snprintf(buf, sizeof buf,
                          "    <ScalarVariable name=\"%s.enabled\" valueReference=\"%lu\" causality=\"parameter\" "
                          "variability=\"fixed\"><Boolean start=\"true\"/></ScalarVariable>\n",
                          name.c_str(), vr);
        } else if (cls <= 40) {  // calculated parameter
            std::snprintf(buf, sizeof buf,
                          "    <ScalarVariable name=\"%s.c%u\" valueReference=\"%lu\" description=\"Derived "
                          "parameter\" causality=\"calculatedParameter\" variability=\"fixed\"><Real "
                          "unit=\"%s\"/></ScalarVariable>\n",
                          name.c_str(), cls, vr, unit);
            initial += "      <Unknown index=\"" + std::to_string(index) + "\"/>\n";
        } else if (cls <= 45) {  // discrete Integer local
            std::snprintf(buf, sizeof buf,
                          "    <ScalarVariable name=\"%s.mode%u\" valueReference=\"%lu\" variability=\"discrete\">"
                          "<Integer/></ScalarVariable>\n",
                          name.c_str(), cls, vr);
        } else {  // continuous Real local
            std::snprintf(buf, sizeof buf,
                          "    <ScalarVariable name=\"%s.v%u\" valueReference=\"%lu\" description=\"Internal "
                          "signal\"><Real unit=\"%s\"/></ScalarVariable>\n",
                          name.c_str(), cls, vr, unit);
        }
        vars += buf;
    }
    std::string xml = test_xml("Feedthrough");
    std::string unit_defs;
    for (const char* u : units) unit_defs += "    <Unit name=\"" + std::string(u) + "\"/>\n";
    xml = replace(xml, "  </UnitDefinitions>", unit_defs + "  </UnitDefinitions>");
    xml = replace(xml, "  </ModelVariables>", vars + "  </ModelVariables>");
    xml = replace(xml, "    </Outputs>\n", outputs + "    </Outputs>\n" +
                                               (derivatives.empty() ? std::string()
                                                                    : "    <Derivatives>\n" + derivatives +
                                                                          "    </Derivatives>\n"));
    xml = replace(xml, "    </InitialUnknowns>", initial + "    </InitialUnknowns>");
    return xml;
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::string cell;
        std::istringstream ls(line);
        while (std::getline(ls, cell, ',')) f.push_back(cell);
        if (!line.empty() && line.back() == ',') f.push_back("");
        rows.push_back(f);
    }
    return rows;
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

std::size_t count_lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace master_test
