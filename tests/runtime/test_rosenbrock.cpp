// The implicit method (ROS2 with the model Jacobian): order 2 on the harmonic oscillator; stable and accurate on a
// stiff problem where explicit RK4 with the same step blows up; and agreement with DOPRI5 on the generated
// zeidis2019 model (Fig. 4 torques) using the generated jac_x.
#include <doctest/doctest.h>

#include <cmath>

#include "omnigen/integrate.hpp"
#include "omnigen/model.hpp"
#include "omnigen/rosenbrock.hpp"
#include "zeidis2019.hpp"

using namespace omnigen;

namespace {
using zeidis2019_model = omnigen::models::zeidis2019::model;
}

TEST_CASE("ROS2 converges with order 2") {
  const Rhs f = [](double, const Vec& x, Vec& d) {
    d.resize(2);
    d << x(1), -x(0);
  };
  const Jacobian J = [](double, const Vec&, Eigen::MatrixXd& M) { M << 0, 1, -1, 0; };
  double prev = 0, order = 0;
  for (int k = 0; k < 4; ++k) {
    const long steps = 200L << k;
    const Vec x = ros2(f, J, 0, Vec::Unit(2, 0), 10.0 / static_cast<double>(steps), steps);
    const double e = std::abs(x(0) - std::cos(10.0));
    if (k > 0) order = std::log2(prev / e);
    prev = e;
  }
  CHECK(order == doctest::Approx(2).epsilon(0.05));
}

TEST_CASE("ROS2 is stable on a stiff problem where RK4 with the same step is not") {
  // x1' = -k (x1 - x2), x2' = -x2 with k = 1e4 and x1(0) = k/(k-1), x2(0) = 1: x2 = e^-t, x1 = k/(k-1) e^-t.
  // Step 0.01, far beyond RK4's stability limit 2.8/k.
  const double k = 1e4;
  const Rhs f = [=](double, const Vec& x, Vec& d) {
    d.resize(2);
    d << -k * (x(0) - x(1)), -x(1);
  };
  const Jacobian J = [=](double, const Vec&, Eigen::MatrixXd& M) { M << -k, k, 0, -1; };
  Vec x0(2);
  x0(0) = k / (k - 1), x0(1) = 1.0;
  const Vec x = ros2(f, J, 0, x0, 0.01, 100);
  // Second order with error constant ~|x'''|/6: about 1e-5 at h = 0.01.
  CHECK(std::abs(x(0) - k / (k - 1) * std::exp(-1.0)) < 1e-4);
  CHECK(std::abs(x(1) - std::exp(-1.0)) < 1e-4);
  CHECK_THROWS_AS(rk4(f, 0, x0, 0.01, 100), IntegrationError);
}

TEST_CASE("ROS2 with the generated jac_x agrees with DOPRI5 on zeidis2019") {
  const Prepared<zeidis2019_model> m;
  const double u[4] = {0.05, 0.25, -0.05, 0.2};
  const Rhs f = [&](double, const Vec& x, Vec& d) {
    d.resize(6);
    m.rhs(x.data(), u, d.data());
  };
  const Jacobian J = [&](double, const Vec& x, Eigen::MatrixXd& M) {
    double Jr[36];
    m.jac_x(x.data(), u, Jr);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) M(i, j) = Jr[i * 6 + j];  // the header is row-major
  };
  Ros2Options ro;
  ro.rtol = ro.atol = 1e-9;
  Dopri5Options dop;
  dop.rtol = 1e-12;
  dop.atol = Vec::Constant(6, 1e-12);
  const auto a = ros2(f, J, 0, Vec::Zero(6), {1.0, 2.0}, ro);
  const auto b = dopri5(f, 0, Vec::Zero(6), {1.0, 2.0}, dop);
  // A second-order method at rtol 1e-9 over 2 s: agreement to 1e-6 (positions in metres, heading to 29 rad).
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 3; ++i) CHECK(std::abs(a[static_cast<size_t>(k)](i) - b[static_cast<size_t>(k)](i)) <= 1e-6 * (1 + std::abs(b[static_cast<size_t>(k)](i))));
}
