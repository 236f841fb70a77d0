#include "master/sweep/mpi_sweep.hpp"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "master/model_description.hpp"  // InputError

#ifdef ROTORSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace rotorsim::master::sweep {

namespace {

// The world size mpirun announces to its processes (Open MPI, or MPICH's Hydra), 1 otherwise.
int launcher_world_size() {
    for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
        if (const char* v = std::getenv(var)) return std::max(1, std::atoi(v));
    return 1;
}

}  // namespace

#ifdef ROTORSIM_HAVE_MPI

namespace {

constexpr int kTagWork = 1;
constexpr int kTagReport = 2;
constexpr std::int64_t kStop = -1;

// A report on the wire: index (8 bytes), status, pass, abort length (4 bytes), abort, row.
std::string encode(const RunReport& r) {
    std::string b(14, '\0');
    std::uint64_t i = r.index;
    std::uint32_t n = static_cast<std::uint32_t>(r.abort.size());
    std::memcpy(b.data(), &i, 8);
    b[8] = static_cast<char>(r.status);
    b[9] = r.pass ? 1 : 0;
    std::memcpy(b.data() + 10, &n, 4);
    return b + r.abort + r.row;
}

RunReport decode(const std::string& b) {
    RunReport r;
    std::uint64_t i = 0;
    std::uint32_t n = 0;
    std::memcpy(&i, b.data(), 8);
    std::memcpy(&n, b.data() + 10, 4);
    r.index = i;
    r.status = static_cast<RunStatus>(b[8]);
    r.pass = b[9] != 0;
    r.abort = b.substr(14, n);
    r.row = b.substr(14 + n);
    return r;
}

// Waits for a message without spinning a core (Open MPI's blocking receive polls): the ranks
// share the machine with the runs they start.
void wait_request(MPI_Request& req, MPI_Status* status) {
    int done = 0;
    for (;;) {
        MPI_Test(&req, &done, status);
        if (done) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
}

void send_work(int rank, std::int64_t index) { MPI_Send(&index, 1, MPI_INT64_T, rank, kTagWork, MPI_COMM_WORLD); }

}  // namespace

bool mpi_available() { return true; }

MpiSession::MpiSession() {
    if (launcher_world_size() <= 1) return;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    initialised_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
    if (initialised_) MPI_Finalize();
}

void mpi_dispatch(const SweepContext& /*ctx: the workers have their own*/, const MpiSession& mpi, const std::vector<std::size_t>& indices,
                  const std::atomic<bool>& interrupted, SummaryTable& table, Progress& progress, std::string& abort) {
    std::size_t next = 0;
    int outstanding = 0;
    for (int w = 1; w < mpi.size(); ++w) {
        if (next < indices.size()) {
            send_work(w, static_cast<std::int64_t>(indices[next++]));
            ++outstanding;
        } else {
            send_work(w, kStop);
        }
    }
    while (outstanding > 0) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, kTagReport, MPI_COMM_WORLD, &flag, &st);
        if (!flag) {
            progress.update(table);
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            continue;
        }
        int bytes = 0;
        MPI_Get_count(&st, MPI_CHAR, &bytes);
        std::string buf(static_cast<std::size_t>(bytes), '\0');
        MPI_Recv(buf.data(), bytes, MPI_CHAR, st.MPI_SOURCE, kTagReport, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        --outstanding;
        RunReport r = decode(buf);
        if (!r.abort.empty() && abort.empty()) abort = r.abort;
        table.add(r);
        progress.update(table);
        const bool stopping = interrupted.load() || !abort.empty();
        if (!stopping && next < indices.size()) {
            send_work(st.MPI_SOURCE, static_cast<std::int64_t>(indices[next++]));
            ++outstanding;
        } else {
            send_work(st.MPI_SOURCE, kStop);
        }
    }
}

void mpi_release_workers(const MpiSession& mpi) {
    if (!mpi.active() || mpi.is_worker()) return;
    for (int w = 1; w < mpi.size(); ++w) send_work(w, kStop);
}

void mpi_worker(const SweepContext& ctx, const MpiSession& mpi, const std::atomic<bool>& interrupted) {
    (void)mpi;
    for (;;) {
        std::int64_t index = kStop;
        MPI_Request req;
        MPI_Irecv(&index, 1, MPI_INT64_T, 0, kTagWork, MPI_COMM_WORLD, &req);
        wait_request(req, MPI_STATUS_IGNORE);
        if (index == kStop) return;
        RunProcess p(ctx.command(static_cast<std::size_t>(index)));
        while (!p.poll()) {
            if (interrupted.load()) p.interrupt();
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        std::string msg = encode(ctx.report(static_cast<std::size_t>(index), p.outcome()));
        MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kTagReport, MPI_COMM_WORLD);
    }
}

#else  // built without MPI

bool mpi_available() { return false; }

MpiSession::MpiSession() {
    if (launcher_world_size() > 1)
        throw InputError("sweep: started by mpirun with several ranks, but this rotorsim-master was built without MPI "
                         "(install libopenmpi-dev and rebuild); every rank would make every run");
}

MpiSession::~MpiSession() = default;

void mpi_dispatch(const SweepContext&, const MpiSession&, const std::vector<std::size_t>&, const std::atomic<bool>&,
                  SummaryTable&, Progress&, std::string&) {}
void mpi_worker(const SweepContext&, const MpiSession&, const std::atomic<bool>&) {}
void mpi_release_workers(const MpiSession&) {}

#endif

}  // namespace rotorsim::master::sweep
