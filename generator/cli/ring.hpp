// `omnigen ring`: the spec of N wheels evenly spaced on a ring, for scaling tests and benchmarks. The layout is
// that of the SymPy/KanesMethod peer benchmark (its layout(); tests/bench/run says where the peer is): radius
// 0.3 m, drive directions tangent, rollers alternating +45deg / -45deg, h = 0.05 m, m_i = 0.6 kg, I_i = m h^2/2,
// It_i = m h^2/4, m0 = 12 kg, platform CoM (0.02, -0.015) and yaw inertia 0.9 kg m^2 about O (0.8925 about its own CoM).
#pragma once

#include <string>

namespace omnigen {

std::string ring_spec(int wheels, const std::string& name);

}  // namespace omnigen
