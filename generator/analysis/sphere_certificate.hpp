// `omnigen check` for a vehicle on a sphere (Borisov Sec. 5), at the spec's parameter values: Borisov's s_i, I-hat
// and J-hat, their commutator (the standard invariant measure d omega d gamma needs [I-hat, J-hat] = 0), whether
// F1 = (I-hat omega, J-hat omega) is an integral (decided from dF1/dt, not from the commutator alone), and, when
// g = 0 and I-hat, J-hat are simultaneously diagonal (in the body axes or in a common eigenbasis), the matrices A
// and B of Eq. (5.4) and the Borisov-Tsygvintsev condition (5.5) with the smallest odd k satisfying it; and the
// constraint analysis on the configuration space SO(3) x T^n: the rank of the constraint distribution, of its Lie
// closure and of G (controllability), each with its singular values, and the integrable combinations of wheel angles.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "analysis/numeric_rank.hpp"
#include "formalism/sphere.hpp"

namespace omnigen {

using Mat3 = std::array<std::array<double, 3>, 3>;

struct SphereCertificate {
  std::string name;
  std::string side;
  double g = 0;
  std::vector<std::string> wheels;
  std::vector<double> s, s_geometric;   // per wheel
  Mat3 Ihat{}, Jhat{}, commutator{};
  double commutator_rel = 0;            // |[I-hat, J-hat]|_F / |I-hat|_F^2
  bool commute = false, jhat_symmetric = false;
  bool standard_measure = false;        // commute (and torques independent of omega)
  double dF1_rel = 0;                   // max |dF1/dt| / (|I-hat| |J-hat| |omega|^2 |omegadot|) at sample states, g = 0
  bool F1_integral = false;             // g = 0 and dF1/dt = 0
  bool diagonal = false;                // A, B of Eq. (5.4) available
  std::string axes;                     // "body" or "common eigenbasis"
  Mat3 basis{};                         // rows: the axes used for A, B
  std::array<double, 3> a{}, b{};       // A = diag(a), B = diag(b)
  double k2 = 0;                        // k^2 from Eq. (5.5); NaN if it holds for every k
  std::string bt;                       // the Borisov-Tsygvintsev verdict
  int smallest_odd_k = 0;               // 0 = none
  std::string energy_formula;
  // Constraints on SO(3) x T^n (dimension 3 + n): the distribution's fields are X_k = (omega = e_k, rates B e_k).
  RankInfo distribution, closure, control;  // control: rank G (the torques' reach in omega)
  int configuration_dim = 0, integrable = 0, nonholonomic = 0;
  std::vector<std::vector<double>> relations;  // k with sum_i k_i angle_i = const (unit, numerically)
};

SphereCertificate make_sphere_certificate(const Spec& spec, const SphereEquations& eq);
std::string sphere_certificate_text(const SphereCertificate& c);
std::string sphere_certificate_json(const SphereCertificate& c);

}  // namespace omnigen
