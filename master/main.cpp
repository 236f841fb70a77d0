#include <cstring>

#include "master/cli.hpp"
#include "master/fmu_worker.hpp"

int main(int argc, char** argv) {
    // --isolate re-executes this binary as an FMU worker (hidden; not a CLI subcommand).
    if (argc >= 2 && std::strcmp(argv[1], rotorsim::master::kWorkerSubcommand) == 0)
        return rotorsim::master::fmu_worker_main(argc, argv);
    return rotorsim::master::run_cli(argc, argv);
}
