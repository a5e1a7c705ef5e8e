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

std::string num(double v) { return certificate_number(v); }

// A number as the text gives it (10 significant digits, no -0): the JSON holds the double nearest to that text.
double rounded(double v) { return std::strtod(num(v).c_str(), nullptr); }

double ratio(const RankInfo& r) { return r.sigma_max > 0 ? r.sigma_min / r.sigma_max : 0; }

// Lie closure of the constraint distribution on q = (x, y, phi, angle_1..angle_n). A field of the distribution
// and every bracket has the form X = (R(phi) u, c, w) with constant u (2), c (the phi component) and w (angles):
// the distribution is X_k = (R e_k, [k = 2], B e_k), and since dR/dphi = R J,
//     [X, Y] = (dY/dphi) c_X - (dX/dphi) c_Y = (R J (c_X u_Y - c_Y u_X), 0, 0).
// The rank is evaluated at several headings (irrational multiples of pi apart, none a multiple of pi/4), the
// largest taken; R(phi) is orthogonal, so a smaller rank at one heading would be rounding, not geometry.
struct Field {
  Eigen::Vector2d u;
  double c;
  Eigen::VectorXd w;
};

constexpr double kHeadings[] = {0.7, 2.3, 4.4};

struct ClosureRanks {
  RankInfo base, closure;
};

ClosureRanks distribution_ranks(const Eigen::MatrixXd& B) {
  const Eigen::Index n = B.rows(), dim = 3 + n;
  std::vector<Field> fields;
  for (int k = 0; k < 3; ++k) fields.push_back({Eigen::Vector2d(k == 0, k == 1), k == 2 ? 1.0 : 0.0, B.col(k)});
  const Eigen::Matrix2d J = (Eigen::Matrix2d() << 0, -1, 1, 0).finished();
  auto bracket = [&](const Field& X, const Field& Y) {
    return Field{J * (X.c * Y.u - Y.c * X.u), 0.0, Eigen::VectorXd::Zero(n)};
  };
  auto rank_at = [&](const std::vector<Field>& fs) {
    RankInfo best;
    for (double phi : kHeadings) {
      const Eigen::Matrix2d R = (Eigen::Matrix2d() << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi)).finished();
      Eigen::MatrixXd M(static_cast<Eigen::Index>(fs.size()), dim);
      for (size_t r = 0; r < fs.size(); ++r) {
        const auto i = static_cast<Eigen::Index>(r);
        M.row(i).head<2>() = (R * fs[r].u).transpose();
        M(i, 2) = fs[r].c;
        M.row(i).tail(n) = fs[r].w.transpose();
      }
      const RankInfo info = rank_info(M);
      if (info.rank > best.rank || best.sigma_max == 0) best = info;
    }
    return best;
  };
  ClosureRanks out;
  out.base = out.closure = rank_at(fields);
  std::vector<Field> all = fields, last = fields;
  for (int level = 0; level < 3; ++level) {
    std::vector<Field> next;
    for (const auto& X : fields)
      for (const auto& Y : last) next.push_back(bracket(X, Y));
    all.insert(all.end(), next.begin(), next.end());
    const RankInfo r = rank_at(all);
    if (r.rank == out.closure.rank) break;
    out.closure = r;
    last = next;
  }
  return out;
}

// Rank of the control fields X_i = (G e_i, 0) and their brackets Y_i = [X_0, X_i] with the drift, in the phase
// space (v1, v2, omega, x, y, phi), at a generic state (Borisov Sec. 4.1).
RankInfo control_rank(const PlaneEquations& eq, const GiNaC::exmap& values) {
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
  return rank_info(M);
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

namespace {

// The weakest body motion (v1, v2, omega) in plain words: a translation, or a rotation about a point.
// `size`: the layout's extent; a rotation about a point 1000 sizes away is, for the vehicle, a translation.
std::string motion_words(const Eigen::VectorXd& z, double size) { return describe_body_motion({z(0), z(1), z(2)}, size); }

}  // namespace

Certificate make_certificate(const Spec& spec, const PlaneEquations& eq, const std::vector<std::string>& independent,
                             FormulaMode formulas) {
  const Vehicle& v = eq.vehicle;
  const GiNaC::exmap values = spec.parameter_values();
  Certificate c;
  c.name = spec.name;
  c.wheels = static_cast<int>(v.wheels.size());
  c.configuration_dim = 3 + c.wheels;
  Eigen::MatrixXd B(c.wheels, 3), A(c.wheels, c.configuration_dim);
  for (int i = 0; i < c.wheels; ++i) {
    for (unsigned k = 0; k < 3; ++k) {
      B(i, k) = evaluate(eq.qv.B(static_cast<unsigned>(i), k), values);
      A(i, k) = -B(i, k);
    }
    for (int j = 0; j < c.wheels; ++j) A(i, 3 + j) = i == j;
  }
  c.constraint_info = rank_info(A);
  c.constraint_rank = c.constraint_info.rank;
  std::vector<WheelGeometry> geo;
  for (const auto& w : v.wheels)
    geo.push_back({w.name, evaluate(w.x, values), evaluate(w.y, values), evaluate(w.roller_x, values), evaluate(w.roller_y, values)});
  c.control = analyse_controllability(geo);
  double size = 1e-3;
  for (const auto& g : geo) size = std::max(size, std::hypot(g.x, g.y));
  c.controllable = c.control.rank_G == 3;
  const ClosureRanks closure = distribution_ranks(B);
  c.distribution_info = closure.base;
  c.closure_info = closure.closure;
  c.closure_headings = static_cast<int>(std::size(kHeadings));
  c.distribution_rank = c.distribution_info.rank;
  c.closure_rank = c.reachable_dim = c.closure_info.rank;
  c.control_fields_info = control_rank(eq, values);
  c.control_fields_rank = c.control_fields_info.rank;

  if (c.control.G.nearly_degenerate())
    c.warnings.push_back("nearly degenerate: rank G = " + std::to_string(c.control.rank_G) + " only by " + sigma_words(c.control.G) +
                         "; the wheels barely drive the " + motion_words(c.control.G.weakest, size) +
                         " (a change of the layout's numbers in the 7th digit can make it uncontrollable)");
  const std::pair<const char*, const RankInfo*> others[] = {{"the rolling constraints", &c.constraint_info},
                                                            {"the constraint distribution", &c.distribution_info},
                                                            {"the Lie closure", &c.closure_info},
                                                            {"the control fields", &c.control_fields_info}};
  for (const auto& [what, r] : others)
    if (r->nearly_degenerate())
      c.warnings.push_back(std::string("nearly degenerate: the rank ") + std::to_string(r->rank) + " of " + what + " holds only by " + sigma_words(*r));

  c.detail = certificate_formulas(spec, eq, independent, c.controllable, formulas);
  c.formulas = c.detail.mode;
  c.formulas_reason = c.detail.reason;
  c.constraint_rows = c.detail.constraint_rows;
  for (size_t k : c.detail.independent) c.independent.push_back(v.wheels[k].name);
  c.integrable = c.detail.integrable;
  c.nonholonomic = c.detail.nonholonomic;
  c.brackets = c.detail.brackets;
  c.energy_formula = c.detail.energy;
  c.free = analyse_free_motion(spec, eq);
  return c;
}

std::string certificate_text(const Certificate& c) {
  std::ostringstream o;
  o << "certificate for " << c.name << " (" << c.wheels << " wheels)\n";
  o << "configuration q = (x, y, phi, angle_1..angle_" << c.wheels << "): dimension " << c.configuration_dim << "\n";
  o << "formulas: " << c.formulas << " (" << (c.formulas == "symbolic" ? "exact, in the named parameters" : "every parameter and number at its value")
    << "; " << c.formulas_reason << ")\n";
  for (const auto& w : c.warnings) o << "warning: " << w << "\n";
  o << "rolling constraints (rank " << c.constraint_rank << "):\n";
  for (const auto& r : c.constraint_rows) o << "  " << r << "\n";
  o << "constraint distribution: rank " << c.distribution_rank << "; Lie closure: rank " << c.closure_rank
    << " (reachable configurations: a " << c.reachable_dim << "-dimensional manifold; largest rank at " << c.closure_headings << " headings)\n";
  o << "  singular values: rank G sigma_min/sigma_max = " << num(ratio(c.control.G)) << ", Lie closure " << num(ratio(c.closure_info))
    << ", control fields " << num(ratio(c.control_fields_info)) << "\n";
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
  j["formulas"] = c.formulas;
  j["formulas_reason"] = c.formulas_reason;
  j["ranks"] = {{"constraint", rank_json(c.constraint_info)}, {"distribution", rank_json(c.distribution_info)},
                {"closure", rank_json(c.closure_info)}, {"G", rank_json(c.control.G)},
                {"control_fields", rank_json(c.control_fields_info)}};
  j["closure_headings"] = c.closure_headings;
  j["warnings"] = c.warnings;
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
