#include "emit/plane_model.hpp"

#include "symbolic/symbols.hpp"

namespace omnigen::emit {

using GiNaC::ex;
using GiNaC::matrix;

std::vector<Named> plane_pose_info() {
  return {{"x", "m", "position of O, world"}, {"y", "m", "position of O, world"}, {"phi", "rad", "heading"}};
}

std::vector<Named> torque_info(const Vehicle& v) {
  std::vector<Named> u;
  for (const auto& w : v.wheels) u.push_back({"tau_" + w.name, "N m", "axle torque of wheel " + w.name});
  return u;
}

Model build_plane_model(const Spec& spec, const PlaneEquations& eq, const EmitOptions& options) {
  ModelBuilder b(spec, "quasi", options);
  const Vehicle& v = eq.vehicle;
  const std::vector<ex> inputs = eq.inputs();
  std::vector<Named> states = plane_pose_info();
  states.push_back({"v1", "m/s", "velocity of O, body x axis"});
  states.push_back({"v2", "m/s", "velocity of O, body y axis"});
  states.push_back({"omega", "rad/s", "yaw rate"});
  b.set_state(eq.state(), states);
  b.set_inputs(inputs, torque_info(v));

  // Prepared constants.
  const matrix S = b.hoist("S", b.folded(eq.qv.S), "reduced mass matrix S");
  const matrix Sinv = b.inverse("Sinv", S, "S");
  const matrix G = b.hoist("G", b.folded(eq.qv.G), "input matrix G");
  const matrix H = b.hoist("H", Sinv.mul(G), "S^-1 G");
  const matrix P = b.hoist("P", b.folded(eq.qv.P), "momentum map dT/dz = P z");
  const matrix B = b.hoist("B", b.folded(eq.qv.B), "wheel rates rate = B z");
  const matrix L = b.hoist("L", b.folded(eq.qv.L), "reaction map lambda = L zdot - tau");
  const matrix GGt = b.hoist("GGt", G.mul(G.transpose()), "G G^T");
  const matrix GGtinv = b.inverse("GGtinv", GGt, "G G^T");
  const matrix Gpinv = b.hoist("Gpinv", G.transpose().mul(GGtinv), "minimum-norm right inverse G^T (G G^T)^-1");
  b.finish_constants();

  // z = (v1, v2, omega); zdot = S^-1 K(z, P z) + H tau.
  const std::vector<ex> z = {v.v1, v.v2, v.omega};
  const matrix Pz = P.mul(column(z));
  const std::vector<ex> K = se2_algebra(v.v1, v.v2, v.omega).coadjoint(z, {Pz(0, 0), Pz(1, 0), Pz(2, 0)});
  const matrix zdot = Sinv.mul(column(K)).add(H.mul(column(inputs)));
  std::vector<ex> rhs = eq.kinematics;
  for (unsigned a = 0; a < 3; ++a) rhs.push_back(zdot(a, 0));
  b.add_dynamics_routines(rhs, "State derivative xdot = f(x, u) (Borisov Eq. 2.3 with the kinematics).");

  Model& m = b.model();
  const Argument ax = b.arg_x(), au = b.arg_u(), ac = b.arg_c();
  Routine r_rates = b.routine("wheel_rates", "Wheel spin rates rate_<wheel> = B z from the rolling constraints.",
                              {ax, ac, {"rates", true, "nw", "order of wheel_names"}}, {b.x(), b.c()});
  const matrix rates = B.mul(column(z));
  for (unsigned i = 0; i < rates.rows(); ++i) r_rates.outputs.push_back({"rates", static_cast<int>(i), rates(i, 0)});

  Routine r_react = b.routine("reactions", "Constraint torques on the wheel spins, Borisov Eq. 2.2: lambda = L zdot - tau (N m).",
                              {ax, au, ac, {"lambda", true, "nw", "order of wheel_names"}}, {b.x(), b.u(), b.c()});
  const matrix lam = L.mul(zdot).sub(column(inputs));
  for (unsigned i = 0; i < lam.rows(); ++i) r_react.outputs.push_back({"lambda", static_cast<int>(i), lam(i, 0)});

  Routine r_energy = b.routine("energy", "Kinetic energy of platform and wheels on the constraint, E[0] = z^T S z / 2 (J).",
                               {ax, ac, {"E", true, "1", "energy"}}, {b.x(), b.c()});
  ex E = 0;
  for (unsigned a = 0; a < 3; ++a)
    for (unsigned c = 0; c < 3; ++c) E += S(a, c) * z[a] * z[c];
  r_energy.outputs.push_back({"E", 0, E / 2});

  // inverse_dynamics: tau = G^+ (S zdot - K(z)); exact for n = 3, minimum-norm for n > 3.
  const std::vector<ex> acc = {sym("v1dot"), sym("v2dot"), sym("omegadot")};
  Routine r_inv = b.routine("inverse_dynamics",
                            "Axle torques that produce the body accelerations zdot = (v1dot, v2dot, omegadot) at state x; "
                            "for more than three wheels the minimum-norm solution (sum tau_i^2 minimal).",
                            {ax, {"zdot", false, "3", "desired (v1dot, v2dot, omegadot)"}, ac, {"u", true, "nu", "axle torques"}},
                            {b.x(), {"zdot", names_of(acc), "a_"}, b.c()});
  const matrix tau = Gpinv.mul(S.mul(column(acc)).sub(column(K)));
  for (unsigned i = 0; i < tau.rows(); ++i) r_inv.outputs.push_back({"u", static_cast<int>(i), tau(i, 0)});

  m.routines.insert(m.routines.end(), {r_rates, r_react, r_energy, r_inv});
  m.summary =
      "Quasi-velocity equations (Borisov, Kilin, Mamaev 2015, Eq. 2.3) derived from the kinetic energy and the "
      "rolling constraints: S zdot = X0(z) + G tau with z = (v1, v2, omega), plus xdot = v1 cos phi - v2 sin phi, "
      "ydot = v1 sin phi + v2 cos phi, phidot = omega. S, G and everything else that depends only on the "
      "parameters is computed once by prepare().";
  return m;
}

}  // namespace omnigen::emit
