#include "analysis/sphere_certificate.hpp"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "symbolic/ordered_text.hpp"
#include "symbolic/polynomial.hpp"
#include "symbolic/symbols.hpp"

namespace omnigen {

using GiNaC::ex;

namespace {

double value(const ex& e, const GiNaC::exmap& at) { return evaluate(e, at); }

Eigen::MatrixXd numeric(const GiNaC::matrix& M, const GiNaC::exmap& at) {
  Eigen::MatrixXd A(M.rows(), M.cols());
  for (unsigned i = 0; i < M.rows(); ++i)
    for (unsigned j = 0; j < M.cols(); ++j) A(i, j) = evaluate(M(i, j), at);
  return A;
}

// The rolling constraints on q = (R, angle_1..angle_n), R in SO(3): the distribution is spanned by
// X_k = (L_k, (B e_k) d/dangle), L_k the left-invariant field of the body rotation e_k. The angle parts have
// constant coefficients and L_k does not depend on the angles, so [X_j, X_k] = [L_j, L_k] = -L_(e_j x e_k): the
// brackets add the three pure rotations (no wheel turning), and those close (so(3)). The closure is therefore
// spanned by the columns of [[I, I], [B, 0]]: rank 3 + rank B, whatever the layout; the integrable combinations
// are the left null vectors k of B (k^T B = 0, so sum_i k_i angle_i is constant).
void constraint_analysis(SphereCertificate& c, const SphereEquations& eq, const GiNaC::exmap& at) {
  const Eigen::MatrixXd B = numeric(eq.qv.B, at), G = numeric(eq.qv.G, at);
  const Eigen::Index n = B.rows();
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(3 + n, 3), C = Eigen::MatrixXd::Zero(3 + n, 6);
  D.topRows(3).setIdentity();
  D.bottomRows(n) = B;
  C.leftCols(3) = D;
  C.block(0, 3, 3, 3).setIdentity();
  c.distribution = rank_info(D);
  c.closure = rank_info(C);
  c.control = rank_info(G);
  c.configuration_dim = static_cast<int>(3 + n);
  c.integrable = c.configuration_dim - c.closure.rank;
  c.nonholonomic = static_cast<int>(n) - c.integrable;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B.transpose(), Eigen::ComputeFullV);
  const int rank_B = c.closure.rank - 3;
  for (Eigen::Index k = rank_B; k < n; ++k) {
    Eigen::VectorXd v = svd.matrixV().col(k);
    Eigen::Index big = 0;
    v.cwiseAbs().maxCoeff(&big);
    if (v(big) < 0) v = -v;  // a sign that does not depend on the SVD's
    c.relations.emplace_back(v.data(), v.data() + v.size());
  }
}

Mat3 to_array(const Eigen::Matrix3d& A) {
  Mat3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[static_cast<size_t>(i)][static_cast<size_t>(j)] = A(i, j);
  return m;
}

std::string num(double v) { return certificate_number(v); }

std::string rank_text(const RankInfo& r) { return "rank " + std::to_string(r.rank) + " (" + sigma_words(r) + ")"; }

std::string mat(const Mat3& m) {
  std::string s = "[";
  for (size_t i = 0; i < 3; ++i) {
    s += i ? ", [" : "[";
    for (size_t j = 0; j < 3; ++j) s.append(j ? ", " : "").append(num(m[i][j]));
    s += "]";
  }
  return s + "]";
}

std::string vec3(const std::array<double, 3>& v) {
  std::string s = "[";
  s.append(num(v[0])).append(", ").append(num(v[1])).append(", ").append(num(v[2])).append("]");
  return s;
}

}  // namespace

SphereCertificate make_sphere_certificate(const Spec& spec, const SphereEquations& eq) {
  SphereCertificate c;
  c.name = spec.name;
  c.side = spec.sphere().inside ? "inside" : "outside";
  const GiNaC::exmap at = spec.parameter_values();
  c.g = value(spec.sphere().gravity.value, at);
  for (const auto& w : eq.vehicle.wheels) {
    c.wheels.push_back(w.geo.name);
    c.s.push_back(value(w.s, at));
    c.s_geometric.push_back(value(w.s_geometric, at));
  }
  const Eigen::Matrix3d I = numeric(eq.qv.S, at), J = numeric(eq.qv.P, at);
  const Eigen::Matrix3d C = I * J - J * I;
  c.Ihat = to_array(I);
  c.Jhat = to_array(J);
  c.commutator = to_array(C);
  c.commutator_rel = C.norm() / I.squaredNorm();
  c.commute = c.commutator_rel < 1e-12;
  c.jhat_symmetric = (J - J.transpose()).norm() < 1e-12 * J.norm();
  c.standard_measure = c.commute;

  // dF1/dt along free motion without gravity, F1 = (I omega, J omega): a cubic form in omega, sampled.
  const Eigen::Matrix3d Iinv = I.inverse();
  double worst = 0;
  for (int k = 0; k < 16; ++k) {
    const double t = 0.7 * k + 0.3;
    const Eigen::Vector3d w(std::cos(t) * std::sin(1.3 * t + 0.2), std::sin(t) * std::sin(1.3 * t + 0.2), std::cos(1.3 * t + 0.2));
    const Eigen::Vector3d wdot = Iinv * (J * w).cross(w);
    const double d = (I * wdot).dot(J * w) + (I * w).dot(J * wdot);
    const double scale = I.norm() * J.norm() * w.squaredNorm() * std::max(wdot.norm(), 1e-300);
    worst = std::max(worst, std::abs(d) / scale);
  }
  c.dF1_rel = worst;
  c.F1_integral = c.g == 0 && worst < 1e-12;

  // Eq. (5.4): g = 0, I-hat and J-hat simultaneously diagonal, J-hat I-hat positive definite.
  const bool I_diag = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2)) < 1e-14 * I.norm();
  const bool J_diag = (J - Eigen::Matrix3d(J.diagonal().asDiagonal())).norm() < 1e-14 * J.norm();
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();  // rows: axes
  if (c.g == 0 && c.commute && c.jhat_symmetric) {
    if (I_diag && J_diag) {
      c.axes = "body";
    } else {
      // A common eigenbasis: eigenvectors of I-hat + t J-hat for a generic t separate the joint eigenspaces.
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I + 0.6180339887 * J * (I.norm() / J.norm()));
      Q = es.eigenvectors().transpose();
      c.axes = "common eigenbasis";
    }
    const Eigen::Matrix3d Id = Q * I * Q.transpose(), Jd = Q * J * Q.transpose();
    bool pd = true;
    for (int k = 0; k < 3; ++k) pd = pd && Id(k, k) * Jd(k, k) > 0 && Jd(k, k) > 0;
    if (pd && !c.axes.empty()) {
      c.diagonal = true;
      c.basis = to_array(Q);
      const double D = std::sqrt(Jd.diagonal().prod() / Id.diagonal().prod());
      for (size_t k = 0; k < 3; ++k) {
        const int K = static_cast<int>(k);
        c.a[k] = D / Jd(K, K);
        c.b[k] = 1 / std::sqrt(Jd(K, K) * Id(K, K));
      }
      // Eq. (5.5): k^2 a23 a21 a13 = a32 b1^2 + a13 b2^2 + a21 b3^2, a_ij = a_i - a_j.
      const auto& a = c.a;
      const auto& b = c.b;
      const double den = (a[1] - a[2]) * (a[1] - a[0]) * (a[0] - a[2]);
      const double numr = (a[2] - a[1]) * b[0] * b[0] + (a[0] - a[2]) * b[1] * b[1] + (a[1] - a[0]) * b[2] * b[2];
      const double scale = std::pow(std::max({std::abs(a[0]), std::abs(a[1]), std::abs(a[2])}), 3);
      if (std::abs(den) < 1e-12 * scale) {
        const bool holds = std::abs(numr) < 1e-12 * scale * std::max(1.0, (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]) / (a[0] * a[0]));
        c.k2 = std::numeric_limits<double>::quiet_NaN();
        c.bt = holds ? "holds for every k (two of a_i equal)" : "holds for no k (two of a_i equal)";
        c.smallest_odd_k = holds ? 1 : 0;
      } else {
        c.k2 = numr / den;
        if (c.k2 > 0) {
          const double k = std::sqrt(c.k2), kr = std::round(k);
          const bool odd = std::abs(k - kr) < 1e-9 * std::max(1.0, k) && static_cast<long>(kr) % 2 == 1;
          c.smallest_odd_k = odd ? static_cast<int>(kr) : 0;
          c.bt = std::string("k = ") + num(k) + (odd ? ": an odd integer, an integral F2 = (gamma, S(M)) of degree k may exist"
                                        : ": not an odd integer (no integral linear in gamma of odd degree k)");
        } else {
          c.bt = std::string("k^2 = ") + num(c.k2) + " <= 0: no real k";
        }
      }
    }
  }
  // Exact where the numbers stay short (the bundled specs). A layout of measured decimals gives rationals of
  // hundreds of digits and sines of its inline angles (sin(1259977557995133/125000000000000000)): E is then printed
  // as the quadratic form in omega it is, E = 1/2 omega^T H omega, with H at 10 significant digits.
  const ex E = eq.qv.energy.subs(at);
  bool long_numbers = false;
  for (auto it = E.preorder_begin(); it != E.preorder_end() && !long_numbers; ++it)
    if (GiNaC::is_a<GiNaC::numeric>(*it)) {
      const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(*it);
      long_numbers = !x.is_rational() || abs(x.numer()) > 1000000 || x.denom() > 1000000;
    } else if (GiNaC::is_a<GiNaC::function>(*it)) {
      long_numbers = symbol_names(*it).empty();  // a function of a number
    }
  std::ostringstream e;
  if (long_numbers) {
    const std::vector<ex> state = eq.state();
    const std::vector<ex> omega(state.begin(), state.begin() + 3);
    const GiNaC::matrix H = quadratic_form(E, omega);
    double largest = 0;
    double h[3][3];
    for (unsigned a = 0; a < 3; ++a)
      for (unsigned b = 0; b < 3; ++b) largest = std::max(largest, std::abs(h[a][b] = value(H(a, b), at)));
    bool first = true;
    for (unsigned a = 0; a < 3; ++a)
      for (unsigned b = a; b < 3; ++b) {
        const double v = a == b ? h[a][a] / 2 : h[a][b];
        if (!(std::abs(v) > 1e-13 * largest)) continue;  // rounding of an exact zero
        e << (v < 0 ? (first ? "-" : " - ") : (first ? "" : " + ")) << num(std::abs(v)) << "*" << omega[a]
          << (a == b ? "^2" : "*" + GiNaC::ex_to<GiNaC::symbol>(omega[b]).get_name());
        first = false;
      }
    if (first) e << "0";
  } else {
    e << ordered_text(E);  // a fixed term order (GiNaC's depends on where the library was loaded)
  }
  c.energy_formula = e.str();
  constraint_analysis(c, eq, at);
  return c;
}

std::string sphere_certificate_text(const SphereCertificate& c) {
  std::ostringstream o;
  o << "certificate for " << c.name << " (vehicle on a sphere, " << c.side << ", " << c.wheels.size() << " wheels, g = " << num(c.g) << ")\n";
  o << "Borisov's s_i = sigma (n_i x r_i, alpha_i)/R:";
  for (size_t i = 0; i < c.wheels.size(); ++i) {
    o << " " << c.wheels[i] << " " << num(c.s[i]);
    if (std::abs(c.s[i] - c.s_geometric[i]) > 1e-12 * std::abs(c.s_geometric[i])) o << " (overridden; geometry gives " << num(c.s_geometric[i]) << ", not physical)";
  }
  o << "\nI-hat = " << mat(c.Ihat) << "\nJ-hat = " << mat(c.Jhat) << (c.jhat_symmetric ? " (symmetric)" : " (not symmetric)") << "\n";
  o << "[I-hat, J-hat] = " << mat(c.commutator) << ", |.|/|I-hat|^2 = " << num(c.commutator_rel) << "\n";
  o << "standard invariant measure d omega d gamma: " << (c.standard_measure ? "yes ([I-hat, J-hat] = 0)" : "not shown ([I-hat, J-hat] != 0)") << "\n";
  o << "F1 = (I-hat omega, J-hat omega): " << (c.F1_integral ? "an integral" : "not an integral")
    << " (max |dF1/dt| relative " << num(c.dF1_rel) << (c.g != 0 ? "; g != 0" : "") << ")\n";
  o << "integrals: F0 = gamma^2, E + U with E = " << c.energy_formula << ", U = g m (r0, gamma)\n";
  if (c.diagonal) {
    o << "Eq. (5.4) in the " << c.axes << " axes " << mat(c.basis) << ": A = diag" << vec3(c.a) << ", B = diag" << vec3(c.b) << "\n";
    o << "Borisov-Tsygvintsev condition (5.5): " << c.bt << "; smallest odd k: " << (c.smallest_odd_k ? std::to_string(c.smallest_odd_k) : "none") << "\n";
  } else {
    o << "Eq. (5.4)/(5.5): not applicable (needs g = 0 and I-hat, J-hat simultaneously diagonal)\n";
  }
  o << "rolling constraints on SO(3) x T^" << c.wheels.size() << " (dimension " << c.configuration_dim
    << "): distribution " << rank_text(c.distribution) << ", Lie closure " << rank_text(c.closure) << "\n";
  o << "  " << c.integrable << " integrable combination(s), " << c.nonholonomic << " nonholonomic constraint(s)";
  for (const auto& k : c.relations) {
    o << "\n  integrable: ";
    bool first = true;
    for (size_t i = 0; i < k.size(); ++i) {
      if (std::abs(k[i]) < 1e-12) continue;
      o << (k[i] < 0 ? (first ? "-" : " - ") : (first ? "" : " + ")) << num(std::abs(k[i])) << " angle_" << c.wheels[i];
      first = false;
    }
    o << " = const";
  }
  o << "\ncontrollability: G has " << rank_text(c.control) << (c.control.rank == 3 ? ": every omega is reached by the torques" : ": not controllable") << "\n";
  const std::pair<const char*, const RankInfo*> ranks[] = {{"G", &c.control}, {"the Lie closure", &c.closure}};
  for (const auto& [what, r] : ranks)
    if (r->nearly_degenerate())
      o << "warning: nearly degenerate: the rank " << r->rank << " of " << what << " holds only by " << sigma_words(*r)
        << " (below 1e-6: a rounding of the layout's numbers at the sixth digit could change it)\n";
  return o.str();
}

std::string sphere_certificate_json(const SphereCertificate& c) {
  using Json = nlohmann::ordered_json;  // escapes every string; bytes that are not UTF-8 become U+FFFD
  auto number = [](double v) { return std::isnan(v) ? Json(nullptr) : Json(std::strtod(num(v).c_str(), nullptr)); };
  auto numbers = [&](const auto& v) {
    Json a = Json::array();
    for (double x : v) a.push_back(number(x));
    return a;
  };
  auto matrix = [&](const Mat3& m) {
    Json a = Json::array();
    for (const auto& row : m) a.push_back(numbers(row));
    return a;
  };
  Json j;
  j["model"] = c.name;
  j["surface"] = "sphere";
  j["side"] = c.side;
  j["wheels"] = c.wheels.size();
  j["g"] = number(c.g);
  j["s"] = numbers(c.s);
  j["s_geometric"] = numbers(c.s_geometric);
  j["Ihat"] = matrix(c.Ihat);
  j["Jhat"] = matrix(c.Jhat);
  j["Jhat_symmetric"] = c.jhat_symmetric;
  j["commutator"] = matrix(c.commutator);
  j["commutator_rel"] = number(c.commutator_rel);
  j["commute"] = c.commute;
  j["standard_measure"] = c.standard_measure;
  j["F1_integral"] = c.F1_integral;
  j["dF1_rel"] = number(c.dF1_rel);
  if (c.diagonal)
    j["eq54"] = {{"axes", c.axes}, {"basis", matrix(c.basis)}, {"a", numbers(c.a)}, {"b", numbers(c.b)}, {"k2", number(c.k2)},
                 {"smallest_odd_k", c.smallest_odd_k ? Json(c.smallest_odd_k) : Json(nullptr)}};
  else
    j["eq54"] = nullptr;
  j["configuration_dim"] = c.configuration_dim;
  j["distribution"] = rank_json(c.distribution);
  j["closure"] = rank_json(c.closure);
  j["integrable"] = c.integrable;
  j["nonholonomic"] = c.nonholonomic;
  Json rel = Json::array();
  for (const auto& k : c.relations) rel.push_back(numbers(k));
  j["relations"] = rel;
  j["controllability"] = rank_json(c.control);
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace omnigen
