#pragma once
// Variable-step integration of x' = f(t, x) with SUNDIALS CVODE (BDF, dense Newton), the
// default integrator inside an FMU's communication step. Each integrator owns its own SUNDIALS
// context, so FMU instances share no mutable state.
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>

namespace rotorsim::ode {

class IntegrationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

using RightHandSide = std::function<void(double t, std::span<const double> x, std::span<double> xdot)>;

struct CvodeSettings {
    double relative_tolerance = 1e-6;
    double absolute_tolerance = 1e-9;
    double max_step = 0.0;  // 0: no limit
};

class CvodeIntegrator {
public:
    CvodeIntegrator(std::size_t size, RightHandSide rhs, CvodeSettings settings);
    ~CvodeIntegrator();
    CvodeIntegrator(const CvodeIntegrator&) = delete;
    CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

    // Integrate x from t0 to exactly t1 (t1 > t0). The method restarts at t0 (CVodeReInit): the
    // caller's inputs may jump at t0, and a restart makes the result a function of (t0, x) alone,
    // which is what lets a restored FMU state reproduce a run bit for bit.
    // Throws IntegrationError (with CVODE's reason) and leaves x unchanged on failure.
    void integrate(double t0, double t1, std::span<double> x);

    std::size_t size() const { return size_; }

private:
    struct Impl;
    std::size_t size_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rotorsim::ode
