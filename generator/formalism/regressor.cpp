#include "formalism/regressor.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "symbolic/body_friction.hpp"
#include "symbolic/drive.hpp"
#include "symbolic/symbols.hpp"

namespace omnigen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

void collect_symbols(const ex& e, std::set<std::string>& out) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) out.insert(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
}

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

Regressor derive_regressor(const Spec& spec, const PlaneEquations& eq, const GiNaC::exmap& fold) {
  Regressor reg;
  const Vehicle& v = eq.vehicle;
  auto folded = [&](const ex& e) { return e.subs(fold); };
  const std::vector<ex> z = {v.v1, v.v2, v.omega};
  reg.zdot = {sym("v1dot"), sym("v2dot"), sym("omegadot")};

  // Which parameters are inertial or friction ("dynamic") and which describe geometry or actuators.
  std::set<std::string> dynamic, geometry;
  collect_symbols(folded(spec.platform.mass.value), dynamic);
  collect_symbols(folded(spec.platform.inertia.value), dynamic);
  collect_symbols(folded(spec.platform.com_x.value), geometry);
  collect_symbols(folded(spec.platform.com_y.value), geometry);
  for (const auto& w : spec.wheels) {
    for (const Quantity* q : {&w.mass, &w.inertia_axial, &w.inertia_diametral, &w.friction.viscous, &w.friction.coulomb})
      collect_symbols(folded(q->value), dynamic);
    for (const Quantity* q : {&w.x, &w.y, &w.radius, &w.friction.eps, &w.actuator.torque_constant, &w.actuator.gear_ratio,
                              &w.actuator.resistance, &w.actuator.supply_voltage})
      collect_symbols(folded(q->value), geometry);
    for (const ex& d : {w.drive_x, w.drive_y, w.roller_x, w.roller_y, w.cos_gamma, w.sin_gamma})
      collect_symbols(folded(d), geometry);
  }
  // Body friction: linear in its four coefficients; the smoothing speeds and the point it acts at are geometry. That
  // point, the vehicle's centre of mass, depends on the masses unless it is at O for every mass (a symmetric
  // layout): the masses are then geometry too (read from p), since F r_c(m) is not linear in F and m jointly.
  const BodyFrictionSpec& bf = spec.platform.friction;
  const ex com_x = GiNaC::normal(GiNaC::expand(folded(v.com_x))), com_y = GiNaC::normal(GiNaC::expand(folded(v.com_y)));
  if (bf.present) {
    for (const Quantity* q : {&bf.coulomb, &bf.viscous, &bf.yaw_coulomb, &bf.yaw_viscous}) collect_symbols(folded(q->value), dynamic);
    for (const Quantity* q : {&bf.eps, &bf.eps_yaw}) collect_symbols(folded(q->value), geometry);
    collect_symbols(com_x, geometry);
    collect_symbols(com_y, geometry);
  }

  // r = S zdot - X0 - G tau_axle(u, B z).
  const matrix S = GiNaC::ex_to<matrix>(folded(eq.qv.S));
  const matrix X0 = GiNaC::ex_to<matrix>(folded(eq.qv.X0));
  const matrix G = GiNaC::ex_to<matrix>(folded(eq.qv.G));
  const matrix B = GiNaC::ex_to<matrix>(folded(eq.qv.B));
  std::vector<ex> tau;
  for (size_t i = 0; i < spec.wheels.size(); ++i) {
    const AxleTorqueLaw law = axle_torque_law(spec.wheels[i]);
    reg.inputs.push_back(sym(law.input_name));
    ex rate = 0;
    for (unsigned a = 0; a < 3; ++a) rate += B(static_cast<unsigned>(i), a) * z[a];
    tau.push_back(folded(axle_torque(law.gain, law.damping, law.coulomb, law.eps, reg.inputs.back(), rate)));
  }
  std::vector<ex> body(3, ex(0));
  if (bf.present)
    body = body_friction_forces({folded(bf.coulomb.value), folded(bf.viscous.value), folded(bf.yaw_coulomb.value),
                                 folded(bf.yaw_viscous.value), folded(bf.eps.value), folded(bf.eps_yaw.value), com_x, com_y},
                                z);
  std::vector<ex> r(3);
  for (unsigned a = 0; a < 3; ++a) {
    ex e = -X0(a, 0) - body[a];
    for (unsigned b = 0; b < 3; ++b) e += S(a, b) * reg.zdot[b];
    for (size_t i = 0; i < tau.size(); ++i) e -= G(a, static_cast<unsigned>(i)) * tau[i];
    r[a] = e;
  }

  // theta: dynamic, not geometry, present in r, and every dynamic quantity linear in them jointly. S, P (so
  // X0) are linear in the masses and inertias and tau in the friction coefficients, so r is then linear in theta.
  std::vector<ex> quantities = {folded(spec.platform.mass.value), folded(spec.platform.inertia.value)};
  for (const auto& w : spec.wheels)
    for (const Quantity* q : {&w.mass, &w.inertia_axial, &w.inertia_diametral, &w.friction.viscous, &w.friction.coulomb})
      quantities.push_back(folded(q->value));
  if (bf.present)
    for (const Quantity* q : {&bf.coulomb, &bf.viscous, &bf.yaw_coulomb, &bf.yaw_viscous}) quantities.push_back(folded(q->value));
  for (const auto& p : spec.parameters) {
    const ex s = sym(p.name);
    if (fold.count(s) || !dynamic.count(p.name) || geometry.count(p.name)) continue;
    if (std::any_of(r.begin(), r.end(), [&](const ex& e) { return e.has(s); })) reg.theta.push_back(s);
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t j = 0; j < reg.theta.size() && !changed; ++j) {
      const GiNaC::symbol& s = GiNaC::ex_to<GiNaC::symbol>(reg.theta[j]);
      if (std::any_of(quantities.begin(), quantities.end(), [&](const ex& q) { return has_any(GiNaC::expand(q.diff(s)), reg.theta); })) {
        reg.theta.erase(reg.theta.begin() + static_cast<long>(j));
        changed = true;
      }
    }
  }
  const unsigned nt = static_cast<unsigned>(reg.theta.size());
  reg.Y = matrix(3, nt);
  reg.bu = matrix(3, 1);
  GiNaC::exmap theta_zero;
  for (const auto& t : reg.theta) theta_zero[t] = 0;
  for (unsigned a = 0; a < 3; ++a) {
    for (unsigned j = 0; j < nt; ++j) reg.Y(a, j) = r[a].diff(GiNaC::ex_to<GiNaC::symbol>(reg.theta[j]));
    reg.bu(a, 0) = -r[a].subs(theta_zero);
  }

  // Base parameters. Y theta = S(theta) zdot - K(z, P(theta) z) + friction terms, and K sees only the first two
  // rows of P; so a combination c of columns vanishes for all signals iff it vanishes on the entries of S, the
  // first two rows of P, G diag(viscous) B and G(:, i) coulomb_i (tanh of different wheels' rates being
  // independent functions). W[:, j] = d(those entries)/d theta_j: small expressions in the geometry.
  // Dependency is found numerically at the spec's values, then the coefficients are solved and checked
  // symbolically (a column that is dependent only at these values stays a base column).
  const matrix P = GiNaC::ex_to<matrix>(folded(eq.qv.P));
  std::vector<ex> entries;
  for (unsigned a = 0; a < 3; ++a)
    for (unsigned b = a; b < 3; ++b) entries.push_back(S(a, b));
  for (unsigned a = 0; a < 2; ++a)
    for (unsigned b = 0; b < 3; ++b) entries.push_back(P(a, b));
  // The body friction's viscous part is linear in z like the axles' (one family of functions, summed); its Coulomb
  // parts are functions of their own: C^T C z / sqrt(|C z|^2 + eps^2) and omega / sqrt(omega^2 + eps_yaw^2).
  const matrix C = {{ex(1), ex(0), -com_y}, {ex(0), ex(1), com_x}};
  const matrix CtC = C.transpose().mul(C);
  for (unsigned a = 0; a < 3; ++a)
    for (unsigned b = 0; b < 3; ++b) {
      ex e = 0;
      for (size_t i = 0; i < spec.wheels.size(); ++i)
        e += G(a, static_cast<unsigned>(i)) * folded(spec.wheels[i].friction.viscous.value) * B(static_cast<unsigned>(i), b);
      if (bf.present) e += folded(bf.viscous.value) * CtC(a, b) + (a == 2 && b == 2 ? folded(bf.yaw_viscous.value) : ex(0));
      entries.push_back(e);
    }
  for (size_t i = 0; i < spec.wheels.size(); ++i)
    for (unsigned a = 0; a < 3; ++a) entries.push_back(G(a, static_cast<unsigned>(i)) * folded(spec.wheels[i].friction.coulomb.value));
  if (bf.present) {
    for (unsigned a = 0; a < 3; ++a)
      for (unsigned b = a; b < 3; ++b) entries.push_back(folded(bf.coulomb.value) * CtC(a, b));
    entries.push_back(folded(bf.yaw_coulomb.value));
  }
  const int nr = static_cast<int>(entries.size());
  std::vector<std::vector<ex>> W(static_cast<size_t>(nr), std::vector<ex>(nt));
  const GiNaC::exmap values = spec.parameter_values();
  Eigen::MatrixXd Wn = Eigen::MatrixXd::Zero(nr, nt);
  for (int i = 0; i < nr; ++i)
    for (unsigned j = 0; j < nt; ++j) {
      W[static_cast<size_t>(i)][j] = GiNaC::expand(entries[static_cast<size_t>(i)].diff(GiNaC::ex_to<GiNaC::symbol>(reg.theta[j])));
      Wn(i, j) = evaluate(W[static_cast<size_t>(i)][j], values);
    }
  auto Wsym = [&](int i, unsigned j) { return W[static_cast<size_t>(i)][j]; };

  std::vector<int> piv;                    // accepted columns
  std::vector<std::vector<ex>> dep_coef;   // per accepted column: coefficients of dependent columns
  std::vector<std::pair<unsigned, std::vector<ex>>> dependents;  // column j = sum_k coef_k * column piv[k]
  for (unsigned j = 0; j < nt; ++j) {
    bool dependent = false;
    if (!piv.empty()) {
      Eigen::MatrixXd P(nr, static_cast<long>(piv.size()));
      for (size_t k = 0; k < piv.size(); ++k) P.col(static_cast<long>(k)) = Wn.col(piv[k]);
      const Eigen::VectorXd coef = P.colPivHouseholderQr().solve(Wn.col(j));
      const double res = (P * coef - Wn.col(j)).norm();
      if (res <= 1e-9 * std::max(1e-300, Wn.col(j).norm())) {
        // Solve symbolically for the accepted columns with a non-zero numeric coefficient, on as many rows where
        // those columns are independent, then check every row.
        std::vector<unsigned> act;  // positions in piv
        for (unsigned q = 0; q < piv.size(); ++q)
          if (std::abs(coef(q)) > 1e-10 * coef.cwiseAbs().maxCoeff()) act.push_back(q);
        const unsigned k = static_cast<unsigned>(act.size());
        std::vector<int> rows;
        Eigen::MatrixXd R(0, k);
        for (int i = 0; i < nr && rows.size() < k; ++i) {
          Eigen::MatrixXd R2(R.rows() + 1, k);
          R2.topRows(R.rows()) = R;
          for (unsigned q = 0; q < k; ++q) R2(R.rows(), q) = P(i, act[q]);
          Eigen::FullPivLU<Eigen::MatrixXd> lu(R2);
          lu.setThreshold(1e-10);
          if (lu.rank() == R2.rows()) R = R2, rows.push_back(i);
        }
        matrix A(k, k), b(k, 1), vars(k, 1);
        size_t size = 0;  // symbolic elimination with large trigonometric entries is slow: bounded
        if (rows.size() == k)
          for (unsigned q = 0; q < k; ++q) {
            for (unsigned t = 0; t < k; ++t) A(q, t) = Wsym(rows[q], static_cast<unsigned>(piv[act[t]])), size += node_count(A(q, t));
            b(q, 0) = Wsym(rows[q], j);
            size += node_count(b(q, 0));
            vars(q, 0) = GiNaC::symbol("omnigen_k" + std::to_string(q));
          }
        if (k > 0 && rows.size() == k && size <= 2000) try {
          const matrix sol = A.solve(vars, b);
          std::vector<ex> c(piv.size(), ex(0));
          for (unsigned q = 0; q < k; ++q) c[act[q]] = GiNaC::normal(sol(q, 0));
          bool ok = true;
          for (int i = 0; i < nr && ok; ++i) {
            ex s = -Wsym(i, j);
            for (unsigned q = 0; q < piv.size(); ++q)
              if (!c[q].is_zero()) s += c[q] * Wsym(i, static_cast<unsigned>(piv[q]));
            ok = GiNaC::normal(s).is_zero();
          }
          if (ok) {
            dependent = true;
            dependents.emplace_back(j, c);
          }
        } catch (const std::exception&) {
        }
      }
    }
    if (!dependent) piv.push_back(static_cast<int>(j));
  }
  reg.base_columns = piv;
  for (size_t k = 0; k < piv.size(); ++k) {
    ex b = reg.theta[static_cast<size_t>(piv[k])];
    // A dependent column only involves the columns accepted before it.
    for (const auto& [j, c] : dependents)
      if (k < c.size()) b += c[k] * reg.theta[j];
    reg.base.push_back(b);
    // Formula: the base column's own parameter first, then the others in theta order.
    std::string f = canonical_string(reg.theta[static_cast<size_t>(piv[k])]);
    for (const auto& [j, c] : dependents) {
      if (k >= c.size() || c[k].is_zero()) continue;
      // normal() fixes the signs of numerator and denominator by GiNaC's run-dependent term order ((a - b)^-1 (c - d)
      // in one run, -(b - a)^-1 (c - d) in the next): the denominator's sign is chosen here, by its text.
      const ex nd = GiNaC::numer_denom(GiNaC::normal(c[k]));
      ex num = GiNaC::expand(nd.op(0)), den = GiNaC::expand(nd.op(1));
      // A symbolic denominator: the one whose text does not start with a minus sign (-3*L^2 becomes 3*L^2), else by text.
      const std::string den_text = canonical_string(den), minus_text = canonical_string(GiNaC::expand(-den));
      const bool flip = GiNaC::is_a<GiNaC::numeric>(den) ? GiNaC::ex_to<GiNaC::numeric>(den).is_negative()  // a number: positive
                        : (den_text[0] == '-') != (minus_text[0] == '-') ? den_text[0] == '-'
                                                                         : minus_text < den_text;
      if (flip) num = GiNaC::expand(-num), den = GiNaC::expand(-den);
      const ex cj = den == 1 ? num : num / den;
      const std::string name = canonical_string(reg.theta[j]);
      if (cj == 1) f += " + " + name;
      else if (cj == -1) f += " - " + name;
      else {
        // A product or power in the denominator is parenthesised: r^2/(3*L^2), not r^2/3*L^2.
        const std::string ds = canonical_string(den);
        const bool atom = GiNaC::is_a<GiNaC::numeric>(den) || GiNaC::is_a<GiNaC::symbol>(den) || ds.front() == '(';
        const std::string cs = den == 1 ? canonical_string(num) : canonical_string(num) + "/" + (atom ? ds : "(" + ds + ")");
        f += cs[0] == '-' ? " - " + cs.substr(1) + "*" + name : " + " + cs + "*" + name;
      }
    }
    reg.base_formulas.push_back(f);
  }
  return reg;
}

}  // namespace omnigen
