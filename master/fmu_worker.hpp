#pragma once
// The fmu-worker process of --isolate: the master re-executes itself as
// "<exe> fmu-worker <master pid> <instance>" with a socket on fd 3, and this loop loads the FMU
// library (Fmi2Library, the same code as in-process) and makes each FMI call the master asks
// for, so a crash or an endless loop inside the FMU ends only this process.
namespace rotorsim::master {

// The hidden subcommand's name (argv[1]); main() dispatches on it before parsing the CLI.
inline constexpr const char* kWorkerSubcommand = "fmu-worker";
// The socket to the master, where the spawn puts it.
inline constexpr int kWorkerFd = 3;

// Runs the worker until the master closes the socket; returns the exit status.
int fmu_worker_main(int argc, char** argv);

}  // namespace rotorsim::master
