#include "analysis/certificate.hpp"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "symbolic/symbols.hpp"

namespace omnigen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// Rank decisions on numbers computed from the spec: 1e-9 relative to the largest singular value.
int numeric_rank(const Eigen::MatrixXd& M) {
  if (M.size() == 0) return 0;
  const Eigen::VectorXd s = M.jacobiSvd().singularValues();
  int r = 0;
  for (int i = 0; i < s.size(); ++i)
    if (s(i) > 1e-9 * std::max(1.0, s(0))) ++r;
  return r;
}

std::string str(const ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

std::string num(double v) {
  if (v == 0) v = 0;  // no "-0"
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// A number as the text gives it (10 significant digits, no -0): the JSON holds the double nearest to that text.
double rounded(double v) { return std::strtod(num(v).c_str(), nullptr); }

// Lie closure of the constraint distribution on q = (x, y, phi, angle_1..angle_n): its fields depend on phi only.
std::pair<int, int> distribution_ranks(const PlaneEquations& eq, const GiNaC::exmap& values) {
  const Vehicle& v = eq.vehicle;
  const size_t n = v.wheels.size(), dim = 3 + n;
  const ex phi = v.phi;
  const GiNaC::symbol& ph = GiNaC::ex_to<GiNaC::symbol>(phi);
  using Field = std::vector<ex>;
  std::vector<Field> fields;
  for (unsigned k = 0; k < 3; ++k) {
    const ex e0 = k == 0, e1 = k == 1;
    Field X(dim);
    X[0] = GiNaC::cos(phi) * e0 - GiNaC::sin(phi) * e1;
    X[1] = GiNaC::sin(phi) * e0 + GiNaC::cos(phi) * e1;
    X[2] = k == 2 ? 1 : 0;
    for (size_t i = 0; i < n; ++i) X[3 + i] = GiNaC::evalf(eq.qv.B(static_cast<unsigned>(i), k).subs(values));
    fields.push_back(X);
  }
  auto bracket = [&](const Field& X, const Field& Y) {
    Field Z(dim);
    for (size_t i = 0; i < dim; ++i) Z[i] = GiNaC::expand(Y[i].diff(ph) * X[2] - X[i].diff(ph) * Y[2]);
    return Z;
  };
  auto rank_at = [&](const std::vector<Field>& fs) {
    Eigen::MatrixXd M(static_cast<Eigen::Index>(fs.size()), static_cast<Eigen::Index>(dim));
    const GiNaC::exmap at = {{phi, GiNaC::numeric(7, 10)}};
    for (size_t r = 0; r < fs.size(); ++r)
      for (size_t i = 0; i < dim; ++i)
        M(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(i)) = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(fs[r][i].subs(at))).to_double();
    return numeric_rank(M);
  };
  const int base = rank_at(fields);
  std::vector<Field> all = fields, last = fields;
  int rank = base;
  for (int level = 0; level < 3; ++level) {
    std::vector<Field> next;
    for (const auto& X : fields)
      for (const auto& Y : last) next.push_back(bracket(X, Y));
    all.insert(all.end(), next.begin(), next.end());
    const int r = rank_at(all);
    if (r == rank) break;
    rank = r;
    last = next;
  }
  return {base, rank};
}

// Rank of the control fields X_i = (G e_i, 0) and their brackets Y_i = [X_0, X_i] with the drift, in the phase
// space (v1, v2, omega, x, y, phi), at a generic state (Borisov Sec. 4.1).
int control_rank(const PlaneEquations& eq, const GiNaC::exmap& values) {
  const Vehicle& v = eq.vehicle;
  const std::vector<ex> z = {v.v1, v.v2, v.omega, v.x, v.y, v.phi};
  std::vector<ex> X0(6);
  for (unsigned a = 0; a < 3; ++a) X0[a] = eq.qv.X0(a, 0).subs(values);
  for (unsigned a = 0; a < 3; ++a) X0[3 + a] = eq.kinematics[a];
  const GiNaC::exmap at = {{v.v1, GiNaC::numeric(3, 10)}, {v.v2, GiNaC::numeric(-1, 5)}, {v.omega, GiNaC::numeric(1, 2)},
                           {v.x, 0}, {v.y, 0}, {v.phi, GiNaC::numeric(2, 5)}};
  const size_t n = v.wheels.size();
  Eigen::MatrixXd M(static_cast<Eigen::Index>(2 * n), 6);
  for (size_t i = 0; i < n; ++i) {
    Eigen::VectorXd Xi = Eigen::VectorXd::Zero(6), Yi(6);
    for (unsigned a = 0; a < 3; ++a) Xi(a) = evaluate(eq.qv.G(a, static_cast<unsigned>(i)), values);
    // [X0, Xi] = DXi X0 - DX0 Xi = -DX0 Xi (Xi is constant).
    for (unsigned r = 0; r < 6; ++r) {
      double s = 0;
      for (unsigned c = 0; c < 3; ++c)
        s += GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(X0[r].diff(GiNaC::ex_to<GiNaC::symbol>(z[c])).subs(at))).to_double() * Xi(c);
      Yi(r) = -s;
    }
    M.row(static_cast<Eigen::Index>(i)) = Xi;
    M.row(static_cast<Eigen::Index>(n + i)) = Yi;
  }
  return numeric_rank(M);
}

// Parameters that enter trigonometric functions (drive or roller angles) are replaced by their values (floats)
// for the symbolic formulas: with them symbolic, the rational simplification of the Chaplygin maps grows without
// bound, and formulas in cos(beta_i) are not what a reader wants anyway.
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

}  // namespace

FreeMotion analyse_free_motion(const Spec& spec, const PlaneEquations& eq) {
  const GiNaC::exmap values = spec.parameter_values();
  FreeMotion f;
  Eigen::Matrix3d S;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) S(i, j) = evaluate(eq.qv.S(i, j), values);
  const double m = evaluate(eq.vehicle.mass, values);
  const Eigen::Vector2d rc(evaluate(eq.vehicle.com_x, values), evaluate(eq.vehicle.com_y, values));
  const Eigen::Matrix2d J = (Eigen::Matrix2d() << 0, -1, 1, 0).finished();
  const Eigen::Matrix2d Gamma = S.topLeftCorner<2, 2>() - m * Eigen::Matrix2d::Identity();
  const Eigen::Vector2d coupling = S.topRightCorner<2, 1>() / m;  // J r_c + R
  // Origin O' = O + d with J r_c' + R' = 0: R' = R - Gamma J d / m, so (E + Gamma/m) J d = J r_c + R.
  const Eigen::Vector2d Jd = (Eigen::Matrix2d::Identity() + Gamma / m).ldlt().solve(coupling);
  const Eigen::Vector2d d = -J * Jd;
  // Axes: eigenvectors of Gamma; for an isotropic Gamma any axes do, and we put the centre of mass on e2'.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Gamma);
  Eigen::Matrix2d Q = es.eigenvectors();
  Eigen::Vector2d g = es.eigenvalues();
  const Eigen::Vector2d rcd = rc - d;
  const double scale = std::max({1.0, std::abs(g(0)), std::abs(g(1))});
  if (std::abs(g(1) - g(0)) <= 1e-9 * scale && rcd.norm() > 1e-12) {
    const Eigen::Vector2d e2 = rcd.normalized();
    Q.col(1) = e2;
    Q.col(0) = -J * e2;
  }
  if (Q.determinant() < 0) Q.col(0) = -Q.col(0);
  Eigen::Vector2d xi = Q.transpose() * rcd;
  const double tiny = 1e-12 * std::max(1.0, rcd.norm());
  // Only xi1 = 0 is case 2; with xi2 = 0 instead, turn the axes by 90 degrees so that the centre lies on e2'.
  if (std::abs(xi(1)) <= tiny && std::abs(xi(0)) > tiny) {
    Q = (Eigen::Matrix2d() << Q.col(1), -Q.col(0)).finished();
    std::swap(g(0), g(1));
    xi = Q.transpose() * rcd;
  }
  if (std::abs(xi(0)) <= tiny) xi(0) = 0;
  if (std::abs(xi(1)) <= tiny) xi(1) = 0;
  // z' = T z with v' = Q^T (v + omega J d), omega' = omega; the energy is invariant: S' = T^-T S T^-1.
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  T.topLeftCorner<2, 2>() = Q.transpose();
  T.topRightCorner<2, 1>() = Q.transpose() * (J * d);
  const Eigen::Matrix3d Ti = T.inverse();
  const Eigen::Matrix3d Sp = Ti.transpose() * S * Ti;
  f.m = m;
  f.gamma1 = g(0);
  f.gamma2 = g(1);
  f.axis_angle = std::atan2(Q(1, 0), Q(0, 0));
  f.origin_x = d(0);
  f.origin_y = d(1);
  f.xi1 = xi(0);
  f.xi2 = xi(1);
  f.Ihat = Sp(2, 2);
  const double G1 = g(0) + m, G2 = g(1) + m;
  f.kase = (xi(0) != 0 && xi(1) != 0) ? 1 : (xi(1) != 0 ? 2 : 3);
  if (f.kase == 1) {
    f.a1 = G1 * xi(1) / (m * xi(0));
    f.a2 = G2 * xi(0) / (m * xi(1));
    f.b = f.Ihat / (m * xi(0) * xi(1));
    f.omega0 = std::sqrt((f.a1 + f.a2 + f.b) / (f.a1 * f.a2 * f.b));
    f.sigma1 = "h = f^2 / (2 (a1 + a2 + b))";
    f.sigma2 = "h = f^2 / (2 (a1 + a2))";
  } else {
    f.a1 = G1 / m;
    f.a2 = G2 / m;
    f.b = f.kase == 2 ? f.Ihat / (m * xi(1) * xi(1)) : 0;
    if (f.kase == 2) f.omega0 = std::sqrt((f.a1 + f.b) / (f.a1 * f.a2 * f.b));
    f.sigma1 = f.kase == 2 ? "h = f^2 / (2 (a1 + b))" : "none (F = omega)";
    f.sigma2 = f.kase == 2 ? "h = f^2 / (2 a1)" : "none";
  }
  // F = I' omega' + (Gamma1 + m) xi2 v1' - (Gamma2 + m) xi1 v2', pulled back to the original z.
  const Eigen::RowVector3d fp(G1 * xi(1), -G2 * xi(0), f.Ihat);
  const Eigen::RowVector3d fz = fp * T;
  for (int i = 0; i < 3; ++i) {
    f.linear[i] = fz(i);
    for (int j = 0; j < 3; ++j) f.energy[i][j] = S(i, j);
  }
  return f;
}

Certificate make_certificate(const Spec& spec, const PlaneEquations& eq, const std::vector<std::string>& independent) {
  const Vehicle& v = eq.vehicle;
  const GiNaC::exmap values = spec.parameter_values();
  Certificate c;
  c.name = spec.name;
  c.wheels = static_cast<int>(v.wheels.size());
  c.configuration_dim = 3 + c.wheels;
  const std::vector<ex> z = {v.v1, v.v2, v.omega};
  Eigen::MatrixXd A(c.wheels, c.configuration_dim);
  for (int i = 0; i < c.wheels; ++i) {
    ex row = 0;
    for (unsigned k = 0; k < 3; ++k) {
      row += GiNaC::normal(eq.qv.B(static_cast<unsigned>(i), k)) * z[k];
      A(i, k) = -evaluate(eq.qv.B(static_cast<unsigned>(i), k), values);
    }
    for (int j = 0; j < c.wheels; ++j) A(i, 3 + j) = i == j;
    c.constraint_rows.push_back("rate_" + v.wheels[static_cast<size_t>(i)].name + " = " + str(row));
  }
  c.constraint_rank = numeric_rank(A);
  std::vector<WheelGeometry> geo;
  for (const auto& w : v.wheels)
    geo.push_back({w.name, evaluate(w.x, values), evaluate(w.y, values), evaluate(w.roller_x, values), evaluate(w.roller_y, values)});
  c.control = analyse_controllability(geo);
  c.controllable = c.control.rank_G == 3;
  const auto [base, closure] = distribution_ranks(eq, values);
  c.distribution_rank = base;
  c.closure_rank = closure;
  c.reachable_dim = closure;
  c.control_fields_rank = control_rank(eq, values);
  if (c.controllable) {
    const Spec folded = fold_angle_parameters(spec);
    const PlaneEquations feq = &folded == &spec ? eq : derive_plane(folded);
    const ChaplyginEquations ch = derive_chaplygin(folded, feq, independent);
    for (size_t k : ch.independent) c.independent.push_back(v.wheels[k].name);
    for (size_t i = 0; i < ch.integrable.size(); ++i)
      c.integrable.push_back(str(ch.integrable[i].first) + " = " + str(ch.integrable[i].second) + " + C" + std::to_string(i + 1));
    ex xd = 0, yd = 0;
    for (size_t k = 0; k < ch.qdot.size(); ++k) xd += ch.a[k] * ch.qdot[k], yd += ch.b[k] * ch.qdot[k];
    c.nonholonomic = {"xdot = " + str(GiNaC::collect_common_factors(xd)), "ydot = " + str(GiNaC::collect_common_factors(yd))};
    const size_t m = ch.qdot.size();
    for (size_t i = 0; i < m; ++i)
      for (size_t j = i + 1; j < m; ++j) {
        const std::string ij = std::to_string(i + 1) + std::to_string(j + 1);
        const ex a = GiNaC::collect_common_factors(GiNaC::normal(ch.alpha(static_cast<unsigned>(i), static_cast<unsigned>(j))));
        const ex b = GiNaC::collect_common_factors(GiNaC::normal(ch.beta(static_cast<unsigned>(i), static_cast<unsigned>(j))));
        if (!a.is_zero()) c.brackets.push_back("alpha_" + ij + " = " + str(a));
        if (!b.is_zero()) c.brackets.push_back("beta_" + ij + " = " + str(b));
      }
  }
  c.free = analyse_free_motion(spec, eq);
  c.energy_formula = str(GiNaC::collect(GiNaC::expand(eq.qv.energy), GiNaC::lst{v.v1, v.v2, v.omega}));
  return c;
}

std::string certificate_text(const Certificate& c) {
  std::ostringstream o;
  o << "certificate for " << c.name << " (" << c.wheels << " wheels)\n";
  o << "configuration q = (x, y, phi, angle_1..angle_" << c.wheels << "): dimension " << c.configuration_dim << "\n";
  o << "rolling constraints (rank " << c.constraint_rank << "):\n";
  for (const auto& r : c.constraint_rows) o << "  " << r << "\n";
  o << "constraint distribution: rank " << c.distribution_rank << "; Lie closure: rank " << c.closure_rank
    << " (reachable configurations: a " << c.reachable_dim << "-dimensional manifold)\n";
  if (!c.independent.empty()) {
    o << "independent coordinates:";
    for (const auto& w : c.independent) o << " angle_" << w;
    o << "\n";
  }
  o << "integrable (holonomic) combinations: " << c.integrable.size() << "\n";
  for (const auto& r : c.integrable) o << "  " << r << "\n";
  o << "nonholonomic constraints: " << c.nonholonomic.size() << "\n";
  for (const auto& r : c.nonholonomic) o << "  " << r << "\n";
  o << "nonzero bracket coefficients (Zeidis Eq. 19):\n";
  for (const auto& r : c.brackets) o << "  " << r << "\n";
  o << "controllability: rank G = " << c.control.rank_G << (c.controllable ? " (controllable, Borisov Prop. 1)" : " (NOT controllable)") << "\n";
  if (!c.controllable) o << "  " << c.control.explanation() << "\n";
  for (const auto& [a, b] : c.control.acting_as_one) o << "  wheels " << a << " and " << b << " act as one\n";
  o << "  control fields with their drift brackets: rank " << c.control_fields_rank << " of 6\n";
  const FreeMotion& f = c.free;
  o << "free motion (Borisov Sec. 3):\n";
  o << "  Gamma eigenvalues " << num(f.gamma1) << ", " << num(f.gamma2) << "; special axes at " << num(f.axis_angle)
    << " rad, origin O' = (" << num(f.origin_x) << ", " << num(f.origin_y) << ")\n";
  o << "  xi = (" << num(f.xi1) << ", " << num(f.xi2) << "): case " << f.kase << "; a1 = " << num(f.a1) << ", a2 = " << num(f.a2)
    << ", b = " << num(f.b) << ", omega0 = " << (f.kase == 3 ? std::string("F (the constant yaw rate)") : num(f.omega0)) << "\n";
  o << "  energy E = z^T S z / 2 with S = [[" << num(f.energy[0][0]) << ", " << num(f.energy[0][1]) << ", " << num(f.energy[0][2])
    << "], [" << num(f.energy[1][0]) << ", " << num(f.energy[1][1]) << ", " << num(f.energy[1][2]) << "], [" << num(f.energy[2][0])
    << ", " << num(f.energy[2][1]) << ", " << num(f.energy[2][2]) << "]]\n";
  o << "  E = " << c.energy_formula << "\n";
  o << "  linear integral F = " << num(f.linear[0]) << " v1 + " << num(f.linear[1]) << " v2 + " << num(f.linear[2]) << " omega\n";
  o << "  bifurcation curves: sigma1: " << f.sigma1 << "; sigma2: " << f.sigma2 << "\n";
  return o.str();
}

std::string certificate_json(const Certificate& c) {
  using Json = nlohmann::ordered_json;  // escapes every string; bytes that are not UTF-8 become U+FFFD
  auto formulas = [](const std::vector<std::string>& v) {
    Json a = Json::array();
    for (const auto& f : v) a.push_back({{"formula", f}});
    return a;
  };
  const FreeMotion& f = c.free;
  std::vector<std::string> pairs;
  for (const auto& [a, b] : c.control.acting_as_one) pairs.push_back(a + "+" + b);
  Json j;
  j["model"] = c.name;
  j["wheels"] = c.wheels;
  j["configuration_dim"] = c.configuration_dim;
  j["constraint_rank"] = c.constraint_rank;
  j["constraints"] = formulas(c.constraint_rows);
  j["distribution_rank"] = c.distribution_rank;
  j["closure_rank"] = c.closure_rank;
  j["reachable_dim"] = c.reachable_dim;
  j["independent"] = c.independent;
  j["integrable"] = formulas(c.integrable);
  j["nonholonomic"] = c.nonholonomic.size();
  j["nonholonomic_constraints"] = formulas(c.nonholonomic);
  j["brackets"] = formulas(c.brackets);
  j["controllable"] = c.controllable;
  j["rank_G"] = c.control.rank_G;
  j["acting_as_one"] = pairs;
  j["control_fields_rank"] = c.control_fields_rank;
  j["free_motion"] = {{"case", f.kase},
                      {"a1", rounded(f.a1)},
                      {"a2", rounded(f.a2)},
                      {"b", rounded(f.b)},
                      {"omega0", rounded(f.omega0)},
                      {"xi", {rounded(f.xi1), rounded(f.xi2)}},
                      {"gamma", {rounded(f.gamma1), rounded(f.gamma2)}},
                      {"axis_angle", rounded(f.axis_angle)},
                      {"origin", {rounded(f.origin_x), rounded(f.origin_y)}},
                      {"linear_integral", {rounded(f.linear[0]), rounded(f.linear[1]), rounded(f.linear[2])}},
                      {"energy_formula", c.energy_formula},
                      {"sigma1", f.sigma1},
                      {"sigma2", f.sigma2}};
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace omnigen
