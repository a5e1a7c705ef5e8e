// Rank decisions on numbers, with the evidence: the rank of a matrix is the number of its singular values above
// 1e-9 of the largest (rank_threshold); sigma_min is the smallest of those, sigma_next the largest of the others.
// A rank whose sigma_min is below 1e-6 of sigma_max (near_threshold) is kept but reported "nearly degenerate":
// a rounding of the layout's numbers at the sixth digit could change it.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <string>

namespace omnigen {

inline constexpr double rank_threshold = 1e-9;
inline constexpr double near_threshold = 1e-6;

struct RankInfo {
  int rank = 0;
  double sigma_max = 0;   // largest singular value
  double sigma_min = 0;   // smallest singular value counted in the rank (0 if the rank is 0)
  double sigma_next = 0;  // largest singular value not counted (0 if none)
  // sigma_next / sigma_min: how clearly the rank is decided (0 = the rank is full or the rest is exactly 0).
  double gap() const { return sigma_min > 0 ? sigma_next / sigma_min : 0; }
  bool nearly_degenerate() const { return rank > 0 && sigma_min < near_threshold * sigma_max; }
  Eigen::VectorXd weakest;  // right singular vector of sigma_min (the direction the rank barely holds)
};

// Singular values above rank_threshold * scale * max(1, sigma_max) count (the 1 keeps tiny matrices from counting
// rounding; scale is the length unit of mixed columns, as in analyse_controllability).
RankInfo rank_info(const Eigen::MatrixXd& M, double scale = 1.0);

// A number as the certificates print it: 10 significant digits, no "-0".
std::string certificate_number(double v);
// A rank in the certificates' JSON: rank, sigma_max, sigma_min and gap, each the double nearest its printed text.
nlohmann::ordered_json rank_json(const RankInfo& r);
// "sigma_min = s = q sigma_max": how firmly the rank holds, in the certificates' text.
std::string sigma_words(const RankInfo& r);

}  // namespace omnigen
