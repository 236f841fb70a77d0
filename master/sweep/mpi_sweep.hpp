#pragma once
// The sweep across MPI ranks (Open MPI from Debian; built when CMake finds MPI, absent
// otherwise). Started as `mpirun -n N rotorsim-master sweep ...`: rank 0 reads the plan, hands
// one run at a time to whichever worker rank is free (dynamic: a slow run does not hold up the
// others) and gathers every report; ranks 1..N-1 each run one `rotorsim-master run` child at a
// time and send back its summary row. The table is the one a local sweep writes (rows in run
// order). Rank 0 only dispatches, so give one rank more than the cores to be kept busy. Each
// rank's runs write below its own temporary folder; with --results the folder must be shared
// (one file system) for all results to land in one place.
#include <atomic>
#include <string>
#include <vector>

#include "master/sweep/sweep.hpp"

namespace rotorsim::master::sweep {

class MpiSession {
public:
    // MPI_Init only when this process was started by mpirun with more than one rank. Without MPI
    // support such a start is refused (every rank would make every run).
    MpiSession();
    ~MpiSession();  // MPI_Finalize
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    bool active() const { return size_ > 1; }
    bool is_worker() const { return active() && rank_ > 0; }
    int rank() const { return rank_; }
    int size() const { return size_; }

private:
    int rank_ = 0, size_ = 1;
    bool initialised_ = false;
};

// Rank 0.
void mpi_dispatch(const SweepContext& ctx, const MpiSession& mpi, const std::vector<std::size_t>& indices,
                  const std::atomic<bool>& interrupted, SummaryTable& table, Progress& progress, std::string& abort);
// Ranks 1..N-1: until rank 0 says stop.
void mpi_worker(const SweepContext& ctx, const MpiSession& mpi, const std::atomic<bool>& interrupted);

// Rank 0 giving up before the dispatch: every worker is told to stop.
void mpi_release_workers(const MpiSession& mpi);

// Whether this binary was built with MPI.
bool mpi_available();

}  // namespace rotorsim::master::sweep
