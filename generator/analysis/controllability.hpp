// Controllability of a plane layout from its input matrix G (Borisov et al. 2015, Eq. 4.3-4.5, Prop. 1):
// column i is (alpha_i, (J r_i, alpha_i)); rank 3 is needed to realise any trajectory. On a sphere the torques
// act through rho_i = r_i x alpha_i (Eq. 5.2), which must span R^3. check_controllable is the stage after the
// spec is read (spec/spec.hpp): the spec reader validates the input, this stage judges the layout.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "analysis/numeric_rank.hpp"

namespace omnigen {

struct Spec;

struct WheelGeometry {
  std::string name;
  double x, y;    // centre
  double ax, ay;  // roller axis (unit)
};

struct ControllabilityReport {
  int rank_G = 0;
  RankInfo G;  // of G^T: its weakest direction is the body motion (v1, v2, omega) the wheels drive least
  bool all_rollers_parallel = false;
  std::vector<std::pair<std::string, std::string>> acting_as_one;  // alpha_i || alpha_j || r_ij
  std::vector<std::string> satisfying_triple;                       // three wheels with det(4.3) != 0, if any
  // A basis of the null space of G^T: body motions (v1, v2, omega), unit length, that no wheel torque can drive.
  std::vector<std::array<double, 3>> undrivable;
  double size = 1;  // the layout's extent: max(1, |r_i|)
  // One sentence for users: which body motion cannot be driven, in plain words, then which condition of Eq. 4.3
  // fails (empty when rank_G == 3).
  std::string explanation() const;
};

ControllabilityReport analyse_controllability(const std::vector<WheelGeometry>& wheels);

// A body motion z = (v1, v2, omega) in words: "sideways translation along body y", "rotation about the body
// point (0.1, 0)", "yaw in place (rotation about O)", or a translation along a direction given by its components.
// `size`: the layout's extent (a rotation about a point 1000 sizes away counts as a translation).
std::string describe_body_motion(const std::array<double, 3>& z, double size);

// The layout of a read spec (plane or sphere) must be controllable: else an UserError at the spec's wheels list
// ("layout is not controllable: ..." and which body motion cannot be driven), or, with allow_uncontrollable, the
// same sentence appended to spec.warnings.
void check_controllable(Spec& spec, bool allow_uncontrollable);

}  // namespace omnigen
