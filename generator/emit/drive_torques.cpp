#include "emit/drive_torques.hpp"

#include "symbolic/symbols.hpp"

namespace omnigen::emit {

using GiNaC::ex;

Drives drives_of(const std::vector<std::string>& wheels, const std::vector<AxleTorqueLaw>& laws) {
  Drives d{wheels, laws, {}, {}};
  for (const auto& law : laws) {
    d.inputs.push_back(sym(law.input_name));
    d.info.push_back({law.input_name, law.unit, law.description});
  }
  return d;
}

std::vector<ex> axle_torques(ModelBuilder& b, const Drives& d, const GiNaC::matrix& rates) {
  std::vector<ex> axle = d.inputs;
  for (size_t i = 0; i < d.laws.size(); ++i) {
    if (d.laws[i].plain) continue;
    const std::string& w = d.wheels[i];
    auto coefficient = [&](const std::string& what, const ex& value, const std::string& doc) {
      const ex f = GiNaC::expand(value.subs(b.fold()));
      return GiNaC::is_a<GiNaC::numeric>(f) ? f : b.constant(what + "_" + w, f, doc + " of wheel " + w);
    };
    axle[i] = axle_torque(coefficient("gain", d.laws[i].gain, "axle torque per unit input"),
                          coefficient("damping", d.laws[i].damping, "viscous and back-EMF damping (N m s)"),
                          coefficient("coulomb", d.laws[i].coulomb, "Coulomb friction torque (N m)"),
                          coefficient("eps", d.laws[i].eps, "Coulomb smoothing rate (rad/s)"), d.inputs[i],
                          rates(static_cast<unsigned>(i), 0));
  }
  return axle;
}

ex input_for_torque(const Drives& d, size_t i, const ex& axle, const ex& tau) {
  if (d.laws[i].plain) return tau;
  const GiNaC::symbol& s = GiNaC::ex_to<GiNaC::symbol>(d.inputs[i]);
  return (tau - axle.subs(s == 0)) / axle.diff(s);
}

}  // namespace omnigen::emit
