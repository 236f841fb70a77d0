#pragma once
// SVG plots of a sweep through gnuplot (Debian package gnuplot-nox): trimmed controls, attitudes,
// flapping and power; Padfield derivatives; eigenvalue loci. Published data are overlaid where
// they exist (Bo105 flight test, Padfield 1996 via config notes §3; CR-3144 hover). The data
// (.dat) and the gnuplot script (.gp) are always written; the SVGs only when gnuplot is found.
#include <string>
#include <vector>

#include "cli/output.hpp"

namespace rotorsim::cli {

// Returns a one-line report ("wrote ... " or why not).
std::string write_plots(const std::string& dir, const std::string& command, const std::vector<PointAnalysis>& results,
                        const OutputSettings& settings);

bool gnuplot_available();

}  // namespace rotorsim::cli
