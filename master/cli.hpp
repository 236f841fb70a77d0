#pragma once
// The rotorsim-master command line. Exit codes: 0 success (including an FMU ending the run early
// with fmi2Discard + fmi2Terminated), 1 bad input, FMU failure or a difference found by
// compare/--expect, 2 usage error. Every failure is one line on stderr:
// "rotorsim-master: <file>: <element or entry>: <what>".
namespace rotorsim::master {

int run_cli(int argc, char** argv);

}  // namespace rotorsim::master
