// fullcoord.hpp — independent first-principles model of a planar omniwheel / Mecanum vehicle, for tests.
//
// Deliberately does NOT use any reduced equation (Borisov (2.3), Zeidis (65), ...): it works in full
// coordinates q = (x, y, phi, psi_1..psi_n), builds the kinetic energy body by body, imposes one no-slip row
// per wheel along its roller axis and solves the index-1 saddle-point system with Lagrange multipliers.
// Agreement with the generator is therefore evidence, not a tautology.
//
// Conventions are those of docs/conventions.md: body frame x forward / y left, phi CCW from world x,
// n_i = e_z x tau_i (the axle), psi_i right-handed about n_i, so psi_i' > 0 moves the wheel centre along
// +tau_i; the axle torque tau_i acts on psi_i; lambda_i is the torque the constraint exerts on psi_i, so
// I_axial * psi_i'' = tau_i + lambda_i.
//
// Header-only, C++20, Eigen (double).
#pragma once

// GCC 12 reports a false -Wmaybe-uninitialized inside Eigen 3.4 when Eigen is not an -isystem include.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Dense>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

struct FcWheel {
    double x, y;          // wheel centre in the body frame
    double tau_x, tau_y;  // drive direction (body frame); normalised internally
    double a_x, a_y;      // roller axis (body frame); normalised internally
    double radius, mass, I_axial, I_diam;
};

struct FcVehicle {
    double m0, I0_com, cx, cy;  // platform mass, yaw inertia about its own CoM, CoM in the body frame
    std::vector<FcWheel> wheels;
};

struct FcState {
    double X, Y, phi, v1, v2, omega;  // v1, v2: velocity of O in body axes; omega = phi'
};

struct FcResult {
    double v1dot, v2dot, omegadot;  // d/dt of (v1, v2, omega), v = R(phi)^T (x', y')
    double xdd, ydd, phidd;
    std::vector<double> psidot, psidd;  // wheel rates implied by the constraints, and their accelerations
    std::vector<double> lambda;         // psi_i entry of A^T Lambda (N m)
    // Lambda_i, the multiplier of no-slip row i: the row's force on the vehicle is -Lambda_i R(phi) a_i (unit a_i),
    // applied at wheel i's contact (N).
    std::vector<double> multipliers;
};

namespace fc_detail {

using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;
using V2 = Eigen::Vector2d;
using M2 = Eigen::Matrix2d;

inline M2 rot(double phi) {
    M2 R;
    R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
    return R;
}

// S = [[0,-1],[1,0]]: dR/dphi = R S, and S v = e_z x v.
inline M2 skew() {
    M2 S;
    S << 0.0, -1.0, 1.0, 0.0;
    return S;
}

struct WheelGeom {
    V2 r, tau, a;
    double radius;
};

// The model needs a unit tau (the rolling speed is radius * psi' along tau); a is normalised only so that
// Lambda has a uniform scale — the constraint itself is homogeneous in a.
inline std::vector<WheelGeom> geometry(const FcVehicle& v) {
    std::vector<WheelGeom> g;
    g.reserve(v.wheels.size());
    for (const FcWheel& w : v.wheels) {
        V2 tau(w.tau_x, w.tau_y), a(w.a_x, w.a_y);
        if (tau.norm() == 0.0 || a.norm() == 0.0) throw std::invalid_argument("fullcoord: zero tau or roller axis");
        tau.normalize();
        a.normalize();
        if (std::abs(tau.dot(a)) < 1e-9 || w.radius <= 0.0)
            throw std::invalid_argument("fullcoord: roller axis orthogonal to drive direction, or radius <= 0");
        g.push_back({V2(w.x, w.y), tau, a, w.radius});
    }
    return g;
}

// Velocity Jacobian of a point rigidly attached to the platform at body position c:
// d/dt [(x,y) + R(phi) c] = [I2, R S c, 0] qdot. Returns J and dJ/dphi (2 x N).
inline void point_jacobian(const V2& c, double phi, int N, Mat& J, Mat& dJ) {
    const M2 R = rot(phi), S = skew();
    J = Mat::Zero(2, N);
    dJ = Mat::Zero(2, N);
    J.block<2, 2>(0, 0).setIdentity();
    J.col(2) = R * S * c;
    dJ.col(2) = R * S * S * c;  // d/dphi (R S c) = R S S c
}

// M(q) and dM/dphi. M only depends on phi, and only through the translation/rotation coupling of offset masses.
inline void mass_matrix(const FcVehicle& v, double phi, Mat& M, Mat& dM) {
    const int n = static_cast<int>(v.wheels.size()), N = 3 + n;
    M = Mat::Zero(N, N);
    dM = Mat::Zero(N, N);
    Mat J, dJ;
    auto add_body = [&](double m, const V2& c) {
        point_jacobian(c, phi, N, J, dJ);
        M += m * J.transpose() * J;
        dM += m * (dJ.transpose() * J + J.transpose() * dJ);
    };
    add_body(v.m0, V2(v.cx, v.cy));
    M(2, 2) += v.I0_com;
    for (int i = 0; i < n; ++i) {
        const FcWheel& w = v.wheels[i];
        add_body(w.mass, V2(w.x, w.y));
        // Wheel angular velocity phi' e_z + psi' n with n horizontal and the wheel axially symmetric:
        // the inertia tensor is diagonal in (n, e_z, n x e_z), so no cross term and no q dependence.
        M(2, 2) += w.I_diam;
        M(3 + i, 3 + i) += w.I_axial;
    }
}

// Constraint rows A(q) qdot = 0: (V_K - radius psi_i' R tau_i) . R a_i = 0, and dA/dphi.
inline void constraints(const std::vector<WheelGeom>& g, double phi, Mat& A, Mat& dA) {
    const int n = static_cast<int>(g.size()), N = 3 + n;
    const M2 R = rot(phi), S = skew();
    A = Mat::Zero(n, N);
    dA = Mat::Zero(n, N);
    for (int i = 0; i < n; ++i) {
        const V2 aw = R * g[i].a;           // roller axis in the world
        const V2 daw = R * S * g[i].a;      // its phi derivative
        A.block<1, 2>(i, 0) = aw.transpose();
        dA.block<1, 2>(i, 0) = daw.transpose();
        // (R S r) . (R a) = (S r) . a: phi-independent because both vectors turn with the body.
        A(i, 2) = (S * g[i].r).dot(g[i].a);
        A(i, 3 + i) = -g[i].radius * g[i].tau.dot(g[i].a);
    }
}

// Full generalized velocity from the state; psi_i' solves row i (only it contains psi_i').
inline Vec qdot_from_state(const std::vector<WheelGeom>& g, const FcState& s) {
    const int n = static_cast<int>(g.size());
    Vec qd = Vec::Zero(3 + n);
    qd.head<2>() = rot(s.phi) * V2(s.v1, s.v2);
    qd(2) = s.omega;
    const V2 vb(s.v1, s.v2);
    for (int i = 0; i < n; ++i) {
        const V2 VK = vb + s.omega * (skew() * g[i].r);  // wheel-centre velocity in body axes
        qd(3 + i) = VK.dot(g[i].a) / (g[i].radius * g[i].tau.dot(g[i].a));
    }
    return qd;
}

}  // namespace fc_detail

inline double fullcoord_energy(const FcVehicle& v, const FcState& s) {
    using namespace fc_detail;
    const Vec qd = qdot_from_state(geometry(v), s);
    Mat M, dM;
    mass_matrix(v, s.phi, M, dM);
    return 0.5 * qd.dot(M * qd);
}

// `external`: optional generalised forces on (x, y, phi) besides the axle torques (world-frame force on O's
// coordinates and moment about z), e.g. a force F at a body point c contributes (F, (R S c) . F).
inline FcResult fullcoord_solve(const FcVehicle& v, const FcState& s, const std::vector<double>& tau,
                                const std::vector<double>& external = {}) {
    using namespace fc_detail;
    const auto g = geometry(v);
    const int n = static_cast<int>(g.size()), N = 3 + n;
    if (static_cast<int>(tau.size()) != n) throw std::invalid_argument("fullcoord: tau size != number of wheels");

    const Vec qd = qdot_from_state(g, s);
    Mat M, dM, A, dA;
    mass_matrix(v, s.phi, M, dM);
    constraints(g, s.phi, A, dA);

    // Lagrange II with M = M(phi): d/dt(M qd) - dT/dq = (dM/dphi phi') qd + M qdd - 1/2 qd^T dM/dphi qd e_phi.
    Vec h = s.omega * (dM * qd);
    h(2) -= 0.5 * qd.dot(dM * qd);
    Vec Q = Vec::Zero(N);
    for (int i = 0; i < n; ++i) Q(3 + i) = tau[i];
    if (!external.empty() && external.size() != 3) throw std::invalid_argument("fullcoord: external needs 3 entries");
    for (size_t k = 0; k < external.size(); ++k) Q(static_cast<int>(k)) += external[k];

    Mat K = Mat::Zero(N + n, N + n);
    K.topLeftCorner(N, N) = M;
    K.topRightCorner(N, n) = A.transpose();
    K.bottomLeftCorner(n, N) = A;
    Vec rhs(N + n);
    rhs.head(N) = Q - h;
    rhs.tail(n) = -(s.omega * (dA * qd));  // Adot qd, Adot = dA/dphi phi'

    // One refinement step: K mixes kg and 1e-5 kg m^2 entries, and tests compare lambda at ~1e-13.
    const auto lu = K.fullPivLu();
    Vec sol = lu.solve(rhs);
    sol += lu.solve(rhs - K * sol);
    const Vec qdd = sol.head(N);
    // The block system reads M qdd + A^T sol = Q - h, so the constraint force is -A^T sol.
    const Vec gen_force = -(A.transpose() * sol.tail(n));

    FcResult r{};
    r.xdd = qdd(0);
    r.ydd = qdd(1);
    r.phidd = qdd(2);
    const V2 vdot = rot(s.phi).transpose() * qdd.head<2>() + s.omega * V2(s.v2, -s.v1);
    r.v1dot = vdot(0);
    r.v2dot = vdot(1);
    r.omegadot = qdd(2);
    r.psidot.resize(n);
    r.psidd.resize(n);
    r.lambda.resize(n);
    r.multipliers.resize(n);
    for (int i = 0; i < n; ++i) {
        r.psidot[i] = qd(3 + i);
        r.psidd[i] = qdd(3 + i);
        r.lambda[i] = gen_force(3 + i);
        r.multipliers[i] = sol(N + i);
    }
    return r;
}

// Random but well-conditioned vehicle: wheels on a perturbed circle, random drive and roller angles. Resamples
// until the roller rows (a_i, (S r_i) . a_i) are far from rank-deficient, so no layout has all rollers parallel.
inline FcVehicle fc_random_vehicle(std::mt19937_64& rng, int n) {
    if (n < 1) throw std::invalid_argument("fc_random_vehicle: n < 1");
    using std::numbers::pi;
    auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const double deg = pi / 180.0;
    for (;;) {
        FcVehicle v{};
        v.m0 = U(5.0, 15.0);
        v.I0_com = U(0.2, 1.0);
        const double cr = U(0.0, 0.05), ca = U(0.0, 2.0 * pi);
        v.cx = cr * std::cos(ca);
        v.cy = cr * std::sin(ca);
        Eigen::MatrixXd G(n, 3);
        for (int i = 0; i < n; ++i) {
            FcWheel w{};
            const double th = 2.0 * pi * i / n + U(-0.25, 0.25) * (2.0 * pi / n);
            const double rho = U(0.2, 0.4);
            w.x = rho * std::cos(th);
            w.y = rho * std::sin(th);
            const double beta = U(0.0, 2.0 * pi), gamma = U(-50.0, 50.0) * deg;
            w.tau_x = std::cos(beta);
            w.tau_y = std::sin(beta);
            // a = cos(gamma) tau + sin(gamma) n, n = (-tau_y, tau_x)
            w.a_x = std::cos(gamma) * w.tau_x - std::sin(gamma) * w.tau_y;
            w.a_y = std::cos(gamma) * w.tau_y + std::sin(gamma) * w.tau_x;
            w.radius = U(0.03, 0.08);
            w.mass = U(0.1, 1.0);
            const double mr2 = w.mass * w.radius * w.radius;
            w.I_axial = mr2 * U(0.3, 0.7);
            w.I_diam = mr2 * U(0.2, 0.5);
            G.row(i) << w.a_x, w.a_y, -w.y * w.a_x + w.x * w.a_y;
            v.wheels.push_back(w);
        }
        if (n == 1) return v;
        // Singular values of G from the eigenvalues of the small Gram matrix (ascending order).
        const int k = std::min(n, 3);
        const Eigen::MatrixXd gram = (n >= 3) ? Eigen::MatrixXd(G.transpose() * G) : Eigen::MatrixXd(G * G.transpose());
        const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(gram, Eigen::EigenvaluesOnly).eigenvalues();
        if (std::sqrt(std::max(ev(ev.size() - k), 0.0)) > 0.1 * std::sqrt(ev(ev.size() - 1))) return v;
    }
}
