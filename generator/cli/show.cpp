#include "cli/show.hpp"

#include <string>

#include <sstream>

#include "formalism/chaplygin.hpp"
#include "symbolic/body_friction.hpp"
#include "symbolic/ordered_text.hpp"

namespace omnigen {

using GiNaC::ex;

ex tidy(const ex& e) { return GiNaC::collect_common_factors(GiNaC::normal(e)); }

namespace {

// In a fixed term order (ordered_text), or GiNaC's LaTeX.
std::string text(const ex& e, bool latex) {
  if (!latex) return ordered_text(e);
  std::ostringstream s;
  s << GiNaC::latex << e;
  return s.str();
}

void print_matrix(std::ostream& out, const std::string& title, const GiNaC::matrix& M,
                  const std::vector<std::string>& rows, const std::vector<std::string>& cols, bool latex) {
  out << title << "\n";
  for (unsigned i = 0; i < M.rows(); ++i)
    for (unsigned j = 0; j < M.cols(); ++j) {
      const ex e = tidy(M(i, j));
      if (e.is_zero()) continue;
      out << "  " << title.substr(0, title.find(' ')) << "[" << rows[i] << (cols.empty() ? "" : ", " + cols[j]) << "] = ";
      out << text(e, latex) << "\n";
    }
}

}  // namespace

void show_plane(std::ostream& out, const Spec& spec, const PlaneEquations& eq, bool latex) {
  const Vehicle& v = eq.vehicle;
  std::vector<std::string> w = {"v1", "v2", "omega"}, wheels, taus;
  for (const auto& wh : v.wheels) {
    wheels.push_back(wh.name);
    taus.push_back("tau_" + wh.name);
  }
  out << "model " << spec.name << " (" << spec.file << "): plane, " << v.wheels.size() << " wheels\n";
  out << "quasi-velocity equations (Borisov et al. 2015, Eq. 2.3):  S zdot = X0(z) + G tau,  z = (v1, v2, omega)\n";
  out << "  xdot = " << ordered_text(eq.kinematics[0]) << "\n  ydot = " << ordered_text(eq.kinematics[1]) << "\n  phidot = " << ordered_text(eq.kinematics[2]) << "\n";
  out << "totals: m = " << ordered_text(tidy(v.mass)) << ", I_O = " << ordered_text(tidy(v.inertia_O)) << ", r_c = (" << ordered_text(tidy(v.com_x)) << ", "
      << ordered_text(tidy(v.com_y)) << ")\n";
  print_matrix(out, "S (reduced mass matrix)", eq.qv.S, w, w, latex);
  print_matrix(out, "X0 (drift)", eq.qv.X0, w, {}, latex);
  print_matrix(out, "G (input matrix, columns tau_<wheel>)", eq.qv.G, w, taus, latex);
  if (spec.platform.friction.present) {
    // The body friction joins X0 in the emitted models (docs/fit.md, "Body friction").
    const BodyFrictionSpec& f = spec.platform.friction;
    const std::vector<ex> Q = body_friction_forces({f.coulomb.value, f.viscous.value, f.yaw_coulomb.value, f.yaw_viscous.value,
                                                    f.eps.value, f.eps_yaw.value, tidy(v.com_x), tidy(v.com_y)},
                                                   {v.v1, v.v2, v.omega});
    print_matrix(out, "Q (body friction, platform.friction: S zdot = X0(z) + Q(z) + G tau)", GiNaC::matrix(3, 1, GiNaC::lst{Q[0], Q[1], Q[2]}), w, {}, latex);
  }
  print_matrix(out, "B (wheel rates rate = B z)", eq.qv.B, wheels, w, latex);
  out << "reactions (Borisov Eq. 2.2): lambda_<wheel> = sum_j L[wheel, j] zdot_j - tau_<wheel>\n";
  print_matrix(out, "L", eq.qv.L, wheels, w, latex);
  out << "energy T = " << ordered_text(tidy(eq.qv.energy)) << "\n";

  // Chaplygin's form (Zeidis & Zimmermann 2019, Eq. 22-25).
  const ChaplyginEquations ch = derive_chaplygin(spec, eq, spec.chaplygin_independent);
  std::vector<std::string> q;
  for (const auto& e : ch.qdot) q.push_back(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
  out << "\nChaplygin's equations: M* qddot + P_s(qdot) = Q, qdot = (";
  for (size_t k = 0; k < q.size(); ++k) out << (k ? ", " : "") << q[k];
  out << ")" << (spec.chaplygin_independent.empty() ? " (automatic choice)" : "") << "\n";
  out << "integrable relations:\n";
  for (const auto& [lhs, rhs] : ch.integrable) out << "  " << lhs << " = " << ordered_text(tidy(rhs)) << " + const\n";
  print_matrix(out, "M* (T* = qdot^T M* qdot / 2)", ch.Mstar, q, q, latex);
  for (size_t s = 0; s < ch.extra.size(); ++s) {
    out << "  P_" << s + 1 << " = ";
    out << text(GiNaC::factor(tidy(ch.extra[s])), latex) << "\n";
  }
  for (size_t s = 0; s < ch.forces.size(); ++s) out << "  Q_" << s + 1 << " = " << ordered_text(tidy(ch.forces[s])) << "\n";
}

}  // namespace omnigen
