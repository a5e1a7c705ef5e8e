// Equation error (omnigen/fit.hpp): the generated regressor stacked over the logged samples, weighted linear
// least squares for the free parameters, and the identifiable structure (base columns) found on the data.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "internal.hpp"
#include "omnigen/fit.hpp"

namespace omnigen {

namespace {

using fit_detail::near_missing;

// Rows of the interior samples of a log (the window's edge samples have biased derivatives) whose smoothing
// window does not reach a missing reading of a signal the kinematics come from: 1 = left out.
std::vector<char> skipped_samples(const AnyModel& m, const FitLog& log, const BodyKinematics& k) {
  std::vector<std::string> source;
  if (k.source == "pose") source = {"x", "y", "phi"};
  else
    for (const auto& w : m.wheel_names) source.push_back((k.source == "wheel angles" ? "angle_" : "rate_") + w);
  std::vector<char> skip(log.size(), 0);
  for (const auto& name : source)
    if (log.missing.count(name)) {
      const std::vector<char> near = near_missing(&log.missing.at(name), log.size(), k.half);
      for (size_t j = 0; j < log.size(); ++j) skip[j] |= near[j];
    }
  return skip;
}

// A theta_free = b over the used samples of every log, in one matrix [A | b] with a row per equation (nz of
// them per sample) and sample; the held theta columns at their reference values are moved into b.
Eigen::MatrixXd stack_equations(const AnyModel& m, const std::vector<FitLog>& logs, const std::vector<double>& reference,
                                const std::vector<int>& free_theta, bool despike, EquationErrorResult& r) {
  const int nf = static_cast<int>(free_theta.size()), nz = m.nz, npose = m.nx - m.nz;
  std::vector<BodyKinematics> kin;
  std::vector<std::vector<char>> skip;
  int rows = 0;
  for (const auto& log : logs) {
    kin.push_back(body_kinematics(m, reference, log, despike));
    r.despiked += kin.back().despiked;
    const BodyKinematics& k = kin.back();
    skip.push_back(skipped_samples(m, log, k));
    for (int j = k.half; j + k.half < static_cast<int>(log.size()); ++j) rows += skip.back()[static_cast<size_t>(j)] ? 0 : nz;
  }
  if (rows < nz * nf) throw std::invalid_argument("too few samples for the equation-error fit");
  Eigen::MatrixXd Ab(rows, nf + 1);
  std::vector<double> Y(static_cast<size_t>(nz * m.ntheta) + 1), bu(static_cast<size_t>(nz)), x(static_cast<size_t>(m.nx), 0.0),
      u(static_cast<size_t>(m.nu));
  int row = 0;
  for (size_t L = 0; L < logs.size(); ++L) {
    const BodyKinematics& k = kin[L];
    std::vector<const double*> inputs;
    for (const auto& name : m.input_names) inputs.push_back(logs[L].at(name).data());
    for (int j = k.half; j + k.half < static_cast<int>(logs[L].size()); ++j) {
      const size_t js = static_cast<size_t>(j);
      if (skip[L][js]) continue;
      for (int a = 0; a < nz; ++a) x[static_cast<size_t>(npose + a)] = k.z[js][static_cast<size_t>(a)];
      for (int i = 0; i < m.nu; ++i) u[static_cast<size_t>(i)] = inputs[static_cast<size_t>(i)][js];
      m.regressor(x.data(), k.zdot[js].data(), u.data(), reference.data(), Y.data(), bu.data());
      for (int a = 0; a < nz; ++a) {
        double rhs = bu[static_cast<size_t>(a)];
        for (int t = 0, q = 0; t < m.ntheta; ++t) {
          const double y = Y[static_cast<size_t>(a * m.ntheta + t)];
          if (q < nf && free_theta[static_cast<size_t>(q)] == t) Ab(row + a, q++) = y;
          else rhs -= y * reference[static_cast<size_t>(m.theta_index[static_cast<size_t>(t)])];
        }
        Ab(row + a, nf) = rhs;
      }
      row += nz;
    }
  }
  r.rows = rows;
  return Ab;
}

// Per equation (row i is equation i % nz): beyond 4 robust sigmas (median absolute deviation x 1.4826: spikes
// do not inflate it) of the residuals e.
int mark_outliers(const Eigen::VectorXd& e, int nz, std::vector<char>& dropped) {
  const int rows = static_cast<int>(e.size());
  std::vector<double> scale(static_cast<size_t>(nz));
  for (int a = 0; a < nz; ++a) {
    std::vector<double> dev;
    for (int i = a; i < rows; i += nz) dev.push_back(std::abs(e(i)));
    std::nth_element(dev.begin(), dev.begin() + static_cast<long>(dev.size() / 2), dev.end());
    scale[static_cast<size_t>(a)] = 1.4826 * dev[dev.size() / 2];
  }
  int rejected = 0;
  for (int i = 0; i < rows; ++i)
    if (std::abs(e(i)) > 4 * scale[static_cast<size_t>(i % nz)]) dropped[static_cast<size_t>(i)] = 1, ++rejected;
  return rejected;
}

// The weighted solution of one pass.
struct Pass {
  Eigen::VectorXd beta;  // the pivot columns' values
  Eigen::MatrixXd Rp;    // R restricted to the pivot columns
  double s2 = 0;         // residual variance of the weighted problem
};

// The equations (on the plane: force x, force y, torque, in different units) are weighted by their residual
// RMS, in two passes (the first weights by the RMS of b). Each pass: one Householder QR of the weighted [A | b]
// without pivoting, so the columns stay in theta order and |R(j, j)| is the distance of column j from the span
// of the earlier ones (Gram-Schmidt in theta order); everything after that works on the small R: Aw = Q R.
Pass solve_weighted(const AnyModel& m, const Eigen::MatrixXd& Ab, const std::vector<double>& reference, bool reject_outliers,
                    EquationErrorResult& r) {
  const int nz = m.nz, rows = static_cast<int>(Ab.rows()), nf = static_cast<int>(Ab.cols()) - 1;
  Eigen::VectorXd w(nz);
  for (int a = 0; a < nz; ++a) {
    double ss = 0;
    for (int i = a; i < rows; i += nz) ss += Ab(i, nf) * Ab(i, nf);
    w(a) = 1 / std::max(1e-300, std::sqrt(ss / (rows / nz)));
  }
  auto reference_of = [&](int j) { return reference[static_cast<size_t>(m.theta_index[static_cast<size_t>(r.free_theta[static_cast<size_t>(j)])])]; };
  Eigen::MatrixXd Aw(rows, nf + 1);
  Pass out;
  std::vector<char> dropped(static_cast<size_t>(rows), 0);
  r.rms.assign(static_cast<size_t>(nz), 0.0);
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::VectorXd wr(rows);
    for (int i = 0; i < rows; ++i) wr(i) = dropped[static_cast<size_t>(i)] ? 0.0 : w(i % nz);
    Aw = wr.asDiagonal() * Ab;
    const Eigen::VectorXd norms = Aw.colwise().norm();
    Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(Aw);  // in place: Aw now holds the factorisation
    const Eigen::MatrixXd R = qr.matrixQR().topRows(nf + 1).triangularView<Eigen::Upper>();
    // Base columns: in theta order, a column within 1e-7 (relative) of the span of the earlier ones is dependent.
    r.pivots.clear();
    r.dependent.clear();
    for (int j = 0; j < nf; ++j) (norms(j) > 0 && std::abs(R(j, j)) > 1e-7 * norms(j) ? r.pivots : r.dependent).push_back(j);
    const long np = static_cast<long>(r.pivots.size());
    out.Rp = Eigen::MatrixXd(nf + 1, np);
    for (long k = 0; k < np; ++k) out.Rp.col(k) = R.col(r.pivots[static_cast<size_t>(k)]);
    Eigen::VectorXd rhs = R.col(nf);  // Q^T bw, minus the dependent columns at their reference values
    for (int j : r.dependent) rhs -= R.col(j) * reference_of(j);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> small(out.Rp);
    out.beta = small.solve(rhs);
    r.C = Eigen::MatrixXd(np, static_cast<long>(r.dependent.size()));
    for (size_t j = 0; j < r.dependent.size(); ++j) r.C.col(static_cast<long>(j)) = small.solve(R.col(r.dependent[j]));
    // Residual per equation (unweighted), for the report and the next pass's weights.
    Eigen::VectorXd coef = Eigen::VectorXd::Zero(nf + 1);
    coef(nf) = -1;
    for (long k = 0; k < np; ++k) coef(r.pivots[static_cast<size_t>(k)]) = out.beta(k);
    for (int j : r.dependent) coef(j) = reference_of(j);
    const Eigen::VectorXd e = Ab * coef;
    Eigen::VectorXd ss = Eigen::VectorXd::Zero(nz), kept = Eigen::VectorXd::Zero(nz);
    for (int i = 0; i < rows; ++i)
      if (!dropped[static_cast<size_t>(i)]) ss(i % nz) += e(i) * e(i), kept(i % nz) += 1;
    const double sw = ss.dot(w.cwiseAbs2());
    for (int a = 0; a < nz; ++a) {
      r.rms[static_cast<size_t>(a)] = std::sqrt(ss(a) / std::max(1.0, kept(a)));
      if (pass == 0) w(a) = 1 / std::max(1e-300, r.rms[static_cast<size_t>(a)]);
    }
    out.s2 = sw / std::max(1.0, kept.sum() - static_cast<double>(np));
    if (pass == 0 && reject_outliers) r.rejected += mark_outliers(e, nz, dropped);
  }
  return out;
}

// One base parameter per pivot column: its formula (the column plus the dependent columns combined into it),
// value and standard error sigma^2 (Ap^T Ap)^-1 = sigma^2 (Rp^T Rp)^-1 on the weighted problem.
void base_parameters(const AnyModel& m, const std::vector<double>& reference, const Pass& pass, EquationErrorResult& r) {
  const Eigen::MatrixXd cov = pass.s2 * (pass.Rp.transpose() * pass.Rp).inverse();
  for (size_t k = 0; k < r.pivots.size(); ++k) {
    const int tp = r.free_theta[static_cast<size_t>(r.pivots[k])];
    const int pi = m.theta_index[static_cast<size_t>(tp)];
    BaseParameter bp;
    bp.formula = m.theta_names[static_cast<size_t>(tp)];
    bp.value = pass.beta(static_cast<long>(k));
    double held = 0;
    for (size_t j = 0; j < r.dependent.size(); ++j) {
      const double c = r.C(static_cast<long>(k), static_cast<long>(j));
      if (std::abs(c) < 1e-9) continue;
      const int td = r.free_theta[static_cast<size_t>(r.dependent[j])];
      // Unweighted coefficient: the weights scale rows, not columns, so C is already in parameter units.
      bp.formula += (c < 0 ? " - " : " + ") + fit_detail::format_number(std::abs(c)) + "*" + m.theta_names[static_cast<size_t>(td)];
      held += c * reference[static_cast<size_t>(m.theta_index[static_cast<size_t>(td)])];
    }
    bp.value += held;
    bp.std_error = std::sqrt(cov(static_cast<long>(k), static_cast<long>(k)));
    r.base.push_back(bp);
    r.params[static_cast<size_t>(pi)] = pass.beta(static_cast<long>(k));
  }
}

}  // namespace

EquationErrorResult equation_error(const AnyModel& m, const std::vector<FitLog>& logs, const std::vector<int>& free,
                                   const std::vector<double>& reference, bool reject_outliers) {
  EquationErrorResult r;
  r.params = reference;
  r.rms.assign(static_cast<size_t>(m.nz), 0.0);
  for (int j = 0; j < m.ntheta; ++j)
    if (std::find(free.begin(), free.end(), m.theta_index[static_cast<size_t>(j)]) != free.end()) r.free_theta.push_back(j);
  if (r.free_theta.empty()) return r;
  const Eigen::MatrixXd Ab = stack_equations(m, logs, reference, r.free_theta, reject_outliers, r);
  const Pass pass = solve_weighted(m, Ab, reference, reject_outliers, r);
  base_parameters(m, reference, pass, r);
  return r;
}

}  // namespace omnigen
