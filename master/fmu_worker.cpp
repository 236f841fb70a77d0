#include "master/fmu_worker.hpp"

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <sys/prctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "master/direct_calls.hpp"
#include "master/worker_protocol.hpp"

namespace rotorsim::master {
namespace {

using namespace worker_protocol;

// One worker serves one instance: the library, the calls and reusable buffers.
class Worker {
public:
    explicit Worker(int fd) : fd_(fd) {}

    // Serves requests until the master closes the socket (normal end) or a frame is garbled.
    int serve() {
        while (recv_frame(fd_, in_)) {
            Reader r(in_.data(), in_.size());
            out_.begin();
            try {
                handle(r);
            } catch (const ProtocolError& e) {
                std::fprintf(stderr, "rotorsim-master: fmu-worker: garbled request from the master: %s\n", e.what());
                return 3;
            }
            out_.finish();
            if (!send_all(fd_, out_.data(), out_.size())) return 0;  // the master is gone
        }
        // The master frees the instance before it closes the socket; unloading the library now
        // runs its destructors here, as dlclose does in-process.
        calls_.reset();
        lib_.reset();
        return 0;
    }

private:
    void status(fmi2Status s) { out_.put<std::int32_t>(s); }
    static bool ok(fmi2Status s) { return s == fmi2OK || s == fmi2Warning; }
    DirectCalls& calls() {
        if (!calls_) throw ProtocolError("FMI call before Load");
        return *calls_;
    }
    // The value references of an array request, then the count.
    std::size_t read_vr(Reader& r) {
        r.get_array(vr_);
        return vr_.size();
    }

    void handle(Reader& r) {
        auto op = static_cast<Op>(r.get<std::uint8_t>());
        switch (op) {
        case Op::Load: {
            std::string so = r.get_string(), display = r.get_string(), entry = r.get_string();
            try {
                lib_ = std::make_unique<Fmi2Library>(so, display, entry);
                calls_ = std::make_unique<DirectCalls>(lib_->api());
                out_.put<std::int32_t>(0);
                out_.put_string("");
            } catch (const std::exception& e) {  // InputError: the master rethrows the message
                out_.put<std::int32_t>(1);
                out_.put_string(e.what());
            }
            return;
        }
        case Op::Instantiate: {
            std::string name = r.get_string(), guid = r.get_string(), uri = r.get_string();
            bool logging = r.get<std::uint8_t>() != 0;
            out_.put<std::int32_t>(calls().instantiate(name, guid, uri, logging) ? 0 : 1);
            return;
        }
        case Op::SetDebugLogging: return status(calls().set_debug_logging_all(r.get<std::uint8_t>() != 0));
        case Op::SetupExperiment: {
            bool tol_defined = r.get<std::uint8_t>() != 0;
            double tol = r.get<double>(), start = r.get<double>();
            bool stop_defined = r.get<std::uint8_t>() != 0;
            double stop = r.get<double>();
            return status(calls().setup_experiment(tol_defined, tol, start, stop_defined, stop));
        }
        case Op::EnterInitializationMode: return status(calls().enter_initialization_mode());
        case Op::ExitInitializationMode: return status(calls().exit_initialization_mode());
        case Op::DoStep: {
            double t = r.get<double>(), h = r.get<double>();
            bool no_set_prior = r.get<std::uint8_t>() != 0;
            return status(calls().do_step(t, h, no_set_prior));
        }
        case Op::GetFMUstate: {
            auto state = reinterpret_cast<fmi2FMUstate>(static_cast<std::uintptr_t>(r.get<std::uint64_t>()));
            fmi2Status s = calls().get_fmu_state(&state);
            status(s);
            if (ok(s)) out_.put<std::uint64_t>(reinterpret_cast<std::uintptr_t>(state));
            return;
        }
        case Op::SetFMUstate:
            return status(calls().set_fmu_state(
                reinterpret_cast<fmi2FMUstate>(static_cast<std::uintptr_t>(r.get<std::uint64_t>()))));
        case Op::FreeFMUstate: {
            auto state = reinterpret_cast<fmi2FMUstate>(static_cast<std::uintptr_t>(r.get<std::uint64_t>()));
            return status(calls().free_fmu_state(&state));
        }
        case Op::Terminate: return status(calls().terminate());
        case Op::FreeInstance:
            if (calls().alive()) calls().free_instance();
            return status(fmi2OK);
        case Op::GetBooleanStatus: {
            int v = 0;
            fmi2Status s = calls().get_boolean_status(static_cast<fmi2StatusKind>(r.get<std::int32_t>()), &v);
            status(s);
            if (ok(s)) out_.put<std::int32_t>(v);
            return;
        }
        case Op::GetRealStatus: {
            double v = 0;
            fmi2Status s = calls().get_real_status(static_cast<fmi2StatusKind>(r.get<std::int32_t>()), &v);
            status(s);
            if (ok(s)) out_.put<double>(v);
            return;
        }
        case Op::GetReal: {
            std::size_t n = read_vr(r);
            real_.resize(n);
            fmi2Status s = calls().get_real(vr_.data(), n, real_.data());
            status(s);
            if (ok(s)) out_.put_array(real_.data(), n);
            return;
        }
        case Op::GetInteger:
        case Op::GetBoolean: {
            std::size_t n = read_vr(r);
            int_.resize(n);
            fmi2Status s = op == Op::GetInteger ? calls().get_integer(vr_.data(), n, int_.data())
                                                : calls().get_boolean(vr_.data(), n, int_.data());
            status(s);
            if (ok(s)) out_.put_array(int_.data(), n);
            return;
        }
        case Op::GetString: {
            std::size_t n = read_vr(r);
            str_.resize(n);
            fmi2Status s = calls().get_string(vr_.data(), n, str_.data());
            status(s);
            if (ok(s)) out_.put_strings(str_.data(), n);
            return;
        }
        case Op::SetReal: {
            std::size_t n = read_vr(r);
            r.get_array(real_);
            if (real_.size() != n) throw ProtocolError("SetReal: counts differ");
            return status(calls().set_real(vr_.data(), n, real_.data()));
        }
        case Op::SetInteger:
        case Op::SetBoolean: {
            std::size_t n = read_vr(r);
            r.get_array(int_);
            if (int_.size() != n) throw ProtocolError("SetInteger/SetBoolean: counts differ");
            return status(op == Op::SetInteger ? calls().set_integer(vr_.data(), n, int_.data())
                                               : calls().set_boolean(vr_.data(), n, int_.data()));
        }
        case Op::SetString: {
            std::size_t n = read_vr(r);
            if (r.count(8) != n) throw ProtocolError("SetString: counts differ");
            str_.resize(n);
            for (auto& s : str_) r.get_string(s);
            return status(calls().set_string(vr_.data(), n, str_.data()));
        }
        }
        throw ProtocolError("unknown request " + std::to_string(static_cast<int>(op)));
    }

    int fd_;
    std::unique_ptr<Fmi2Library> lib_;
    std::unique_ptr<DirectCalls> calls_;
    std::vector<char> in_;
    Writer out_;
    std::vector<fmi2ValueReference> vr_;
    std::vector<double> real_;
    std::vector<int> int_;
    std::vector<std::string> str_;
};

}  // namespace

int fmu_worker_main(int argc, char** argv) {
    struct stat st{};
    if (argc < 3 || fstat(kWorkerFd, &st) != 0 || !S_ISSOCK(st.st_mode)) {
        std::fprintf(stderr, "rotorsim-master: %s: internal subcommand, started by \"run --isolate\"\n",
                     kWorkerSubcommand);
        return 2;
    }
    // Die with the master whatever kills it (even SIGKILL, where it cannot clean up); if it is
    // already gone by now, PDEATHSIG would never fire, so check the parent is still the one.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != static_cast<pid_t>(std::strtol(argv[2], nullptr, 10))) return 1;
    // Ctrl-C reaches the whole process group: the master decides when its workers end (it
    // stops between steps and frees them), so the worker must not die first.
    std::signal(SIGINT, SIG_IGN);
    std::signal(SIGTERM, SIG_IGN);
    return Worker(kWorkerFd).serve();
}

}  // namespace rotorsim::master
