#include "formalism/regressor.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "symbolic/body_friction.hpp"
#include "symbolic/derivative.hpp"
#include "symbolic/numeric_value.hpp"
#include "symbolic/drive.hpp"
#include "symbolic/symbols.hpp"

namespace omnigen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

size_t node_count(const ex& e) {
  size_t n = 0;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) ++n;
  return n;
}

bool has_any(const ex& e, const std::vector<ex>& syms) {
  for (const auto& s : syms)
    if (e.has(s)) return true;
  return false;
}

}  // namespace

std::string canonical_string(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    std::ostringstream s;
    s << e;
    return s.str();
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) return GiNaC::ex_to<GiNaC::symbol>(e).get_name();
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const bool add = GiNaC::is_a<GiNaC::add>(e);
    std::vector<std::string> parts;
    ex number = add ? ex(0) : ex(1);
    for (size_t i = 0; i < e.nops(); ++i) {
      if (GiNaC::is_a<GiNaC::numeric>(e.op(i))) number = e.op(i);
      else parts.push_back(canonical_string(e.op(i)));
    }
    std::sort(parts.begin(), parts.end());
    std::string s;
    if (add) {
      for (const auto& p : parts) s += s.empty() ? p : (p[0] == '-' ? " - " + p.substr(1) : " + " + p);
      if (!number.is_zero()) s += " + " + canonical_string(number);
      return "(" + s + ")";
    }
    if (number == -1) s = "-";
    else if (number != 1) s = canonical_string(number) + "*";
    for (size_t i = 0; i < parts.size(); ++i) s += (i ? "*" : "") + parts[i];
    return s;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) return canonical_string(e.op(0)) + "^" + canonical_string(e.op(1));
  if (GiNaC::is_a<GiNaC::function>(e)) {
    std::string s = GiNaC::ex_to<GiNaC::function>(e).get_name() + "(";
    for (size_t i = 0; i < e.nops(); ++i) s += (i ? ", " : "") + canonical_string(e.op(i));
    return s + ")";
  }
  std::ostringstream s;
  s << e;
  return s.str();
}

namespace {

// The spec's dynamic quantities (masses, inertias, friction coefficients) and geometry (positions, radii, roller
// axes, actuator constants, smoothing speeds), as their parameters' names, with everything folded.
struct ParameterRoles {
  std::set<std::string> dynamic, geometry;
  std::vector<ex> quantities;  // the dynamic quantities themselves (theta must enter each linearly)
  ex com_x, com_y;             // the whole vehicle's centre of mass (body friction acts there; 0 without it)
};

ParameterRoles parameter_roles(const Spec& spec, const PlaneEquations& eq, const GiNaC::exmap& fold) {
  ParameterRoles roles;
  auto folded = [&](const ex& e) { return e.subs(fold); };
  std::set<std::string>& dynamic = roles.dynamic;
  std::set<std::string>& geometry = roles.geometry;
  collect_symbol_names(folded(spec.platform.mass.value), dynamic);
  collect_symbol_names(folded(spec.platform.inertia.value), dynamic);
  collect_symbol_names(folded(spec.platform.com_x.value), geometry);
  collect_symbol_names(folded(spec.platform.com_y.value), geometry);
  for (const auto& w : spec.wheels) {
    for (const Quantity* q : {&w.mass, &w.inertia_axial, &w.inertia_diametral, &w.friction.viscous, &w.friction.coulomb})
      collect_symbol_names(folded(q->value), dynamic);
    for (const Quantity* q : {&w.x, &w.y, &w.radius, &w.friction.eps, &w.actuator.torque_constant, &w.actuator.gear_ratio,
                              &w.actuator.resistance, &w.actuator.supply_voltage})
      collect_symbol_names(folded(q->value), geometry);
    for (const ex& d : {w.drive_x, w.drive_y, w.roller_x, w.roller_y, w.cos_gamma, w.sin_gamma})
      collect_symbol_names(folded(d), geometry);
  }
  // Body friction: linear in its four coefficients; the smoothing speeds and the point it acts at are geometry. That
  // point, the vehicle's centre of mass, depends on the masses unless it is at O for every mass (a symmetric
  // layout): the masses are then geometry too (read from p), since F r_c(m) is not linear in F and m jointly.
  const BodyFrictionSpec& bf = spec.platform.friction;
  const Vehicle& v = eq.vehicle;
  if (bf.present) {  // normal() of the centre of mass is slow for many wheels, and only body friction needs it
    roles.com_x = GiNaC::normal(GiNaC::expand(folded(v.com_x)));
    roles.com_y = GiNaC::normal(GiNaC::expand(folded(v.com_y)));
    for (const Quantity* q : {&bf.coulomb, &bf.viscous, &bf.yaw_coulomb, &bf.yaw_viscous}) collect_symbol_names(folded(q->value), dynamic);
    for (const Quantity* q : {&bf.eps, &bf.eps_yaw}) collect_symbol_names(folded(q->value), geometry);
    collect_symbol_names(roles.com_x, geometry);
    collect_symbol_names(roles.com_y, geometry);
  }
  roles.quantities = {folded(spec.platform.mass.value), folded(spec.platform.inertia.value)};
  for (const auto& w : spec.wheels)
    for (const Quantity* q : {&w.mass, &w.inertia_axial, &w.inertia_diametral, &w.friction.viscous, &w.friction.coulomb})
      roles.quantities.push_back(folded(q->value));
  if (bf.present)
    for (const Quantity* q : {&bf.coulomb, &bf.viscous, &bf.yaw_coulomb, &bf.yaw_viscous}) roles.quantities.push_back(folded(q->value));
  return roles;
}

// The equations' matrices with the folded parameters at their values.
struct FoldedMatrices {
  matrix S, X0, G, B, P;
};

FoldedMatrices folded_matrices(const PlaneEquations& eq, const GiNaC::exmap& fold) {
  auto m = [&](const ex& e) { return GiNaC::ex_to<matrix>(e.subs(fold)); };
  return {m(eq.qv.S), m(eq.qv.X0), m(eq.qv.G), m(eq.qv.B), m(eq.qv.P)};
}

// r = S zdot - X0 - G tau_axle(u, B z) - body friction; fills reg.zdot and reg.inputs.
std::vector<ex> residual(const Spec& spec, const PlaneEquations& eq, const GiNaC::exmap& fold, const FoldedMatrices& M,
                         const ParameterRoles& roles, Regressor& reg) {
  const Vehicle& v = eq.vehicle;
  auto folded = [&](const ex& e) { return e.subs(fold); };
  const std::vector<ex> z = {v.v1, v.v2, v.omega};
  reg.zdot = {sym("v1dot"), sym("v2dot"), sym("omegadot")};
  std::vector<ex> tau;
  for (size_t i = 0; i < spec.wheels.size(); ++i) {
    const AxleTorqueLaw law = axle_torque_law(spec.wheels[i]);
    reg.inputs.push_back(sym(law.input_name));
    ex rate = 0;
    for (unsigned a = 0; a < 3; ++a) rate += M.B(static_cast<unsigned>(i), a) * z[a];
    tau.push_back(folded(axle_torque(law.gain, law.damping, law.coulomb, law.eps, reg.inputs.back(), rate)));
  }
  const BodyFrictionSpec& bf = spec.platform.friction;
  std::vector<ex> body(3, ex(0));
  if (bf.present)
    body = body_friction_forces({folded(bf.coulomb.value), folded(bf.viscous.value), folded(bf.yaw_coulomb.value),
                                 folded(bf.yaw_viscous.value), folded(bf.eps.value), folded(bf.eps_yaw.value), roles.com_x, roles.com_y},
                                z);
  std::vector<ex> r(3);
  for (unsigned a = 0; a < 3; ++a) {
    ex e = -M.X0(a, 0) - body[a];
    for (unsigned b = 0; b < 3; ++b) e += M.S(a, b) * reg.zdot[b];
    for (size_t i = 0; i < tau.size(); ++i) e -= M.G(a, static_cast<unsigned>(i)) * tau[i];
    r[a] = e;
  }
  return r;
}

// theta: dynamic, not geometry, present in r, and every dynamic quantity linear in them jointly. S, P (so X0) are
// linear in the masses and inertias and tau in the friction coefficients, so r is then linear in theta.
std::vector<ex> select_theta(const Spec& spec, const GiNaC::exmap& fold, const ParameterRoles& roles, const std::vector<ex>& r) {
  std::vector<ex> theta;
  for (const auto& p : spec.parameters) {
    const ex s = sym(p.name);
    if (fold.count(s) || !roles.dynamic.count(p.name) || roles.geometry.count(p.name)) continue;
    if (std::any_of(r.begin(), r.end(), [&](const ex& e) { return e.has(s); })) theta.push_back(s);
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t j = 0; j < theta.size() && !changed; ++j) {
      const GiNaC::symbol& s = GiNaC::ex_to<GiNaC::symbol>(theta[j]);
      if (std::any_of(roles.quantities.begin(), roles.quantities.end(), [&](const ex& q) { return has_any(GiNaC::expand(derivative(q, s)), theta); })) {
        theta.erase(theta.begin() + static_cast<long>(j));
        changed = true;
      }
    }
  }
  return theta;
}

// r = Y theta - bu.
void split_residual(const std::vector<ex>& r, Regressor& reg) {
  const unsigned nt = static_cast<unsigned>(reg.theta.size());
  reg.Y = matrix(3, nt);
  reg.bu = matrix(3, 1);
  GiNaC::exmap theta_zero;
  for (const auto& t : reg.theta) theta_zero[t] = 0;
  std::vector<GiNaC::symbol> wrt;
  for (const auto& t : reg.theta) wrt.push_back(GiNaC::ex_to<GiNaC::symbol>(t));
  for (unsigned a = 0; a < 3; ++a) {
    const std::vector<ex> g = gradient(r[a], wrt);
    for (unsigned j = 0; j < nt; ++j) reg.Y(a, j) = g[j];
    reg.bu(a, 0) = -r[a].subs(theta_zero);
  }
}

// Y theta = S(theta) zdot - K(z, P(theta) z) + friction terms, and K sees only the first two rows of P; so a
// combination c of columns vanishes for all signals iff it vanishes on the entries of S, the first two rows of P,
// G diag(viscous) B and G(:, i) coulomb_i (tanh of different wheels' rates being independent functions).
std::vector<ex> signal_free_entries(const Spec& spec, const GiNaC::exmap& fold, const FoldedMatrices& M, const ParameterRoles& roles) {
  auto folded = [&](const ex& e) { return e.subs(fold); };
  const BodyFrictionSpec& bf = spec.platform.friction;
  std::vector<ex> entries;
  for (unsigned a = 0; a < 3; ++a)
    for (unsigned b = a; b < 3; ++b) entries.push_back(M.S(a, b));
  for (unsigned a = 0; a < 2; ++a)
    for (unsigned b = 0; b < 3; ++b) entries.push_back(M.P(a, b));
  // The body friction's viscous part is linear in z like the axles' (one family of functions, summed); its Coulomb
  // parts are functions of their own: C^T C z / sqrt(|C z|^2 + eps^2) and omega / sqrt(omega^2 + eps_yaw^2).
  const matrix C = {{ex(1), ex(0), -roles.com_y}, {ex(0), ex(1), roles.com_x}};
  const matrix CtC = C.transpose().mul(C);
  for (unsigned a = 0; a < 3; ++a)
    for (unsigned b = 0; b < 3; ++b) {
      ex e = 0;
      for (size_t i = 0; i < spec.wheels.size(); ++i)
        e += M.G(a, static_cast<unsigned>(i)) * folded(spec.wheels[i].friction.viscous.value) * M.B(static_cast<unsigned>(i), b);
      if (bf.present) e += folded(bf.viscous.value) * CtC(a, b) + (a == 2 && b == 2 ? folded(bf.yaw_viscous.value) : ex(0));
      entries.push_back(e);
    }
  for (size_t i = 0; i < spec.wheels.size(); ++i)
    for (unsigned a = 0; a < 3; ++a) entries.push_back(M.G(a, static_cast<unsigned>(i)) * folded(spec.wheels[i].friction.coulomb.value));
  if (bf.present) {
    for (unsigned a = 0; a < 3; ++a)
      for (unsigned b = a; b < 3; ++b) entries.push_back(folded(bf.coulomb.value) * CtC(a, b));
    entries.push_back(folded(bf.yaw_coulomb.value));
  }
  return entries;
}

// W[i][j] = d entries[i] / d theta_j (small expressions in the geometry), and its values at the spec's values.
struct Dependence {
  std::vector<std::vector<ex>> W;
  Eigen::MatrixXd Wn;
  int rows() const { return static_cast<int>(W.size()); }
  const ex& at(int i, unsigned j) const { return W[static_cast<size_t>(i)][j]; }
};

Dependence dependence(const std::vector<ex>& entries, const std::vector<ex>& theta, const GiNaC::exmap& values) {
  const int nr = static_cast<int>(entries.size());
  const unsigned nt = static_cast<unsigned>(theta.size());
  Dependence d;
  d.W.assign(static_cast<size_t>(nr), std::vector<ex>(nt));
  d.Wn = Eigen::MatrixXd::Zero(nr, nt);
  const NumericValue value(values);
  std::vector<GiNaC::symbol> wrt;
  for (const auto& t : theta) wrt.push_back(GiNaC::ex_to<GiNaC::symbol>(t));
  for (int i = 0; i < nr; ++i) {
    const std::vector<ex> g = gradient(entries[static_cast<size_t>(i)], wrt);
    for (unsigned j = 0; j < nt; ++j) {
      d.W[static_cast<size_t>(i)][j] = GiNaC::expand(g[j]);
      d.Wn(i, j) = value(d.W[static_cast<size_t>(i)][j]);
    }
  }
  return d;
}

// Whether column j is a combination of the accepted columns piv at the spec's values: the positions in piv of
// the columns with a non-zero coefficient, or nothing.
std::optional<std::vector<unsigned>> numeric_support(const Dependence& d, const std::vector<int>& piv, unsigned j) {
  if (piv.empty()) return std::nullopt;
  Eigen::MatrixXd P(d.rows(), static_cast<long>(piv.size()));
  for (size_t k = 0; k < piv.size(); ++k) P.col(static_cast<long>(k)) = d.Wn.col(piv[k]);
  const Eigen::VectorXd coef = P.colPivHouseholderQr().solve(d.Wn.col(j));
  const double res = (P * coef - d.Wn.col(j)).norm();
  if (!(res <= 1e-9 * std::max(1e-300, d.Wn.col(j).norm()))) return std::nullopt;
  std::vector<unsigned> act;
  for (unsigned q = 0; q < piv.size(); ++q)
    if (std::abs(coef(q)) > 1e-10 * coef.cwiseAbs().maxCoeff()) act.push_back(q);
  return act;
}

// The coefficients of column j in the accepted columns piv[act], solved symbolically on as many rows where those
// columns are independent (at the spec's values) and checked on every row; per accepted column (0 outside act).
// Nothing when they do not hold symbolically, or when the elimination would be too large to be quick.
std::optional<std::vector<ex>> symbolic_coefficients(const Dependence& d, const std::vector<int>& piv, const std::vector<unsigned>& act,
                                                     unsigned j) {
  const int nr = d.rows();
  const unsigned k = static_cast<unsigned>(act.size());
  std::vector<int> rows;
  Eigen::MatrixXd R(0, k);
  for (int i = 0; i < nr && rows.size() < k; ++i) {
    Eigen::MatrixXd R2(R.rows() + 1, k);
    R2.topRows(R.rows()) = R;
    for (unsigned q = 0; q < k; ++q) R2(R.rows(), q) = d.Wn(i, piv[act[q]]);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(R2);
    lu.setThreshold(1e-10);
    if (lu.rank() == R2.rows()) R = R2, rows.push_back(i);
  }
  matrix A(k, k), b(k, 1), vars(k, 1);
  size_t size = 0;  // symbolic elimination with large trigonometric entries is slow: bounded
  if (rows.size() == k)
    for (unsigned q = 0; q < k; ++q) {
      for (unsigned t = 0; t < k; ++t) A(q, t) = d.at(rows[q], static_cast<unsigned>(piv[act[t]])), size += node_count(A(q, t));
      b(q, 0) = d.at(rows[q], j);
      size += node_count(b(q, 0));
      vars(q, 0) = GiNaC::symbol("omnigen_k" + std::to_string(q));
    }
  if (!(k > 0 && rows.size() == k && size <= 2000)) return std::nullopt;
  try {
    const matrix sol = A.solve(vars, b);
    std::vector<ex> c(piv.size(), ex(0));
    for (unsigned q = 0; q < k; ++q) c[act[q]] = GiNaC::normal(sol(q, 0));
    for (int i = 0; i < nr; ++i) {
      ex s = -d.at(i, j);
      for (unsigned q = 0; q < piv.size(); ++q)
        if (!c[q].is_zero()) s += c[q] * d.at(i, static_cast<unsigned>(piv[q]));
      if (!GiNaC::normal(s).is_zero()) return std::nullopt;
    }
    return c;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// A dependent column j: theta_j's column = sum_k coef[k] * column piv[k].
using Dependent = std::pair<unsigned, std::vector<ex>>;

// A coefficient's text with a run-independent sign: normal() fixes the signs of numerator and denominator by
// GiNaC's run-dependent term order ((a - b)^-1 (c - d) in one run, -(b - a)^-1 (c - d) in the next), so the
// denominator's sign is chosen here, by its text. Returns " + c*name" or " - c*name".
std::string coefficient_term(const ex& coefficient, const std::string& name) {
  const ex nd = GiNaC::numer_denom(GiNaC::normal(coefficient));
  ex num = GiNaC::expand(nd.op(0)), den = GiNaC::expand(nd.op(1));
  // A symbolic denominator: the one whose text does not start with a minus sign (-3*L^2 becomes 3*L^2), else by text.
  const std::string den_text = canonical_string(den), minus_text = canonical_string(GiNaC::expand(-den));
  const bool flip = GiNaC::is_a<GiNaC::numeric>(den) ? GiNaC::ex_to<GiNaC::numeric>(den).is_negative()  // a number: positive
                    : (den_text[0] == '-') != (minus_text[0] == '-') ? den_text[0] == '-'
                                                                     : minus_text < den_text;
  if (flip) num = GiNaC::expand(-num), den = GiNaC::expand(-den);
  const ex cj = den == 1 ? num : num / den;
  if (cj == 1) return " + " + name;
  if (cj == -1) return " - " + name;
  // A product or power in the denominator is parenthesised: r^2/(3*L^2), not r^2/3*L^2.
  const std::string ds = canonical_string(den);
  const bool atom = GiNaC::is_a<GiNaC::numeric>(den) || GiNaC::is_a<GiNaC::symbol>(den) || ds.front() == '(';
  const std::string cs = den == 1 ? canonical_string(num) : canonical_string(num) + "/" + (atom ? ds : "(" + ds + ")");
  return cs[0] == '-' ? " - " + cs.substr(1) + "*" + name : " + " + cs + "*" + name;
}

// Base parameter k (its column piv[k]) and its formula: the base column's own parameter first, then the others
// in theta order.
void add_base_parameter(Regressor& reg, size_t k, const std::vector<Dependent>& dependents) {
  const std::vector<int>& piv = reg.base_columns;
  ex b = reg.theta[static_cast<size_t>(piv[k])];
  // A dependent column only involves the columns accepted before it.
  for (const auto& [j, c] : dependents)
    if (k < c.size()) b += c[k] * reg.theta[j];
  reg.base.push_back(b);
  std::string f = canonical_string(reg.theta[static_cast<size_t>(piv[k])]);
  for (const auto& [j, c] : dependents)
    if (k < c.size() && !c[k].is_zero()) f += coefficient_term(c[k], canonical_string(reg.theta[j]));
  reg.base_formulas.push_back(f);
}

}  // namespace

Regressor derive_regressor(const Spec& spec, const PlaneEquations& eq, const GiNaC::exmap& fold) {
  Regressor reg;
  // Which parameters are inertial or friction ("dynamic") and which describe geometry or actuators.
  const ParameterRoles roles = parameter_roles(spec, eq, fold);
  const FoldedMatrices M = folded_matrices(eq, fold);
  const std::vector<ex> r = residual(spec, eq, fold, M, roles, reg);
  reg.theta = select_theta(spec, fold, roles, r);
  split_residual(r, reg);

  // Base parameters: the columns of Y that are combinations of earlier ones, found numerically at the spec's
  // values and then solved and checked symbolically (a column dependent only at these values stays a base column).
  const Dependence d = dependence(signal_free_entries(spec, fold, M, roles), reg.theta, spec.parameter_values());
  std::vector<Dependent> dependents;
  for (unsigned j = 0; j < reg.theta.size(); ++j) {
    std::optional<std::vector<ex>> c;
    if (const auto act = numeric_support(d, reg.base_columns, j)) c = symbolic_coefficients(d, reg.base_columns, *act, j);
    if (c) dependents.emplace_back(j, std::move(*c));
    else reg.base_columns.push_back(static_cast<int>(j));
  }
  for (size_t k = 0; k < reg.base_columns.size(); ++k) add_base_parameter(reg, k, dependents);
  return reg;
}

}  // namespace omnigen
