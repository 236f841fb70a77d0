# Precompiled headers for the targets whose files all parse the same heavy headers (issue 17: CI
# time). A precompiled header changes nothing in what is compiled, only how often it is parsed:
# Eigen, GoogleTest, CLI11 and fmt are header-heavy, and parsing them is a third to a half of the
# compile time of a typical file here (gcc -ftime-report: "phase parsing" 42 % of
# src/cli/pilot_commands.cpp at -O3).
#
#   rotorsim_precompile(<target> <set>)                  its own precompiled header
#   rotorsim_precompile(<target> <set> REUSE <other>)    <other>'s (same flags: the unit tests)
#
# <set> is one of the lists below. Only headers (nearly) every file of such a target includes
# anyway; a header in the list is parsed for every file of the target, so a rarely used heavy one
# (toml++, std::regex) would cost more than it saves. ROTORSIM_PCH=OFF builds without them (to
# check that every file still includes what it uses).
option(ROTORSIM_PCH "Precompile the heavy third-party headers (Eigen, GoogleTest, CLI11, fmt)" ON)

set(ROTORSIM_PCH_STD <algorithm> <cmath> <cstdio> <map> <memory> <numbers> <stdexcept> <string> <vector>)
set(ROTORSIM_PCH_SET_library ${ROTORSIM_PCH_STD} <array> <span> <Eigen/Dense>)
set(ROTORSIM_PCH_SET_cli ${ROTORSIM_PCH_STD} <Eigen/Dense> <CLI/CLI.hpp> <fmt/format.h>)
set(ROTORSIM_PCH_SET_master ${ROTORSIM_PCH_STD} <optional> <fmt/format.h>)
set(ROTORSIM_PCH_SET_gtest ${ROTORSIM_PCH_STD} <filesystem> <fstream> <sstream> <gtest/gtest.h>)
set(ROTORSIM_PCH_SET_gtest_eigen ${ROTORSIM_PCH_SET_gtest} <Eigen/Dense>)

function(rotorsim_precompile target set)
  if(NOT ROTORSIM_PCH)
    return()
  endif()
  cmake_parse_arguments(PCH "" "REUSE" "" ${ARGN})
  if(NOT DEFINED ROTORSIM_PCH_SET_${set})
    message(FATAL_ERROR "rotorsim_precompile(${target}): no header set '${set}'")
  endif()
  if(PCH_REUSE)
    target_precompile_headers(${target} REUSE_FROM ${PCH_REUSE})
  else()
    # Every target given here is C++ only (a C file would need the list behind a language genex).
    target_precompile_headers(${target} PRIVATE ${ROTORSIM_PCH_SET_${set}})
  endif()
endfunction()
