// omnisim plan on a sphere model: the inputs (axle torques, or the currents, voltages or PWM of the spec's
// actuators) and reactions along a turn about a body axis (docs/sphere.md).
#pragma once

#include <vector>

#include "omnigen/any_model.hpp"
#include "options.hpp"

namespace omnisim {

// --trajectory turn [--set psi0=..,e1=..,e2=..,e3=..,gamma1=..,gamma2=..,gamma3=..]; writes the CSV like plan.
int plan_on_sphere(const Options& o, const omnigen::AnyModel& m, const std::vector<double>& c, double t_end, double dt);

}  // namespace omnisim
