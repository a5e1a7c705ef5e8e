#include "analysis/certificate_formulas.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "formalism/chaplygin.hpp"
#include "symbolic/ordered_text.hpp"
#include "symbolic/symbols.hpp"

namespace omnigen {

using GiNaC::ex;

namespace {

std::string num(double v) { return certificate_number(v); }

std::string str(const ex& e) { return ordered_text(e); }

// c_1*t_1 + c_2*t_2 ... with coefficients below 1e-13 of the largest (rounding of exact zeros) left out.
std::string linear(const std::vector<double>& c, const std::vector<std::string>& terms) {
  double big = 0;
  for (double x : c) big = std::max(big, std::abs(x));
  std::string out;
  for (size_t k = 0; k < c.size(); ++k) {
    if (std::abs(c[k]) <= 1e-13 * big || c[k] == 0) continue;
    const std::string t = (std::abs(c[k]) == 1 ? "" : num(std::abs(c[k])) + "*") + terms[k];
    out += out.empty() ? (c[k] < 0 ? "-" + t : t) : (c[k] < 0 ? " - " + t : " + " + t);
  }
  return out.empty() ? "0" : out;
}

// Parameters inside trigonometric functions (drive or roller angles) at their values (floats): with them symbolic
// the rational simplification of the Chaplygin maps grows without bound, and formulas in cos(beta_i) are not what
// a reader wants anyway.
Spec fold_angle_parameters(const Spec& spec) {
  std::set<std::string> inside;
  auto scan = [&](const ex& e) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::function>(*it))
        for (auto jt = it->preorder_begin(); jt != it->preorder_end(); ++jt)
          if (GiNaC::is_a<GiNaC::symbol>(*jt)) inside.insert(GiNaC::ex_to<GiNaC::symbol>(*jt).get_name());
  };
  for (const auto& w : spec.wheels)
    for (const ex* e : {&w.drive_x, &w.drive_y, &w.roller_x, &w.roller_y, &w.cos_gamma}) scan(*e);
  if (inside.empty()) return spec;
  GiNaC::exmap at;
  for (const auto& p : spec.parameters)
    if (inside.count(p.name)) at[sym(p.name)] = p.value;
  Spec out = spec;
  for (auto& w : out.wheels)
    for (ex* e : {&w.drive_x, &w.drive_y, &w.roller_x, &w.roller_y, &w.cos_gamma, &w.sin_gamma}) *e = GiNaC::evalf(e->subs(at));
  return out;
}

CertificateFormulas symbolic_formulas(const Spec& spec, const PlaneEquations& eq, const std::vector<std::string>& independent,
                                      bool chaplygin) {
  const Vehicle& v = eq.vehicle;
  CertificateFormulas f;
  const std::vector<ex> z = {v.v1, v.v2, v.omega};
  for (size_t i = 0; i < v.wheels.size(); ++i) {
    ex row = 0;
    for (unsigned k = 0; k < 3; ++k) row += GiNaC::normal(eq.qv.B(static_cast<unsigned>(i), k)) * z[k];
    f.constraint_rows.push_back("rate_" + v.wheels[i].name + " = " + str(row));
  }
  if (chaplygin) {
    const Spec folded = fold_angle_parameters(spec);
    const PlaneEquations feq = &folded == &spec ? eq : derive_plane(folded);
    const ChaplyginEquations ch = derive_chaplygin(folded, feq, independent);
    f.independent = ch.independent;
    for (size_t i = 0; i < ch.integrable.size(); ++i)
      f.integrable.push_back(str(ch.integrable[i].first) + " = " + str(ch.integrable[i].second) + " + C" + std::to_string(i + 1));
    ex xd = 0, yd = 0;
    for (size_t k = 0; k < ch.qdot.size(); ++k) xd += ch.a[k] * ch.qdot[k], yd += ch.b[k] * ch.qdot[k];
    f.nonholonomic = {"xdot = " + str(GiNaC::collect_common_factors(xd)), "ydot = " + str(GiNaC::collect_common_factors(yd))};
    const size_t m = ch.qdot.size();
    for (size_t i = 0; i < m; ++i)
      for (size_t j = i + 1; j < m; ++j) {
        const std::string ij = std::to_string(i + 1) + std::to_string(j + 1);
        const ex a = GiNaC::collect_common_factors(GiNaC::normal(ch.alpha(static_cast<unsigned>(i), static_cast<unsigned>(j))));
        const ex b = GiNaC::collect_common_factors(GiNaC::normal(ch.beta(static_cast<unsigned>(i), static_cast<unsigned>(j))));
        if (!a.is_zero()) f.brackets.push_back("alpha_" + ij + " = " + str(a));
        if (!b.is_zero()) f.brackets.push_back("beta_" + ij + " = " + str(b));
      }
  }
  f.energy = str(GiNaC::collect(GiNaC::expand(eq.qv.energy), GiNaC::lst{v.v1, v.v2, v.omega}));
  return f;
}

CertificateFormulas numeric_formulas(const Spec& spec, const PlaneEquations& eq, const std::vector<std::string>& independent,
                                     bool chaplygin) {
  const Vehicle& v = eq.vehicle;
  const GiNaC::exmap values = spec.parameter_values();
  const size_t n = v.wheels.size();
  CertificateFormulas f;
  Eigen::MatrixXd B(n, 3);
  for (size_t i = 0; i < n; ++i)
    for (unsigned k = 0; k < 3; ++k) B(static_cast<Eigen::Index>(i), k) = evaluate(eq.qv.B(static_cast<unsigned>(i), k), values);
  for (size_t i = 0; i < n; ++i)
    f.constraint_rows.push_back("rate_" + v.wheels[i].name + " = " +
                                linear({B(static_cast<Eigen::Index>(i), 0), B(static_cast<Eigen::Index>(i), 1), B(static_cast<Eigen::Index>(i), 2)}, {"v1", "v2", "omega"}));
  if (chaplygin) {
    f.independent = resolve_independent(spec, eq, independent);
    Eigen::Matrix3d BI;
    for (int r = 0; r < 3; ++r) BI.row(r) = B.row(static_cast<Eigen::Index>(f.independent[static_cast<size_t>(r)]));
    // Full-pivot LU: BI is well conditioned by the choice of the triple (or checked nonsingular when named).
    f.P = BI.fullPivLu().inverse();
    f.W = B * f.P;
    std::vector<std::string> q, rate;
    for (size_t k : f.independent) q.push_back("angle_" + v.wheels[k].name), rate.push_back("rate_" + v.wheels[k].name);
    f.integrable.push_back("phi = " + linear({f.P(2, 0), f.P(2, 1), f.P(2, 2)}, q) + " + C1");
    int c = 2;
    for (size_t i = 0; i < n; ++i) {
      if (std::find(f.independent.begin(), f.independent.end(), i) != f.independent.end()) continue;
      const auto r = static_cast<Eigen::Index>(i);
      f.integrable.push_back("angle_" + v.wheels[i].name + " = " + linear({f.W(r, 0), f.W(r, 1), f.W(r, 2)}, q) + " + C" + std::to_string(c++));
    }
    // xdot = sum_j (P_0j cos(phi) - P_1j sin(phi)) rate_j, ydot = sum_j (P_0j sin(phi) + P_1j cos(phi)) rate_j.
    std::string xd, yd;
    for (int j = 0; j < 3; ++j) {
      const std::string t = rate[static_cast<size_t>(j)];
      xd += (j ? " + (" : "(") + linear({f.P(0, j), -f.P(1, j)}, {"cos(phi)", "sin(phi)"}) + ")*" + t;
      yd += (j ? " + (" : "(") + linear({f.P(1, j), f.P(0, j)}, {"cos(phi)", "sin(phi)"}) + ")*" + t;
    }
    f.nonholonomic = {"xdot = " + xd, "ydot = " + yd};
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const double m0 = f.P(0, i) * f.P(2, j) - f.P(0, j) * f.P(2, i);
        const double m1 = f.P(1, i) * f.P(2, j) - f.P(1, j) * f.P(2, i);
        f.bracket_coefficients.push_back({-m1, -m0, m0, -m1});
        const std::string ij = std::to_string(i + 1) + std::to_string(j + 1);
        f.brackets.push_back("alpha_" + ij + " = " + linear({-m1, -m0}, {"cos(phi)", "sin(phi)"}));
        f.brackets.push_back("beta_" + ij + " = " + linear({m0, -m1}, {"cos(phi)", "sin(phi)"}));
      }
  }
  // E = z^T S z / 2.
  Eigen::Matrix3d S;
  for (unsigned a = 0; a < 3; ++a)
    for (unsigned b = 0; b < 3; ++b) S(a, b) = evaluate(eq.qv.S(a, b), values);
  f.energy = linear({S(0, 0) / 2, (S(0, 1) + S(1, 0)) / 2, (S(0, 2) + S(2, 0)) / 2, S(1, 1) / 2, (S(1, 2) + S(2, 1)) / 2, S(2, 2) / 2},
                    {"v1^2", "v1*v2", "v1*omega", "v2^2", "v2*omega", "omega^2"});
  return f;
}

}  // namespace

FormulaMode choose_formula_mode(const Spec& spec, const PlaneEquations& eq, std::string& reason) {
  if (eq.vehicle.wheels.size() > 8) {
    reason = "more than 8 wheels";
    return FormulaMode::numeric;
  }
  const Spec folded = fold_angle_parameters(spec);
  std::set<std::string> symbols;
  const GiNaC::numeric big(1000000);
  auto scan = [&](const ex& e) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
      if (GiNaC::is_a<GiNaC::symbol>(*it)) symbols.insert(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
      if (GiNaC::is_a<GiNaC::function>(*it) && reason.empty()) reason = "angles whose cosines are not exact numbers";
      if (GiNaC::is_a<GiNaC::numeric>(*it) && reason.empty()) {
        const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(*it);
        if (!x.is_rational()) reason = "angles given as parameters or decimals (their cosines are decimals)";
        else if (abs(x.numer()) > big || x.denom() > big) reason = "numbers with more than 6 digits";
      }
    }
  };
  reason.clear();
  for (const auto& w : folded.wheels)
    for (const ex* e : {&w.x.value, &w.y.value, &w.drive_x, &w.drive_y, &w.roller_x, &w.roller_y, &w.cos_gamma, &w.radius.value,
                        &w.mass.value, &w.inertia_axial.value, &w.inertia_diametral.value})
      scan(*e);
  for (const ex* e : {&folded.platform.mass.value, &folded.platform.inertia.value, &folded.platform.com_x.value, &folded.platform.com_y.value})
    scan(*e);
  if (reason.empty() && symbols.size() > 12) reason = "more than 12 parameters in the geometry";
  if (!reason.empty()) return FormulaMode::numeric;
  reason = "small exact numbers and few parameters";
  return FormulaMode::symbolic;
}

CertificateFormulas certificate_formulas(const Spec& spec, const PlaneEquations& eq, const std::vector<std::string>& independent,
                                         bool chaplygin, FormulaMode mode) {
  std::string reason;
  if (mode == FormulaMode::automatic) mode = choose_formula_mode(spec, eq, reason);
  else reason = "requested";
  CertificateFormulas f = mode == FormulaMode::symbolic ? symbolic_formulas(spec, eq, independent, chaplygin)
                                                        : numeric_formulas(spec, eq, independent, chaplygin);
  f.mode = mode == FormulaMode::symbolic ? "symbolic" : "numeric";
  f.reason = reason;
  return f;
}

}  // namespace omnigen
