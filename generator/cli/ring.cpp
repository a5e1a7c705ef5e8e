#include "cli/ring.hpp"

#include <sstream>

namespace omnigen {

std::string ring_spec(int n, const std::string& name) {
  std::ostringstream s;
  s << "# " << n << " wheels evenly spaced on a ring (written by: omnigen ring --wheels " << n << ")\n";
  s << "name: " << name << "\nsurface: plane\nparameters:\n";
  s << "  m0: {value: 12, unit: kg, description: platform mass}\n";
  s << "  I0: {value: 0.8925, unit: kg m^2, description: platform yaw inertia about its centre of mass}\n";
  s << "  cx: {value: 0.02, unit: m}\n  cy: {value: -0.015, unit: m}\n";
  s << "  Rr: {value: 0.3, unit: m, description: ring radius}\n";
  s << "  h: {value: 0.05, unit: m, description: wheel radius}\n";
  s << "  mw: {value: 0.6, unit: kg, description: wheel mass}\n";
  s << "  Ia: {value: 7.5e-4, unit: kg m^2, description: wheel axial inertia}\n";
  s << "  Id: {value: 3.75e-4, unit: kg m^2, description: wheel diametral inertia}\n";
  s << "platform: {mass: m0, inertia: I0, com: [cx, cy]}\nwheels:\n";
  for (int i = 0; i < n; ++i) {
    // Angles as exact fractions of a turn: 360 i / n degrees.
    const std::string ang = "(360*" + std::to_string(i) + "/" + std::to_string(n) + ")";
    s << "  - {name: w" << i + 1 << ", position: [Rr*cos(" << ang << "*pi/180), Rr*sin(" << ang << "*pi/180)], "
      << "drive_angle: " << ang << "*pi/180 + pi/2, roller_angle: " << (i % 2 == 0 ? "45deg" : "-45deg")
      << ", radius: h, mass: mw, inertia_axial: Ia, inertia_diametral: Id}\n";
  }
  return s.str();
}

}  // namespace omnigen
