#include "ode/cvode_integrator.hpp"

#include <cmath>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace rotorsim::ode {

namespace {
// CVODE's name for a return flag. SUNDIALS 6 CVodeGetReturnFlagName returns a string it
// malloc'ed for the caller, so every failure message leaked it; copy and free it here.
std::string flag_name(int flag) {
    char* name = CVodeGetReturnFlagName(flag);
    std::string s = name ? name : "flag " + std::to_string(flag);
    std::free(name);
    return s;
}
}  // namespace

struct CvodeIntegrator::Impl {
    RightHandSide rhs;
    CvodeSettings settings;
    SUNContext context = nullptr;
    N_Vector y = nullptr;
    SUNMatrix jacobian = nullptr;
    SUNLinearSolver solver = nullptr;
    void* cvode = nullptr;
    bool started = false;
    std::exception_ptr rhs_failure;  // an exception from the model, rethrown after CVode returns

    static int f(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
        auto* self = static_cast<Impl*>(user);
        const auto n = static_cast<std::size_t>(N_VGetLength_Serial(y));
        std::span<const double> x(N_VGetArrayPointer_Serial(y), n);
        std::span<double> xdot(N_VGetArrayPointer_Serial(ydot), n);
        try {
            self->rhs(t, x, xdot);
        } catch (...) {
            self->rhs_failure = std::current_exception();
            return -1;  // unrecoverable: the model itself refused
        }
        for (double v : xdot)
            if (!std::isfinite(v)) return 1;  // recoverable: CVODE retries with a smaller step
        return 0;
    }

    static void check(int flag, const char* what) {
        if (flag < 0) throw IntegrationError(std::string("CVODE ") + what + " failed: " + flag_name(flag));
    }
};

CvodeIntegrator::CvodeIntegrator(std::size_t size, RightHandSide rhs, CvodeSettings settings)
    : size_(size), impl_(std::make_unique<Impl>()) {
    impl_->rhs = std::move(rhs);
    impl_->settings = settings;
    if (SUNContext_Create(nullptr, &impl_->context) != 0) throw IntegrationError("SUNContext_Create failed");
    impl_->y = N_VNew_Serial(static_cast<sunindextype>(size), impl_->context);
    impl_->cvode = CVodeCreate(CV_BDF, impl_->context);
    if (!impl_->y || !impl_->cvode) throw IntegrationError("CVODE allocation failed");
    N_VConst(0.0, impl_->y);
}

CvodeIntegrator::~CvodeIntegrator() {
    if (impl_->cvode) CVodeFree(&impl_->cvode);
    if (impl_->solver) SUNLinSolFree(impl_->solver);
    if (impl_->jacobian) SUNMatDestroy(impl_->jacobian);
    if (impl_->y) N_VDestroy(impl_->y);
    if (impl_->context) SUNContext_Free(&impl_->context);
}

void CvodeIntegrator::integrate(double t0, double t1, std::span<double> x) {
    if (x.size() != size_) throw IntegrationError("state vector has the wrong size");
    if (!(t1 > t0)) throw IntegrationError("integration interval is empty or reversed");
    if (size_ == 0) return;
    auto& m = *impl_;
    std::copy(x.begin(), x.end(), N_VGetArrayPointer_Serial(m.y));
    if (!m.started) {
        Impl::check(CVodeInit(m.cvode, &Impl::f, t0, m.y), "CVodeInit");
        Impl::check(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
        Impl::check(CVodeSStolerances(m.cvode, m.settings.relative_tolerance, m.settings.absolute_tolerance),
                    "CVodeSStolerances");
        m.jacobian = SUNDenseMatrix(static_cast<sunindextype>(size_), static_cast<sunindextype>(size_), m.context);
        m.solver = SUNLinSol_Dense(m.y, m.jacobian, m.context);
        Impl::check(CVodeSetLinearSolver(m.cvode, m.solver, m.jacobian), "CVodeSetLinearSolver");
        Impl::check(CVodeSetMaxNumSteps(m.cvode, 100000), "CVodeSetMaxNumSteps");
        if (m.settings.max_step > 0) Impl::check(CVodeSetMaxStep(m.cvode, m.settings.max_step), "CVodeSetMaxStep");
        m.started = true;
    } else {
        Impl::check(CVodeReInit(m.cvode, t0, m.y), "CVodeReInit");
    }
    // Never step past t1: the model may not be defined beyond the communication point.
    Impl::check(CVodeSetStopTime(m.cvode, t1), "CVodeSetStopTime");
    m.rhs_failure = nullptr;
    sunrealtype t_reached = t0;
    const int flag = CVode(m.cvode, t1, m.y, &t_reached, CV_NORMAL);
    if (m.rhs_failure) std::rethrow_exception(m.rhs_failure);
    if (flag < 0)
        throw IntegrationError(std::string("CVODE failed at t = ") + std::to_string(t_reached) + " s: " +
                               flag_name(flag));
    const double* y = N_VGetArrayPointer_Serial(m.y);
    for (std::size_t i = 0; i < size_; ++i)
        if (!std::isfinite(y[i])) throw IntegrationError("state " + std::to_string(i) + " became non-finite");
    std::copy(y, y + size_, x.begin());
}

}  // namespace rotorsim::ode
