// A generated model under constant inputs, integrated by the runtime's DOPRI5 or by its implicit ROS2 (with the
// generated jac_x), with the states at requested times: the two drivers the paper-reproduction tests compare.
#pragma once

#include <vector>

#include "omnigen/integrate.hpp"
#include "omnigen/model.hpp"
#include "omnigen/rosenbrock.hpp"

namespace omnigen::test {

template <class M>
Rhs constant_input_rhs(const Prepared<M>& m, const std::vector<double>& u) {
  return [&m, u](double, const Vec& x, Vec& xdot) {
    xdot.resize(M::nx);
    m.rhs(x.data(), u.data(), xdot.data());
  };
}

// rtol = atol = tol on every component.
template <class M>
std::vector<Vec> simulate_dopri5(const Prepared<M>& m, const std::vector<double>& u, const Vec& x0,
                                 const std::vector<double>& times, double tol) {
  Dopri5Options opt;
  opt.rtol = tol;
  opt.atol = Vec::Constant(M::nx, tol);
  return dopri5(constant_input_rhs(m, u), 0, x0, times, opt);
}

template <class M>
std::vector<Vec> simulate_ros2(const Prepared<M>& m, const std::vector<double>& u, const Vec& x0,
                               const std::vector<double>& times, double tol) {
  const Jacobian J = [&m, u](double, const Vec& x, Eigen::MatrixXd& out) {
    double Jr[M::nx * M::nx];
    m.jac_x(x.data(), u.data(), Jr);
    for (int i = 0; i < M::nx; ++i)
      for (int j = 0; j < M::nx; ++j) out(i, j) = Jr[i * M::nx + j];  // the header is row-major
  };
  Ros2Options opt;
  opt.rtol = opt.atol = tol;
  return ros2(constant_input_rhs(m, u), J, 0, x0, times, opt);
}

}  // namespace omnigen::test
