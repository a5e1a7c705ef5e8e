// Controllability of a plane layout from its input matrix G (Borisov et al. 2015, Eq. 4.3-4.5, Prop. 1):
// column i is (alpha_i, (J r_i, alpha_i)); rank 3 is needed to realise any trajectory.
#pragma once

#include <string>
#include <vector>

#include "analysis/numeric_rank.hpp"

namespace omnigen {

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
  // One sentence for users: which condition of Eq. 4.3 fails (empty when rank_G == 3).
  std::string explanation() const;
};

ControllabilityReport analyse_controllability(const std::vector<WheelGeometry>& wheels);

}  // namespace omnigen
