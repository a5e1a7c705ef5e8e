// Zeidis & Zimmermann 2019, Figs. 5-7, from rest over 0-10 s, against the paper's closed forms (with the misprints
// of docs/findings.md section 2 corrected) and the first-principles reference of
// tests/data/reference/ (zz_fig5_approx_102.*, zz_fig6_fig7.json, zz_fig6_translational_103.csv,
// zz_fig7_rotation_104.csv; DOP853 at rtol 1e-12, every 10 ms):
//  - Fig. 6, torques (103), M1 + M3 = M2 + M4 (79): translation without rotation along the straight line (100),
//    x_c and y_c the double integrals of (82); wheel rates (85) in the exact model, (80) in the pseudo-inverse one;
//  - Fig. 7, torques (104), M2 + M3 = M1 + M4 = 0 (88): rotation about the fixed centre of mass, psi'' of (90)
//    with A + 2B - C as corrected in (76); wheel rates (92) exact, (89) pseudo-inverse;
//  - Fig. 5 (pseudo-inverse Lagrange-II model, torques (102)): the snapshots at t = 5 and 10 s and the closed form
//    (97) at every reference time (the circle (98) and the t = 1, 2 s snapshots are in test_formalisms_agree.cpp).
// x_c, y_c, psi at t = 1, 2, 5, 10 s and at every row of the reference CSVs within 1e-8 (m; psi relative to
// 1 + |psi|, which reaches 725 rad), the tolerance of the issue. DOPRI5 at rtol 1e-12 drives the exact
// (quasi-velocity) and pseudo-inverse headers; ROS2 with the generated jac_x agrees with it.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "omnigen/csv.hpp"
#include "support/simulate.hpp"
#include "zeidis2019.hpp"
#include "zeidis2019_pinv.hpp"

using namespace omnigen;

namespace {

using zeidis2019_model = omnigen::models::zeidis2019::model;
using zeidis2019_pinv_model = omnigen::models::zeidis2019_pinv::model;

// Eq. (101), and the constants built from it: m_s, J_C after Eq. (29), A, B, C of Eq. (39).
struct Zeidis {
  double m0 = 3.1, m1 = 0.35, R = 0.05, rho = 0.15, l = 0.15, J0 = 0.032, J1 = 6.25e-4, J2 = 3.13e-4;
  double ms = m0 + 4 * m1;
  double JC = J0 + 4 * (J2 + m1 * (rho * rho + l * l));
  double A = ms * R * R / 8 + JC * R * R / (16 * (rho + l) * (rho + l)) + J1;
  double B = JC * R * R / (16 * (rho + l) * (rho + l));
  double C = ms * R * R / 8 - JC * R * R / (16 * (rho + l) * (rho + l));
};

std::string ref(const char* file) { return std::string(OMNIGEN_REFERENCE_DIR) + "/" + file; }

std::vector<double> rows_up_to(const std::vector<double>& t, double t_end) {
  std::vector<double> out;
  for (double v : t)
    if (v <= t_end + 1e-12) out.push_back(v);
  return out;
}

const Vec rest7 = Vec::Zero(7);  // pseudo-inverse state: x, y, phi, rate_fl, rate_fr, rate_rl, rate_rr
const Vec rest6 = Vec::Zero(6);  // quasi-velocity state: x, y, phi, v1, v2, omega

std::vector<double> exact_rates(const Prepared<zeidis2019_model>& m, const Vec& x) {
  std::vector<double> w(4);
  omnigen::models::zeidis2019::wheel_rates(x.data(), m.c.data(), w.data());
  return w;
}

// Reference snapshot (zz_fig6_fig7.json / zz_fig5_approx_102.json): x_c, y_c, psi, exact and approximate rates.
struct Snap {
  double t, x, y, psi;
  double rates[4], approx_rates[4];
};

// ROS2 (order 2, adaptive, rtol = atol = ros2_tol) against DOPRI5 (rtol 1e-12) at t = 1, 2, 5, 10 s.
template <class M>
void check_ros2_agrees(const Prepared<M>& m, const std::vector<double>& u, const Vec& x0, double ros2_tol, double tol) {
  const std::vector<double> times = {1, 2, 5, 10};
  const auto a = test::simulate_ros2(m, u, x0, times, ros2_tol);
  const auto b = test::simulate_dopri5(m, u, x0, times, 1e-12);
  for (size_t k = 0; k < times.size(); ++k) {
    INFO("ROS2 vs DOPRI5 at t = ", times[k]);
    for (int i = 0; i < 3; ++i) CHECK(std::abs(a[k](i) - b[k](i)) <= tol * (1 + std::abs(b[k](i))));
  }
}

}  // namespace

TEST_CASE("Zeidis Fig. 6: torques (103) translate the robot along the straight line of Eq. (100)") {
  const Zeidis z;
  const std::vector<double> u = {0.02, 0.11, 0.04, -0.05};  // Eq. (103), wheels 1..4 = fl, fr, rl, rr
  const double M1 = u[0], M2 = u[1], M3 = u[2], M4 = u[3];
  REQUIRE(std::abs(M1 + M3 - M2 - M4) < 1e-15);  // condition (79)
  // (82) with zero initial conditions and psi = 0: x_c = R (M1 + M3) t^2 / (4 (A + C)), y_c likewise with M2 - M1.
  const double kx = z.R * (M1 + M3) / (4 * (z.A + z.C)), ky = z.R * (M2 - M1) / (4 * (z.A + z.C));
  const double slope = (M2 - M1) / (M1 + M3);  // Eq. (100)
  CHECK(slope == doctest::Approx(1.5).epsilon(1e-15));
  // Wheel accelerations: exact (85), approximate (80).
  const double e1 = (2 * M1 - M2 + M3) / (2 * (z.A + z.C)), e2 = (M2 + M3) / (2 * (z.A + z.C));
  const double exact_acc[4] = {e1, e2, e2, e1};
  const double d = (z.A + z.C) * (z.A - 2 * z.B - z.C);
  const double approx_acc[4] = {(M1 + (z.B + z.C) * (M2 - M3) / (z.A - 2 * z.B - z.C)) / (z.A + z.C),
                                ((z.A - z.B) * M2 - (z.B + z.C) * M3) / d, ((z.A - z.B) * M3 - (z.B + z.C) * M2) / d,
                                (M1 - (z.A - z.B) * (M2 - M3) / (z.A - 2 * z.B - z.C)) / (z.A + z.C)};

  const Prepared<zeidis2019_model> exact;
  const Prepared<zeidis2019_pinv_model> approx;
  const CsvTable csv = read_csv(ref("zz_fig6_translational_103.csv"));
  const std::vector<double> times = rows_up_to(csv.column("t"), 10);
  REQUIRE(times.size() == 1001);
  const auto xe = test::simulate_dopri5(exact, u, rest6, times, 1e-12);
  const auto xa = test::simulate_dopri5(approx, u, rest7, times, 1e-12);
  double worst_line = 0, worst_psi = 0;
  for (size_t r = 0; r < times.size(); ++r) {
    const double t = times[r];
    INFO("t = ", t);
    for (const Vec* x : {&xe[r], &xa[r]}) {
      CHECK(std::abs((*x)(0) - csv.column("x_c")[r]) <= 1e-8);
      CHECK(std::abs((*x)(1) - csv.column("y_c")[r]) <= 1e-8);
      CHECK(std::abs((*x)(0) - kx * t * t) <= 1e-10 * (1 + kx * t * t));
      CHECK(std::abs((*x)(1) - ky * t * t) <= 1e-10 * (1 + ky * t * t));
      worst_line = std::max(worst_line, std::abs((*x)(1) - slope * (*x)(0)) / (1 + std::abs((*x)(0))));
      worst_psi = std::max(worst_psi, std::abs((*x)(2)));
    }
    const std::vector<double> w = exact_rates(exact, xe[r]);
    for (int i = 0; i < 4; ++i) {
      CHECK(std::abs(w[static_cast<size_t>(i)] - exact_acc[i] * t) <= 1e-8 * (1 + std::abs(exact_acc[i] * t)));
      CHECK(std::abs(xa[r](3 + i) - approx_acc[i] * t) <= 1e-8 * (1 + std::abs(approx_acc[i] * t)));
      CHECK(std::abs(xa[r](3 + i) - csv.column("approx_phid" + std::to_string(i + 1))[r]) <= 1e-8 * (1 + std::abs(approx_acc[i] * t)));
    }
  }
  CHECK(worst_line <= 1e-10);  // the straight line (100) ...
  CHECK(worst_psi <= 1e-10);   // ... without rotation (psi stays 0: M_psi = 0 under (79))

  // Snapshots of zz_fig6_fig7.json, eq103.
  const Snap snaps[] = {
      {1, 0.21818181818181798, 0.32727272727272705, 0, {-4.363636363636369, 21.818181818181827, 21.818181818181824, -4.363636363636358},
       {51.636363636363555, 77.81818181818167, -34.18181818181816, -60.3636363636363}},
      {2, 0.8727272727272745, 1.3090909090909082, 0, {-8.727272727272794, 43.636363636363626, 43.63636363636364, -8.727272727272837},
       {103.27272727272714, 155.63636363636334, -68.36363636363633, -120.72727272727263}},
      {5, 5.454545454545393, 8.181818181818198, 0, {-21.818181818177475, 109.09090909091051, 109.09090909090958, -21.8181818181767},
       {258.18181818181813, 389.0909090909091, -170.90909090909088, -301.81818181818187}},
      {10, 21.81818181817687, 32.72727272727607, 0, {-43.63636363616797, 218.18181818186142, 218.18181818185462, -43.63636363616111},
       {516.3636363636363, 778.1818181818182, -341.81818181818176, -603.6363636363639}}};
  const std::vector<double> st = {1, 2, 5, 10};
  const auto se = test::simulate_dopri5(exact, u, rest6, st, 1e-12);
  const auto sa = test::simulate_dopri5(approx, u, rest7, st, 1e-12);
  for (size_t k = 0; k < 4; ++k) {
    const Snap& s = snaps[k];
    INFO("snapshot t = ", s.t);
    for (const Vec* x : {&se[k], &sa[k]}) {
      CHECK(std::abs((*x)(0) - s.x) <= 1e-8);
      CHECK(std::abs((*x)(1) - s.y) <= 1e-8);
      CHECK(std::abs((*x)(2) - s.psi) <= 1e-8);
    }
    const std::vector<double> w = exact_rates(exact, se[k]);
    // The reference rates carry its integration error (2e-10 relative at 10 s, visible in its own fit).
    for (int i = 0; i < 4; ++i) {
      CHECK(std::abs(w[static_cast<size_t>(i)] - s.rates[i]) <= 1e-8 * (1 + std::abs(s.rates[i])));
      CHECK(std::abs(sa[k](3 + i) - s.approx_rates[i]) <= 1e-8 * (1 + std::abs(s.approx_rates[i])));
    }
  }
  // The motion is polynomial in t (x, y ~ t^2), which ROS2 follows closely: agreement 1e-8 (measured ~1e-11).
  check_ros2_agrees(exact, u, rest6, 1e-10, 1e-8);
  check_ros2_agrees(approx, u, rest7, 1e-10, 1e-8);
}

TEST_CASE("Zeidis Fig. 7: torques (104) turn the robot about its fixed centre of mass, psi'' of Eq. (90)") {
  const Zeidis z;
  const std::vector<double> u = {0.07, -0.03, 0.03, -0.07};  // Eq. (104)
  const double M1 = u[0], M2 = u[1];
  REQUIRE(std::abs(u[1] + u[2]) < 1e-15);  // condition (88)
  REQUIRE(std::abs(u[0] + u[3]) < 1e-15);
  // A + 2B - C as corrected in (76) (printed without the factor R^2 on J_C) equals its definition from (39).
  const double a2bc = z.JC * z.R * z.R / (4 * (z.rho + z.l) * (z.rho + z.l)) + z.J1;
  CHECK(std::abs(a2bc - (z.A + 2 * z.B - z.C)) <= 1e-15);
  const double psi_dd = z.R * (M2 - M1) / (2 * (z.rho + z.l) * a2bc);  // (90)
  CHECK(psi_dd == doctest::Approx(-6.442883834804459).epsilon(1e-12));  // zz_fig6_fig7.json psi_dd_90
  const double exact_acc = -(M2 - M1) / (2 * a2bc);                     // (92): phi1'' = -phi2'' = phi3'' = -phi4''
  const double exact_sign[4] = {1, -1, 1, -1};
  const double den = (z.A - 2 * z.B - z.C) * a2bc;
  const double p1 = ((z.A - z.C) * M1 + 2 * z.B * M2) / den, p2 = (2 * z.B * M1 + (z.A - z.C) * M2) / den;  // (89)
  const double approx_acc[4] = {p1, p2, -p2, -p1};

  const Prepared<zeidis2019_model> exact;
  const Prepared<zeidis2019_pinv_model> approx;
  const CsvTable csv = read_csv(ref("zz_fig7_rotation_104.csv"));
  const std::vector<double> times = rows_up_to(csv.column("t"), 10);
  REQUIRE(times.size() == 1001);
  const auto xe = test::simulate_dopri5(exact, u, rest6, times, 1e-12);
  const auto xa = test::simulate_dopri5(approx, u, rest7, times, 1e-12);
  double worst_com = 0;
  for (size_t r = 0; r < times.size(); ++r) {
    const double t = times[r], psi = psi_dd * t * t / 2;
    INFO("t = ", t);
    for (const Vec* x : {&xe[r], &xa[r]}) {
      worst_com = std::max({worst_com, std::abs((*x)(0)), std::abs((*x)(1))});
      CHECK(std::abs((*x)(2) - csv.column("psi")[r]) <= 1e-8 * (1 + std::abs(psi)));
      CHECK(std::abs((*x)(2) - psi) <= 1e-10 * (1 + std::abs(psi)));
    }
    const std::vector<double> w = exact_rates(exact, xe[r]);
    for (int i = 0; i < 4; ++i) {
      const double we = exact_sign[i] * exact_acc * t, wa = approx_acc[i] * t;
      CHECK(std::abs(w[static_cast<size_t>(i)] - we) <= 1e-8 * (1 + std::abs(we)));
      CHECK(std::abs(w[static_cast<size_t>(i)] - csv.column("phid" + std::to_string(i + 1))[r]) <= 1e-8 * (1 + std::abs(we)));
      CHECK(std::abs(xa[r](3 + i) - wa) <= 1e-8 * (1 + std::abs(wa)));
    }
  }
  // The centre of mass does not move (the reference's own drift is 9e-12 m).
  CHECK(worst_com <= 1e-10);

  const Snap snaps[] = {{1, 7.13862778616115e-18, 1.8326888551854738e-16, -3.221441917402235, {}, {}},
                        {2, -3.9261857810858944e-16, 3.1527989624245433e-16, -12.885767669608885, {}, {}},
                        {5, 2.096770340089215e-13, 1.9444620383200827e-14, -80.53604793506045, {}, {}},
                        {10, 5.86203973979494e-14, -1.674832929973696e-14, -322.1441917402527, {}, {}}};
  const std::vector<double> st = {1, 2, 5, 10};
  const auto se = test::simulate_dopri5(exact, u, rest6, st, 1e-12);
  const auto sa = test::simulate_dopri5(approx, u, rest7, st, 1e-12);
  for (size_t k = 0; k < 4; ++k) {
    INFO("snapshot t = ", snaps[k].t);
    for (const Vec* x : {&se[k], &sa[k]}) {
      CHECK(std::abs((*x)(0) - snaps[k].x) <= 1e-8);
      CHECK(std::abs((*x)(1) - snaps[k].y) <= 1e-8);
      CHECK(std::abs((*x)(2) - snaps[k].psi) <= 1e-8 * std::abs(snaps[k].psi));
    }
  }
  check_ros2_agrees(exact, u, rest6, 1e-10, 1e-8);
  check_ros2_agrees(approx, u, rest7, 1e-10, 1e-8);
}

TEST_CASE("Zeidis Fig. 5 (pseudo-inverse model, torques (102)): closed form (97) and snapshots at t = 5, 10 s") {
  const Zeidis z;
  const std::vector<double> u = {0.05, 0.25, -0.05, 0.2};  // Eq. (102)
  const double M1 = u[0], M2 = u[1], M3 = u[2], M4 = u[3];
  // (94), with M_psi as corrected (4 (rho + l) in place of 4 (A + C), as in (45)).
  const double Mxi = z.R * (M1 + M2 + M3 + M4) / (4 * (z.A + z.C));
  const double Meta = -z.R * (M1 - M2 - M3 + M4) / (4 * (z.A + z.C));
  const double Mpsi = -z.R * (M1 - M2 + M3 - M4) / (4 * (z.rho + z.l) * (z.A + 2 * z.B - z.C));
  CHECK(Mpsi == doctest::Approx(14.496488628310031).epsilon(1e-12));  // zz_fig5_approx_102.json M_psi
  const Prepared<zeidis2019_pinv_model> approx;
  const CsvTable csv = read_csv(ref("zz_fig5_approx_102.csv"));
  const std::vector<double> times = rows_up_to(csv.column("t"), 10);
  REQUIRE(times.size() == 1001);
  const auto xa = test::simulate_dopri5(approx, u, rest7, times, 1e-12);
  for (size_t r = 0; r < times.size(); ++r) {
    const double t = times[r], ps = Mpsi * t * t / 2;
    INFO("t = ", t);
    // (97). DOPRI5's local tolerance 1e-12 over the ~1e3 steps to 10 s: 1e-10; and a relative heading error e
    // shifts the point by up to radius * e |psi|, so the tolerance follows |psi|.
    const double xc = Mxi / Mpsi * std::sin(ps) + Meta / Mpsi * std::cos(ps) - Meta / Mpsi;
    const double yc = -Mxi / Mpsi * std::cos(ps) + Meta / Mpsi * std::sin(ps) + Mxi / Mpsi;
    CHECK(std::abs(xa[r](0) - xc) <= 1e-10 * (1 + ps));
    CHECK(std::abs(xa[r](1) - yc) <= 1e-10 * (1 + ps));
    CHECK(std::abs(xa[r](2) - ps) <= 1e-10 * (1 + ps));
    CHECK(std::abs(xa[r](0) - csv.column("x_c")[r]) <= 1e-8);
    CHECK(std::abs(xa[r](1) - csv.column("y_c")[r]) <= 1e-8);
    CHECK(std::abs(xa[r](2) - csv.column("psi")[r]) <= 1e-8 * (1 + ps));
  }
  const Snap snaps[] = {{5, -0.08953364531706859, 0.06308322295208561, 181.2061078538754, {46.92352296888096, 880.3492043038473, -589.4401133947551, 316.712840667482}, {}},
                        {10, 0.1077500669203308, 0.17480469657535416, 724.8244314155014, {93.84704593776205, 1760.6984086076916, -1178.880226789509, 633.4256813349654}, {}}};
  const auto sa = test::simulate_dopri5(approx, u, rest7, {5, 10}, 1e-12);
  for (size_t k = 0; k < 2; ++k) {
    INFO("snapshot t = ", snaps[k].t);
    CHECK(std::abs(sa[k](0) - snaps[k].x) <= 1e-8);
    CHECK(std::abs(sa[k](1) - snaps[k].y) <= 1e-8);
    CHECK(std::abs(sa[k](2) - snaps[k].psi) <= 1e-8 * snaps[k].psi);
    for (int i = 0; i < 4; ++i) CHECK(std::abs(sa[k](3 + i) - snaps[k].rates[i]) <= 1e-8 * std::abs(snaps[k].rates[i]));
  }
  // psi reaches 725 rad at 10 s and the wheel rates 1760 rad/s: ROS2 at rtol 1e-8 (1e-10 would take ~1e7 steps)
  // drifts in the phase by ~2e-8 rad; compare to 1e-7.
  check_ros2_agrees(approx, u, rest7, 1e-8, 1e-7);
}
