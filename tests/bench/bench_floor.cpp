// Lower bound for any rhs with this state layout, in its own TU: the call, one sin/cos of the heading and the
// three kinematic rows, nothing of the dynamics. Printed next to the results so ratios near it can be read.
#include <cmath>

extern "C" void bench_floor(const double* x, const double*, const double*, double* xdot) {
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  xdot[0] = c * x[3] - s * x[4];
  xdot[1] = s * x[3] + c * x[4];
  xdot[2] = x[5];
  xdot[3] = xdot[4] = xdot[5] = 0.0;
}
