#pragma once
// The pilot subcommands of the rotorsim tool:
//   rotorsim pilot-model <vehicle> [--speed 20] [--set name=value ...]
//       the SYCOS pilot's linear model file (pilot/sycos.hpp format) on stdout;
//   rotorsim pilot-loop <vehicle> [--speed 5:40:5] [--set name=value ...] [--pilot-model FILE |
//       --pilot-speed 20] [--pilot name=value ...] [--servo-bandwidth 15] [--transport 1]
//       [--rotor unsteady|steady] [--format table|csv]
//       the stability of the pilot-vehicle loop (pilot/closed_loop.hpp) at each speed: the flown
//       vehicle (with --set) against the pilot's model of the nominal one. Exit status 0: stable
//       at every speed, 3: unstable at some, 2: a trim failed, 1: usage or model error.
#include <CLI/CLI.hpp>

namespace rotorsim::cli {

struct PilotCommands;

// Registers the subcommands on `app`; `run_pilot_command` runs the one parsed (returns -1 if
// neither was).
PilotCommands* add_pilot_commands(CLI::App& app);
int run_pilot_command(PilotCommands* p);

}  // namespace rotorsim::cli
