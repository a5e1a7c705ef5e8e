#include "symbolic/vehicle.hpp"

#include "symbolic/symbols.hpp"

namespace omnigen {

using GiNaC::ex;

Vehicle build_vehicle(const Spec& spec) {
  Vehicle v{spec.name, sym("x"), sym("y"), sym("phi"), sym("v1"), sym("v2"), sym("omega"), {}, 0, 0, 0, 0, 0, {}};
  const ex m0 = spec.platform.mass.value, I0 = spec.platform.inertia.value;
  const ex c0x = spec.platform.com_x.value, c0y = spec.platform.com_y.value;

  // Velocity of a body-fixed point r: v + omega J r, J = [[0, -1], [1, 0]].
  auto point_velocity = [&](const ex& rx, const ex& ry) {
    return std::pair<ex, ex>{v.v1 - v.omega * ry, v.v2 + v.omega * rx};
  };

  // Platform: translation of its own centre of mass plus rotation about it.
  auto [pcx, pcy] = point_velocity(c0x, c0y);
  ex T = m0 * (pcx * pcx + pcy * pcy) / 2 + I0 * v.omega * v.omega / 2;
  ex mass = m0, mx = m0 * c0x, my = m0 * c0y;
  ex inertia = I0 + m0 * (c0x * c0x + c0y * c0y);

  for (const auto& ws : spec.wheels) {
    SymbolicWheel w{ws.name,          ws.x.value,       ws.y.value,           ws.drive_x,
                    ws.drive_y,       ws.roller_x,      ws.roller_y,          ws.cos_gamma,
                    ws.radius.value,  ws.mass.value,    ws.inertia_axial.value, ws.inertia_diametral.value,
                    sym("rate_" + ws.name), sym("angle_" + ws.name), sym("tau_" + ws.name)};
    // The wheel's angular velocity is omega e_z + rate n_i with n_i horizontal: the spin about the axle and
    // the yaw about a diameter decouple for an axially symmetric wheel.
    auto [kx, ky] = point_velocity(w.x, w.y);
    T += w.mass * (kx * kx + ky * ky) / 2 + w.inertia_axial * w.rate * w.rate / 2 +
         w.inertia_diametral * v.omega * v.omega / 2;
    mass += w.mass;
    mx += w.mass * w.x;
    my += w.mass * w.y;
    inertia += w.mass * (w.x * w.x + w.y * w.y) + w.inertia_diametral;
    // No slip along the roller axis: (V_K - r rate tau) . a = 0.
    v.constraints.push_back(w.rate - (kx * w.roller_x + ky * w.roller_y) / (w.radius * w.cos_gamma));
    v.wheels.push_back(w);
  }
  v.kinetic_energy = GiNaC::expand(T);
  v.mass = mass;
  v.inertia_O = inertia;
  v.com_x = mx / mass;
  v.com_y = my / mass;
  return v;
}

}  // namespace omnigen
