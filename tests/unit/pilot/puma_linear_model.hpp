#pragma once
// TEST-ONLY numerical linearisation of the blade-element helicopter for the SYCOS pilot, written
// before the analysis tool's linearisation was committed (issue 6, step 2); puma_sycos_test.cpp
// checks that it agrees with analysis::linearise_helicopter (measured: 1.7e-12 of max |A|). It trims with the committed
// analysis::trim, differentiates the model in Padfield's Euler-angle states with the spec §10.2
// steps (central differences: 0.2 m/s, 0.01 rad/s, 0.01 rad, 0.25 deg of control; rotor states
// 1e-3 rad, 1e-2 rad/s, 1e-3) and eliminates the rotor states quasi-statically (the thesis's
// case 1, analysis::eliminate_quasi_static). It is not a second trim tool: the trim is the library's.
#include <string>

#include "pilot/sycos.hpp"

namespace rotorsim::pilot::test {

// `vehicle`: a builtin configuration (puma, bo105); level flight at `speed` m/s, sea level, psi1 = 0.
LinearModelData linearise_vehicle(const std::string& vehicle, double speed);

}  // namespace rotorsim::pilot::test
