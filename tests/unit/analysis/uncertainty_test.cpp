// Parameter-uncertainty study (analysis/uncertainty.hpp, seed 002 §6.5): the kinematic split
// against an analytic rigid body and against the coaxial's own loads, repeatability, block
// structure, the closed-form spread of a 2x2 mode, first-order eigenvalue perturbation theory,
// the exclusion of actuator modes, and the exact assignment.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "analysis/rotorcraft_linearise.hpp"
#include "analysis/rotorcraft_trim.hpp"
#include "analysis/uncertainty.hpp"
#include "math/linear_algebra.hpp"
#include "math/rotation.hpp"
#include "vehicle/rotorcraft_model.hpp"

using namespace rotorsim;
using namespace rotorsim::analysis;
using cd = std::complex<double>;

namespace {

const std::vector<std::string> kNames{"u", "w", "q", "theta", "v", "p", "phi", "r", "psi"};
constexpr double g = 9.80665;

// Indices of Padfield's states in kNames.
enum { U = 0, W = 1, Q = 2, TH = 3, V = 4, P = 5, PHI = 6, R = 7, PSI = 8 };

// A rigid body with loads linear in (v_c, omega): F/m = fa [v; omega] + f0, I^-1 M = ma [v; omega],
// under the full nonlinear equations (1)-(2) of the seed and the Euler kinematics, linearised by
// central differences (analysis::linearise) about a point with every velocity and rate nonzero.
struct AnalyticBody {
    Eigen::Matrix<double, 3, 6> fa = Eigen::Matrix<double, 3, 6>::Zero(), ma = Eigen::Matrix<double, 3, 6>::Zero();
    RigidBodyTrimState trim{18.0, -1.2, 2.5, 0.04, -0.03, 0.11, 9638.0, 33240.0, 25889.0, 2226.0};  // Puma inertias
    double roll = 0.1, pitch = -0.05;

    LinearModel linearise_it() const {
        Eigen::Matrix3d inertia;
        inertia << trim.ixx, 0, -trim.ixz, 0, trim.iyy, 0, -trim.ixz, 0, trim.izz;
        const Eigen::Matrix3d inv = inertia.inverse();
        auto f = [&](const Eigen::VectorXd& x, const Eigen::VectorXd&, Eigen::VectorXd& d) {
            const Eigen::Vector3d vc(x(U), x(V), x(W)), om(x(P), x(Q), x(R));
            Eigen::Matrix<double, 6, 1> y;
            y << vc, om;
            const double th = x(TH), ph = x(PHI);
            const Eigen::Vector3d grav(-g * std::sin(th), g * std::sin(ph) * std::cos(th), g * std::cos(ph) * std::cos(th));
            const Eigen::Vector3d vdot = -om.cross(vc) + fa * y + grav;
            const Eigen::Vector3d moment = inertia * (ma * y);
            const Eigen::Vector3d omdot = inv * (moment - om.cross(inertia * om));
            const Eigen::Vector3d er = math::euler_rates_from_body_rates({ph, th, x(PSI)}, om);
            d.resize(9);
            d << vdot.x(), vdot.z(), omdot.y(), er.y(), vdot.y(), omdot.x(), er.x(), omdot.z(), er.z();
        };
        Eigen::VectorXd x0(9);
        x0 << trim.u, trim.w, trim.q, pitch, trim.v, trim.p, roll, trim.r, 0.3;
        std::vector<Perturbation> steps(9, Perturbation{1e-3, false});
        LinearModel lin = linearise(f, x0, Eigen::VectorXd(), steps, {});
        lin.state_names = kNames;
        return lin;
    }
};

Eigen::Matrix<double, 3, 6> pattern(double seed) {
    Eigen::Matrix<double, 3, 6> m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 6; ++j) m(i, j) = std::sin(seed + 1.7 * i + 0.9 * j) * (i == j % 3 ? 1.0 : 0.4);
    return m;
}

// A hand-made 9-state model at hover (no kinematic terms) from the listed (row, column, value)
// entries; every other entry zero.
LinearModel hand_made(std::initializer_list<std::tuple<int, int, double>> entries) {
    LinearModel lin;
    lin.A = Eigen::MatrixXd::Zero(9, 9);
    for (const auto& [i, j, v] : entries) lin.A(i, j) = v;
    lin.state_names = kNames;
    return lin;
}

double max_displacement(const UncertaintyStudy& s, const std::string& c) {
    double m = 0;
    for (const auto& sp : s.cases[case_index(s, c)].spread) m = std::max(m, sp.max);
    return m;
}

}  // namespace

TEST(Uncertainty, partition_finds_the_states_by_name_in_any_order) {
    const std::vector<std::string> names{"u", "w", "q", "theta", "v", "p", "phi", "r", "psi", "act1", "act2"};
    const auto p = partition_states(names);
    EXPECT_EQ(p.velocity, (std::array<Eigen::Index, 3>{0, 4, 1}));
    EXPECT_EQ(p.rate, (std::array<Eigen::Index, 3>{5, 2, 7}));
    EXPECT_EQ(p.attitude, (std::array<Eigen::Index, 3>{6, 3, 8}));
    EXPECT_EQ(p.other, (std::vector<Eigen::Index>{9, 10}));
    EXPECT_THROW(partition_states({"u", "v", "w", "p", "r"}), std::invalid_argument);
}

TEST(Uncertainty, a_body_without_loads_has_zero_aerodynamic_blocks) {
    // Every entry of A1..A4 of this linearisation is kinematic or gyroscopic (trim rates and
    // velocities all nonzero, I_xz nonzero), and the split must remove all of it.
    AnalyticBody body;
    const LinearModel lin = body.linearise_it();
    const auto p = partition_states(lin.state_names);
    const auto aero = aerodynamic_blocks(lin.A, p, body.trim);
    double kinematic = 0;
    for (int b = 0; b < 4; ++b) {
        EXPECT_LT(aero[b].cwiseAbs().maxCoeff(), 1e-10) << aero_block_names()[b] << "\n" << aero[b];
        kinematic = std::max(kinematic, rigid_body_kinematic_jacobian(body.trim).block<3, 3>(3 * (b / 2), 3 * (b % 2)).cwiseAbs().maxCoeff());
    }
    EXPECT_GT(kinematic, 1.0);  // there was something to remove (u0 = 18 m/s in A2)
}

TEST(Uncertainty, a_known_aerodynamic_matrix_is_recovered_from_the_linearisation) {
    AnalyticBody body;
    body.fa = pattern(0.3);
    body.ma = pattern(2.1);
    const LinearModel lin = body.linearise_it();
    const auto aero = aerodynamic_blocks(lin.A, partition_states(lin.state_names), body.trim);
    for (int b = 0; b < 4; ++b) {
        const Eigen::Matrix3d expected = (b < 2 ? body.fa : body.ma).block<3, 3>(0, 3 * (b % 2));
        EXPECT_LT((aero[b] - expected).cwiseAbs().maxCoeff(), 1e-10) << aero_block_names()[b] << "\n" << aero[b]
                                                                      << "\nexpected\n" << expected;
    }
}

TEST(Uncertainty, the_same_seed_gives_identical_clouds_and_set_k_depends_only_on_seed_and_k) {
    AnalyticBody body;
    body.fa = pattern(0.3);
    body.ma = pattern(2.1);
    const LinearModel lin = body.linearise_it();
    UncertaintyOptions o;
    o.sets = 50;
    const auto a = run_uncertainty(lin, body.trim, o);
    const auto b = run_uncertainty(lin, body.trim, o);
    o.seed = 2;
    const auto c = run_uncertainty(lin, body.trim, o);
    o.seed = 1;
    o.sets = 20;
    const auto d = run_uncertainty(lin, body.trim, o);
    ASSERT_EQ(a.cases.size(), 5u);
    for (std::size_t k = 0; k < a.cases.size(); ++k) {
        EXPECT_TRUE(a.cases[k].assigned == b.cases[k].assigned) << a.cases[k].perturbation.name;
        EXPECT_FALSE(a.cases[k].assigned == c.cases[k].assigned) << a.cases[k].perturbation.name;
        EXPECT_TRUE(a.cases[k].assigned.topRows(20) == d.cases[k].assigned) << a.cases[k].perturbation.name;
    }
    // The draws themselves: U(-1, 1), independent of each other (a loose check of the mixing:
    // 36 x 2000 draws have mean 0 +- 4 sigma and variance 1/3 +- 4 sigma).
    double sum = 0, sum2 = 0;
    const int sets = 2000;
    for (int k = 0; k < sets; ++k)
        for (const auto& m : perturbation_draws(7, static_cast<std::size_t>(k))) {
            EXPECT_LE(m.cwiseAbs().maxCoeff(), 1.0);
            sum += m.sum(), sum2 += m.squaredNorm();
        }
    const double n = 36.0 * sets;
    EXPECT_LT(std::abs(sum / n), 4 * std::sqrt(1.0 / 3.0 / n));
    EXPECT_LT(std::abs(sum2 / n - 1.0 / 3.0), 4 * std::sqrt(4.0 / 45.0 / n));  // var of xi^2 = 1/5 - 1/9
    EXPECT_FALSE(perturbation_draws(1, 3)[0] == perturbation_draws(1, 4)[0]);
}

TEST(Uncertainty, a_block_with_only_kinematic_terms_has_nothing_to_perturb) {
    // Forward flight u0 = 20, w0 = 1.5, fully coupled longitudinal (M_u, M_w) and lateral (L_v,
    // N_v) motion: A2 is all kinematic (du/dq = -w0, dw/dq = u0, dv/dp = w0, dv/dr = -u0) with no
    // aerodynamic part, so perturbing A2 alone must move no pole. The same A split as if at hover
    // (every A2 entry taken for aerodynamics) does move them: the split is what keeps them still.
    const double u0 = 20.0, w0 = 1.5;
    LinearModel lin = hand_made({{U, U, -0.02}, {U, W, 0.05}, {U, Q, -w0}, {U, TH, -g},
                                 {W, U, -0.1},  {W, W, -0.7}, {W, Q, u0},
                                 {Q, U, 0.01},  {Q, W, 0.02}, {Q, Q, -1.1}, {TH, Q, 1.0},
                                 {V, V, -0.15}, {V, P, w0},   {V, R, -u0}, {V, PHI, g},
                                 {P, V, -0.05}, {P, P, -3.0}, {P, R, 0.4},
                                 {R, V, 0.01},  {R, P, -0.2}, {R, R, -0.6}, {PHI, P, 1.0}, {PSI, R, 1.0}});
    RigidBodyTrimState trim;
    trim.u = u0, trim.w = w0;
    UncertaintyOptions o;
    o.sets = 200;
    const auto s = run_uncertainty(lin, trim, o);
    EXPECT_EQ(s.aero[1].cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LT(max_displacement(s, "A2"), 1e-10);
    EXPECT_GT(max_displacement(s, "A1"), 1e-3);
    const auto wrong = run_uncertainty(lin, RigidBodyTrimState{}, o);
    EXPECT_GT(max_displacement(wrong, "A2"), 1e-2);
}

TEST(Uncertainty, perturbing_a_block_that_couples_nothing_moves_nothing) {
    // A3 holds only M_v, a one-way coupling of the lateral motion into the longitudinal (nothing
    // longitudinal enters the lateral rows): A is block-triangular and its spectrum is that of the
    // diagonal blocks, whatever M_v is. Perturbing A3 alone must move no pole; A4 does.
    LinearModel lin = hand_made({{U, U, -0.02}, {U, W, 0.05}, {U, TH, -g}, {W, U, -0.1}, {W, W, -0.7}, {W, Q, 3.0},
                                 {Q, Q, -1.1},  {Q, TH, -4.0}, {Q, V, 0.03}, {TH, Q, 1.0},
                                 {V, V, -0.15}, {V, P, 0.5},  {V, R, -2.0}, {V, PHI, g},
                                 {P, P, -3.0},  {P, R, 0.4},  {R, P, -0.2}, {R, R, -0.6},
                                 {PHI, P, 1.0}, {PHI, PHI, -0.9}, {PSI, R, 1.0}});
    UncertaintyOptions o;
    o.sets = 200;
    const auto s = run_uncertainty(lin, RigidBodyTrimState{}, o);
    EXPECT_EQ(s.aero[2].cwiseAbs().maxCoeff(), 0.03);
    EXPECT_LT(max_displacement(s, "A3"), 1e-10);
    EXPECT_GT(max_displacement(s, "A4"), 1e-3);
    // Nominal modes: 8 eigenvalues (psi's free integrator omitted), pairs once.
    int eigenvalues = 0;
    for (const auto& m : s.modes) eigenvalues += static_cast<int>(m.members.size());
    EXPECT_EQ(eigenvalues, 8);
}

TEST(Uncertainty, the_spread_of_a_two_by_two_mode_is_its_closed_form) {
    // Lateral pair in (v, r): v' = Y_v v + Y_r r, r' = N_v v + N_r r, lambda = tr/2 +- i sqrt(det -
    // tr^2/4). Perturbing A3 alone scales N_v by (1 + P xi): det(xi) = Y_v N_r - Y_r N_v (1 + P xi).
    // Each set's eigenvalue must be the closed form at that set's xi, and the mean displacement
    // the integral over xi ~ U(-1, 1) (Simpson) within 4 standard errors.
    const double yv = -0.1, yr = -2.0, nv = 0.5, nr = -0.3, p = 0.6;
    LinearModel lin = hand_made({{U, U, -0.05}, {W, W, -0.4}, {Q, Q, -2.0}, {TH, Q, 1.0}, {TH, TH, -0.7},
                                 {V, V, yv}, {V, R, yr}, {R, V, nv}, {R, R, nr},
                                 {P, P, -3.0}, {PHI, P, 1.0}, {PHI, PHI, -0.9}, {PSI, R, 1.0}});
    const double tr = yv + nr;
    auto lambda = [&](double xi) { return cd(tr / 2, std::sqrt(yv * nr - yr * nv * (1 + p * xi) - tr * tr / 4)); };
    const cd l0 = lambda(0.0);
    UncertaintyOptions o;
    o.sets = 2000;
    o.cases = {{"A3", kA3, p}};
    const auto s = run_uncertainty(lin, RigidBodyTrimState{}, o);
    std::size_t mode = s.modes.size();
    for (std::size_t k = 0; k < s.modes.size(); ++k)
        if (std::abs(s.modes[k].eigenvalue - l0) < 1e-12) mode = k;
    ASSERT_LT(mode, s.modes.size());
    ASSERT_EQ(s.modes[mode].members.size(), 2u);
    const int upper = s.modes[mode].members[0];
    for (int k = 0; k < o.sets; ++k) {
        const double xi = perturbation_draws(o.seed, static_cast<std::size_t>(k))[2](2, 1);  // row r (p q r), column v (u v w)
        EXPECT_LT(std::abs(s.cases[0].assigned(k, upper) - lambda(xi)), 1e-12) << k;
    }
    // E|lambda(xi) - lambda0| and its variance by Simpson's rule over [-1, 1].
    const int n = 2000;
    double m1 = 0, m2 = 0;
    for (int i = 0; i <= n; ++i) {
        const double xi = -1.0 + 2.0 * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        const double d = std::abs(lambda(xi) - l0);
        m1 += w * d, m2 += w * d * d;
    }
    m1 *= (2.0 / n) / 3.0 / 2.0, m2 *= (2.0 / n) / 3.0 / 2.0;  // (h/3) sum, density 1/2
    const double se = std::sqrt((m2 - m1 * m1) / o.sets);
    const auto& sp = s.cases[0].spread[mode];
    EXPECT_NEAR(sp.mean, m1, 4 * se) << "standard error " << se;
    const double sup = std::max(std::abs(lambda(1.0) - l0), std::abs(lambda(-1.0) - l0));
    EXPECT_LE(sp.max, sup * (1 + 1e-12));
    EXPECT_GT(sp.max, 0.98 * sup);  // 2000 draws reach within 2 % of the end (P(miss) ~ e^-20)
    EXPECT_NEAR(sp.mean_relative, sp.mean / std::abs(l0), 1e-15);
    // Every other mode is untouched (A3 holds N_v only).
    for (std::size_t k = 0; k < s.modes.size(); ++k)
        if (k != mode) {
            EXPECT_LT(s.cases[0].spread[k].max, 1e-12) << s.modes[k].eigenvalue;
        }
}

TEST(Uncertainty, small_perturbations_follow_first_order_eigenvalue_theory) {
    // d lambda = l^T dA r / (l^T r) per set (left and right eigenvectors of the nominal A, dA the
    // set's perturbation): the residual must be second order, i.e. 1e-2 of the displacement at
    // P = 1e-4 and four times larger when P doubles.
    AnalyticBody body;
    body.fa = pattern(0.3);
    body.ma = pattern(2.1);
    const LinearModel lin = body.linearise_it();
    // The library's eigen_decomposition (Eigen's EigenSolver, compiled once in math/): the
    // solver's template is seconds of compile time in every file that instantiates it.
    const math::EigenDecomposition es = math::eigen_decomposition(lin.A);
    const Eigen::MatrixXcd r = es.vectors, l = r.inverse();
    const auto part = partition_states(lin.state_names);
    const auto aero = aerodynamic_blocks(lin.A, part, body.trim);
    double residual[2] = {0, 0}, displacement[2] = {0, 0};
    for (int run = 0; run < 2; ++run) {
        const double p = 1e-4 * (1 + run);
        UncertaintyOptions o;
        o.sets = 100;
        o.cases = {{"all", kAllBlocks, p}};
        const auto s = run_uncertainty(lin, body.trim, o);
        for (int k = 0; k < o.sets; ++k) {
            const Eigen::MatrixXd da = perturbed_state_matrix(lin.A, part, aero, perturbation_draws(o.seed, static_cast<std::size_t>(k)), kAllBlocks, p) - lin.A;
            for (const auto& m : s.modes)
                for (int i : m.members) {
                    // The nominal eigenvalue i of the study, found in this solver's order.
                    Eigen::Index j = 0;
                    (es.values.array() - s.nominal(i)).abs().minCoeff(&j);
                    const cd pred = s.nominal(i) + (l.row(j) * da.cast<cd>() * r.col(j))(0, 0);
                    residual[run] = std::max(residual[run], std::abs(s.cases[0].assigned(k, i) - pred));
                    displacement[run] = std::max(displacement[run], std::abs(s.cases[0].assigned(k, i) - s.nominal(i)));
                }
        }
    }
    EXPECT_LT(residual[0], 1e-2 * displacement[0]) << residual[0] << " " << displacement[0];
    EXPECT_GT(residual[1] / residual[0], 3.0);
    EXPECT_LT(residual[1] / residual[0], 5.0);
}

TEST(Uncertainty, actuator_modes_are_not_nominal_modes) {
    // Two first-order actuators (tau = 0.05 s, 0.08 s) driving u_dot and q_dot (B1, B2 of the
    // seed's partition), fed by nothing: participation exactly 1 in their own state.
    LinearModel lin = hand_made({});
    lin.A.conservativeResize(11, 11);
    lin.A.setZero();
    const auto base = hand_made({{U, U, -0.05}, {W, W, -0.4}, {Q, Q, -2.0}, {TH, Q, 1.0}, {TH, TH, -0.7}, {V, V, -0.1},
                                 {V, R, -2.0}, {R, V, 0.5}, {R, R, -0.3}, {P, P, -3.0}, {PHI, P, 1.0}, {PHI, PHI, -0.9},
                                 {PSI, R, 1.0}});
    lin.A.topLeftCorner(9, 9) = base.A;
    lin.A(9, 9) = -20.0, lin.A(10, 10) = -12.5;
    lin.A(U, 9) = 0.8, lin.A(Q, 10) = -1.5;
    lin.state_names = kNames;
    lin.state_names.push_back("act1");
    lin.state_names.push_back("act2");
    UncertaintyOptions o;
    o.sets = 10;
    const auto s = run_uncertainty(lin, RigidBodyTrimState{}, o);
    int eigenvalues = 0;
    for (const auto& m : s.modes) {
        eigenvalues += static_cast<int>(m.members.size());
        EXPECT_GT(std::abs(m.eigenvalue - cd(-20.0)), 1.0);
        EXPECT_GT(std::abs(m.eigenvalue - cd(-12.5)), 1.0);
        EXPECT_LT(m.other_share, 1e-12);
    }
    EXPECT_EQ(eigenvalues, 8);  // 11 less two actuators and the heading
    for (int k = 0; k < 11; ++k) EXPECT_NEAR(s.participation.col(k).sum(), 1.0, 1e-12);
}

TEST(Uncertainty, assignment_is_the_minimum_total_distance_one) {
    // Greedy nearest-first would pair 1 with 0.6 (distance 0.4) and 0 with 2.5: total 2.9; the
    // optimum keeps the order on the line: 0 - 0.6, 1 - 2.5, total 2.1.
    const cd nominal[2] = {0.0, 1.0}, perturbed[2] = {2.5, 0.6};
    Eigen::MatrixXd c(2, 2);
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) c(i, j) = std::abs(perturbed[j] - nominal[i]);
    EXPECT_EQ(minimum_cost_assignment(c), (std::vector<int>{1, 0}));
    Eigen::MatrixXd c3(3, 3);
    c3 << 4, 1, 3, 2, 0, 5, 3, 2, 2;  // optimum 1 + 2 + 2 = 5
    EXPECT_EQ(minimum_cost_assignment(c3), (std::vector<int>{1, 0, 2}));
    // Against exhaustive search over all 7! permutations of random matrices.
    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> dist(0.0, 10.0);
    for (int trial = 0; trial < 20; ++trial) {
        Eigen::MatrixXd m(7, 7);
        for (int i = 0; i < 7; ++i)
            for (int j = 0; j < 7; ++j) m(i, j) = dist(gen);
        std::vector<int> perm(7);
        std::iota(perm.begin(), perm.end(), 0);
        double best = 1e300;
        do {
            double t = 0;
            for (int i = 0; i < 7; ++i) t += m(i, perm[static_cast<std::size_t>(i)]);
            best = std::min(best, t);
        } while (std::next_permutation(perm.begin(), perm.end()));
        const auto sigma = minimum_cost_assignment(m);
        double t = 0;
        std::vector<int> seen(7, 0);
        for (int i = 0; i < 7; ++i) t += m(i, sigma[static_cast<std::size_t>(i)]), ++seen[static_cast<std::size_t>(sigma[static_cast<std::size_t>(i)])];
        EXPECT_EQ(*std::min_element(seen.begin(), seen.end()), 1);
        EXPECT_NEAR(t, best, 1e-12);
    }
}

TEST(Uncertainty, bad_options_are_refused) {
    const auto lin = hand_made({{U, U, -1.0}});
    UncertaintyOptions o;
    o.sets = 0;
    EXPECT_THROW(run_uncertainty(lin, {}, o), std::invalid_argument);
    o.sets = 5;
    o.fraction = 1.5;
    EXPECT_THROW(run_uncertainty(lin, {}, o), std::invalid_argument);
    o.fraction = 0.3;
    o.single_fraction = 0.0;
    EXPECT_THROW(run_uncertainty(lin, {}, o), std::invalid_argument);
}

namespace {

// The coaxial's aerodynamic blocks, independently: central differences of the model's total loads
// (RotorcraftModel::evaluate, everything but gravity) divided by m, and I^-1 times the moments,
// at the linearisation's steps; every component state held at the trim.
void check_split_against_loads(const FlightCondition& fc) {
    vehicle::RotorcraftModel m(vehicle::load_configuration("coaxial"));
    m.initialize(0.0);
    const auto t = trim(m, fc);
    const auto lin = linearise_rotorcraft(m, t);
    const auto part = partition_states(lin.unsteady.state_names);
    ASSERT_FALSE(part.other.empty());
    const auto aero = aerodynamic_blocks(lin.unsteady.A, part, lin.trim_state);
    // The split is A = aero + kinematic in each block (to the rounding of the subtraction).
    const auto kin = rigid_body_kinematic_jacobian(lin.trim_state);
    for (int b = 0; b < 4; ++b)
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const Eigen::Index row = (b < 2 ? part.velocity : part.rate)[i], col = (b % 2 ? part.rate : part.velocity)[j];
                EXPECT_NEAR(aero[b](i, j) + kin(3 * (b / 2) + i, 3 * (b % 2) + j), lin.unsteady.A(row, col),
                            1e-14 * (1 + std::abs(lin.unsteady.A(row, col))));
            }
    Eigen::Matrix3d inertia;
    inertia << m.ixx, 0, -m.ixz, 0, m.iyy, 0, -m.ixz, 0, m.izz;
    m.contact_mode = 0;
    const LinearisationOptions steps;
    std::vector<double> xdot(m.state_size());
    for (int j = 0; j < 6; ++j) {
        const double h = j < 3 ? steps.velocity_step : steps.rate_step;
        std::vector<double> x = t.state;
        const std::size_t at = static_cast<std::size_t>(vehicle::RigidBody::kU + j);  // u v w p q r
        x[at] = t.state[at] + h;
        const auto plus = m.evaluate(x, xdot).total;
        x[at] = t.state[at] - h;
        const auto minus = m.evaluate(x, xdot).total;
        const Eigen::Vector3d df = (plus.force - minus.force) / (2 * h) / m.mass;
        const Eigen::Vector3d dm = inertia.inverse() * (plus.moment - minus.moment) / (2 * h);
        for (int i = 0; i < 3; ++i) {
            const double a_force = aero[j < 3 ? 0 : 1](i, j % 3), a_moment = aero[j < 3 ? 2 : 3](i, j % 3);
            EXPECT_NEAR(a_force, df(i), 1e-9 * (1 + std::abs(df(i)))) << "force row " << i << " column " << j;
            EXPECT_NEAR(a_moment, dm(i), 1e-9 * (1 + std::abs(dm(i)))) << "moment row " << i << " column " << j;
        }
    }
}

}  // namespace

TEST(Uncertainty, coaxial_aerodynamic_blocks_are_the_derivatives_of_its_loads_in_level_flight) {
    FlightCondition fc;
    fc.speed = 10.0;
    check_split_against_loads(fc);
}

TEST(Uncertainty, coaxial_aerodynamic_blocks_are_the_derivatives_of_its_loads_in_a_turn) {
    // Nonzero trim rates: the A1 and gyroscopic A4 terms are removed too.
    FlightCondition fc;
    fc.speed = 20.0;
    fc.turn_rate = 10.0 * M_PI / 180.0;
    check_split_against_loads(fc);
}

TEST(Uncertainty, most_influential_block_names_the_single_block_that_moves_a_mode_most) {
    // The helper returns the single-block case of the largest mean displacement; on the 2x2
    // lateral model the single-state modes have one obvious answer each.
    LinearModel lin = hand_made({{U, U, -0.05}, {W, W, -0.4}, {Q, Q, -2.0}, {TH, Q, 1.0}, {TH, TH, -0.7},
                                 {V, V, -0.1}, {V, R, -2.0}, {R, V, 0.5}, {R, R, -0.3},
                                 {P, P, -3.0}, {PHI, P, 1.0}, {PHI, PHI, -0.9}, {PSI, R, 1.0}});
    UncertaintyOptions o;
    o.sets = 100;
    const auto s = run_uncertainty(lin, RigidBodyTrimState{}, o);
    for (std::size_t k = 0; k < s.modes.size(); ++k) {
        const std::string b = most_influential_block(s, k);
        const double best = s.cases[case_index(s, b)].spread[k].mean;
        for (const auto& c : s.cases)
            if (c.perturbation.name != "all") {
                EXPECT_LE(c.spread[k].mean, best);
            }
    }
    // nearest_mode finds a pole by either member of its pair.
    EXPECT_LT(std::abs(s.modes[nearest_mode(s, cd(-0.2, -0.99))].eigenvalue - cd(-0.2, std::sqrt(0.99))), 1e-12);
    EXPECT_LT(std::abs(s.modes[nearest_mode(s, cd(-2.9, 0.1))].eigenvalue - cd(-3.0)), 1e-12);
    // The roll subsidence (p: -3) is moved by A4 (L_p) alone; u (-0.05) by A1 alone.
    for (std::size_t k = 0; k < s.modes.size(); ++k) {
        const std::string b = most_influential_block(s, k);
        if (std::abs(s.modes[k].eigenvalue - cd(-3.0)) < 1e-12) {
            EXPECT_EQ(b, "A4");
        }
        if (std::abs(s.modes[k].eigenvalue - cd(-0.05)) < 1e-12) {
            EXPECT_EQ(b, "A1");
        }
    }
}
