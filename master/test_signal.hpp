#pragma once
// The shapes of the test signals flight-test engineers put on a control or a parameter (the
// --events file, test_inputs.hpp): step, ramp, doublet, 3-2-1-1 and frequency sweep. Each is a
// function of time giving what it ADDS to the variable's value; nothing here knows of FMUs.
#include <vector>

namespace rotorsim::master {

enum class SignalShape { Step, Ramp, Doublet, M3211, Sweep };
enum class SweepLaw { Linear, Exponential };

struct TestSignal {
    SignalShape shape = SignalShape::Step;
    double start = 0;      // t_e, the event time
    double amplitude = 0;  // step, ramp: the change; doublet, 3211: the pulse height; sweep: sine amplitude
    double duration = 0;   // ramp: time to reach the change; doublet, 3211: the pulse width w; sweep: length T
    double f0 = 0, f1 = 0;  // sweep: start and end frequency, Hz
    SweepLaw law = SweepLaw::Exponential;

    // The contribution at time t (tau = t - t_e):
    //   step     A for tau >= 0
    //   ramp     A * min(tau / D, 1) for tau >= 0
    //   doublet  +A on [0, w), -A on [w, 2w), then 0
    //   3211     +A on [0, 3w), -A on [3w, 5w), +A on [5w, 6w), -A on [6w, 7w), then 0
    //   sweep    A sin(sweep_phase(tau)) on [0, T], then 0
    // and 0 before t_e. A jump (t_e, a pulse edge, the end of a sweep) counts as reached when
    // t >= jump - tol, so that one on the communication grid is not missed because t0 + i*h
    // rounded a little below it.
    double value(double t, double tol) const;
    // The times where the signal jumps (t_e of a step, the pulse edges), for the warning about
    // jumps that fall between communication points. Ramps and sweeps start continuously.
    std::vector<double> jumps() const;
};

// Phase (rad) of a sweep tau seconds after its start (0 <= tau <= T), with instantaneous
// frequency f(tau) = phase'(tau) / (2 pi):
//   linear       f = f0 + (f1 - f0) tau / T          phase = 2 pi (f0 tau + (f1 - f0) tau^2 / (2T))
//   exponential  f = f0 r^(tau/T), r = f1 / f0       phase = 2 pi f0 T (r^(tau/T) - 1) / ln r
// (equal time per octave; with f1 = f0 both are the sine 2 pi f0 tau).
double sweep_phase(double tau, double f0, double f1, double duration, SweepLaw law);

}  // namespace rotorsim::master
