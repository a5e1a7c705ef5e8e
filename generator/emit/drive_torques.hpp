// The wheels' drives in a generated model, shared by the plane and the sphere: the inputs each wheel's actuator
// takes (tau, current, voltage or PWM) and the axle torque its law gives from the input and the wheel's spin rate,
// with the law's coefficients as prepared constants (gain_<wheel>, damping_<wheel>, coulomb_<wheel>, eps_<wheel>).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "emit/model_builder.hpp"
#include "symbolic/drive.hpp"

namespace omnigen::emit {

struct Drives {
  std::vector<std::string> wheels;
  std::vector<AxleTorqueLaw> laws;
  std::vector<GiNaC::ex> inputs;  // the symbols u_i (input_name of each law)
  std::vector<Named> info;        // name, unit, description of each input
};

Drives drives_of(const std::vector<std::string>& wheels, const std::vector<AxleTorqueLaw>& laws);

// The axle torque of every wheel at rates[i] (an nw x 1 column), the input itself where the law is plain. Call
// before b.finish_constants(): the coefficients that are not plain numbers become prepared constants.
std::vector<GiNaC::ex> axle_torques(ModelBuilder& b, const Drives& d, const GiNaC::matrix& rates);

// The input u_i that makes the axle torque `axle` (affine in u_i) equal to `tau` (inverse dynamics).
GiNaC::ex input_for_torque(const Drives& d, size_t i, const GiNaC::ex& axle, const GiNaC::ex& tau);

}  // namespace omnigen::emit
