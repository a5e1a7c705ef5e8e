#include "formalism/chaplygin.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "symbolic/linalg.hpp"
#include "symbolic/polynomial.hpp"
#include "symbolic/symbols.hpp"

namespace omnigen {

using GiNaC::ex;
using GiNaC::matrix;

ChaplyginEquations chaplygin_equations(const PlaneEquations& eq, const matrix& Mfull, const matrix& P, const matrix& W,
                                       std::vector<size_t> independent, std::vector<ex> q, std::vector<ex> qdot,
                                       std::string kind, bool with_extra) {
  const Vehicle& v = eq.vehicle;
  const size_t m = qdot.size(), n = v.wheels.size();
  ChaplyginEquations ch;
  ch.kind = std::move(kind);
  ch.independent = std::move(independent);
  ch.q = std::move(q);
  ch.qdot = std::move(qdot);
  ch.P = P;
  ch.W = W;
  const ex phi = v.phi;
  const ex c = GiNaC::cos(phi), s = GiNaC::sin(phi);

  // T* = 1/2 qdot^T [P; W]^T M [P; W] qdot.
  matrix PW(static_cast<unsigned>(3 + n), static_cast<unsigned>(m));
  for (unsigned j = 0; j < m; ++j) {
    for (unsigned i = 0; i < 3; ++i) PW(i, j) = P(i, j);
    for (unsigned i = 0; i < n; ++i) PW(3 + i, j) = W(i, j);
  }
  ch.Mstar = PW.transpose().mul(Mfull).mul(PW);
  for (unsigned i = 0; i < m; ++i)
    for (unsigned j = 0; j < m; ++j) ch.Mstar(i, j) = GiNaC::normal(ch.Mstar(i, j));

  // Nonholonomic constraints (Eq. 17): (xdot, ydot) = R(phi) P_xy qdot.
  for (unsigned j = 0; j < m; ++j) {
    ch.a.push_back(c * P(0, j) - s * P(1, j));
    ch.b.push_back(s * P(0, j) + c * P(1, j));
  }
  // Bracket coefficients (Eq. 19): the coefficients depend on q only through phi = P_phi . q.
  ch.alpha = matrix(static_cast<unsigned>(m), static_cast<unsigned>(m));
  ch.beta = matrix(static_cast<unsigned>(m), static_cast<unsigned>(m));
  const GiNaC::symbol& ph = GiNaC::ex_to<GiNaC::symbol>(phi);
  for (unsigned i = 0; i < m; ++i)
    for (unsigned j = 0; j < m; ++j) {
      ch.alpha(i, j) = GiNaC::expand(ch.a[i].diff(ph) * P(2, j) - ch.a[j].diff(ph) * P(2, i));
      ch.beta(i, j) = GiNaC::expand(ch.b[i].diff(ph) * P(2, j) - ch.b[j].diff(ph) * P(2, i));
    }

  // P_s = sum_k (dT/dxdot alpha_ks + dT/dydot beta_ks) qdot_k (Eq. 23) in closed form: (dT/dxdot, dT/dydot) is
  // R(phi) p with the body momentum p_a = (M [P; W] qdot)_a, a = v1, v2, and with m0 = P_0k P_2s - P_0s P_2k,
  // m1 = P_1k P_2s - P_1s P_2k the brackets are alpha_ks = -m1 cos - m0 sin, beta_ks = m0 cos - m1 sin, so the
  // rotation cancels exactly (R^T R = E):  P_s = sum_k (m0 p_2 - m1 p_1) qdot_k, a quadratic form in qdot with
  // constant coefficients. (Expanding T with R(phi) and reducing sin^2 + cos^2 = 1 gives the same polynomial,
  // at a cost that grew to tens of seconds for 8 wheels with every number a parameter.)
  ex p1 = 0, p2 = 0;
  for (unsigned j = 0; j < 3 + n; ++j)
    for (unsigned l = 0; l < m; ++l) {
      if (!Mfull(0, j).is_zero()) p1 += Mfull(0, j) * PW(j, l) * ch.qdot[l];
      if (!Mfull(1, j).is_zero()) p2 += Mfull(1, j) * PW(j, l) * ch.qdot[l];
    }
  for (unsigned s_ = 0; s_ < m; ++s_) {
    ex Ps = 0;
    if (with_extra)
      for (unsigned k = 0; k < m; ++k) {
        const ex m0 = P(0, k) * P(2, s_) - P(0, s_) * P(2, k), m1 = P(1, k) * P(2, s_) - P(1, s_) * P(2, k);
        Ps += (m0 * p2 - m1 * p1) * ch.qdot[k];
      }
    ch.extra.push_back(GiNaC::normal(GiNaC::expand(Ps)));
    ex Q = 0;
    for (unsigned i = 0; i < n; ++i) Q += W(i, s_) * v.wheels[i].torque;
    ch.forces.push_back(Q);
  }
  ex phi_rel = 0;
  for (unsigned j = 0; j < m; ++j) phi_rel += P(2, j) * ch.q[j];
  ch.integrable.emplace_back(phi, GiNaC::normal(phi_rel));
  return ch;
}

std::vector<size_t> best_conditioned_triple(const Spec& spec, const PlaneEquations& eq) {
  const GiNaC::exmap values = spec.parameter_values();
  const size_t n = eq.vehicle.wheels.size();
  Eigen::MatrixXd B(n, 3);
  for (size_t i = 0; i < n; ++i)
    for (unsigned j = 0; j < 3; ++j) B(i, j) = evaluate(eq.qv.B(static_cast<unsigned>(i), j), values);
  std::vector<size_t> best;
  double best_sigma = 0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      for (size_t k = j + 1; k < n; ++k) {
        Eigen::Matrix3d Bi;
        Bi << B.row(i), B.row(j), B.row(k);
        const Eigen::Vector3d sv = Bi.jacobiSvd().singularValues();
        // Strictly better by a margin, so that rounding does not pick between equally good triples.
        if (sv(2) / sv(0) > best_sigma * (1 + 1e-9)) best_sigma = sv(2) / sv(0), best = {i, j, k};
      }
  return best;
}

std::vector<size_t> resolve_independent(const Spec& spec, const PlaneEquations& eq, const std::vector<std::string>& names) {
  const Vehicle& v = eq.vehicle;
  const size_t n = v.wheels.size();
  std::vector<size_t> ind;
  if (names.empty()) {
    ind = best_conditioned_triple(spec, eq);
  } else {
    if (names.size() != 3)
      throw UserError({spec.file, 0, 0}, "--independent", "expected three wheel names (the plane vehicle has 3 degrees of freedom)");
    for (const auto& name : names) {
      size_t k = n;
      for (size_t i = 0; i < n; ++i)
        if (v.wheels[i].name == name) k = i;
      if (k == n) throw UserError({spec.file, 0, 0}, "--independent", "unknown wheel '" + name + "'");
      ind.push_back(k);
    }
  }
  matrix BI(3, 3);
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned j = 0; j < 3; ++j) BI(r, j) = eq.qv.B(static_cast<unsigned>(ind[r]), j);
  if (ind.size() != 3 || std::abs(evaluate(BI.determinant(), spec.parameter_values())) < 1e-12)
    throw UserError({spec.file, 0, 0}, "--independent", "the rolling constraints of these wheels are dependent; choose three wheels whose rows of B are independent");
  return ind;
}

ChaplyginEquations derive_chaplygin(const Spec& spec, const PlaneEquations& eq, const std::vector<std::string>& names) {
  const Vehicle& v = eq.vehicle;
  const size_t n = v.wheels.size();
  const std::vector<size_t> ind = resolve_independent(spec, eq, names);
  matrix BI(3, 3);
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned j = 0; j < 3; ++j) BI(r, j) = eq.qv.B(static_cast<unsigned>(ind[r]), j);
  const matrix P = adjugate_inverse(BI);
  const matrix W = eq.qv.B.mul(P);
  std::vector<ex> q, qd;
  for (size_t k : ind) {
    q.push_back(v.wheels[k].angle);
    qd.push_back(v.wheels[k].rate);
  }
  ChaplyginEquations ch = chaplygin_equations(eq, eq.qv.M, P, W, ind, q, qd, "chaplygin", true);
  for (size_t i = 0; i < n; ++i) {
    if (std::find(ind.begin(), ind.end(), i) != ind.end()) continue;
    ex rel = 0;
    for (unsigned j = 0; j < 3; ++j) rel += GiNaC::normal(W(static_cast<unsigned>(i), j)) * q[j];
    ch.integrable.emplace_back(v.wheels[i].angle, rel);
  }
  return ch;
}

ChaplyginEquations derive_pseudoinverse(const PlaneEquations& eq, bool with_nonholonomic_terms) {
  const Vehicle& v = eq.vehicle;
  const size_t n = v.wheels.size();
  const matrix& B = eq.qv.B;
  const matrix Bt = B.transpose();
  matrix P = adjugate_inverse(Bt.mul(B)).mul(Bt);  // (B^T B)^-1 B^T, Eq. (35)-(36)
  for (unsigned i = 0; i < P.rows(); ++i)
    for (unsigned j = 0; j < P.cols(); ++j) P(i, j) = GiNaC::normal(P(i, j));
  matrix W(static_cast<unsigned>(n), static_cast<unsigned>(n));
  std::vector<size_t> ind;
  std::vector<ex> q, qd;
  for (size_t i = 0; i < n; ++i) {
    W(static_cast<unsigned>(i), static_cast<unsigned>(i)) = 1;
    ind.push_back(i);
    q.push_back(v.wheels[i].angle);
    qd.push_back(v.wheels[i].rate);
  }
  return chaplygin_equations(eq, eq.qv.M, P, W, ind, q, qd, with_nonholonomic_terms ? "pseudoinverse_nh" : "pseudoinverse",
                             with_nonholonomic_terms);
}

}  // namespace omnigen
