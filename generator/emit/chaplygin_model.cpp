#include "emit/chaplygin_model.hpp"

#include "emit/contact_routines.hpp"
#include "emit/plane_model.hpp"
#include "symbolic/polynomial.hpp"
#include "symbolic/symbols.hpp"

namespace omnigen::emit {

using GiNaC::ex;
using GiNaC::matrix;

Model build_chaplygin_model(const Spec& spec, const PlaneEquations& eq, const std::string& kind,
                            const std::vector<std::string>& names, const EmitOptions& options) {
  ModelBuilder b(spec, kind, options);
  const Vehicle& v = eq.vehicle;
  const size_t n = v.wheels.size();
  // Constants for the maps: B (rows of the independent wheels, or all), P = B_I^-1 or (B^T B)^-1 B^T, W.
  const matrix Mfull = b.hoist("M", b.folded(eq.qv.M), "unconstrained kinetic energy T = (z, rates)^T M (z, rates) / 2");
  const matrix B = b.hoist("B", b.folded(eq.qv.B), "wheel rates rate = B z");
  std::vector<size_t> ind;
  std::vector<ex> q, qdot;
  matrix P, W;
  if (kind == "chaplygin") {
    ind = resolve_independent(spec, eq, names);
    matrix BI(3, 3);
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned j = 0; j < 3; ++j) BI(r, j) = B(static_cast<unsigned>(ind[r]), j);
    P = b.inverse("P", BI, "rows of B for the independent wheels");
    W = b.hoist("W", B.mul(P), "all wheel rates = W qdot");
  } else {
    for (size_t i = 0; i < n; ++i) ind.push_back(i);
    const matrix BtBinv = b.inverse("BtBinv", b.hoist("BtB", B.transpose().mul(B), "B^T B"), "B^T B");
    P = b.hoist("P", BtBinv.mul(B.transpose()), "pseudo-inverse B^+ = (B^T B)^-1 B^T");
    W = matrix(static_cast<unsigned>(n), static_cast<unsigned>(n));
    for (unsigned i = 0; i < n; ++i) W(i, i) = 1;
  }
  for (size_t k : ind) {
    q.push_back(v.wheels[k].angle);
    qdot.push_back(v.wheels[k].rate);
  }
  const ChaplyginEquations ch = chaplygin_equations(eq, Mfull, P, W, ind, q, qdot, kind, kind != "pseudoinverse");
  const size_t m = ch.qdot.size();
  std::vector<ex> state = {v.x, v.y, v.phi};
  std::vector<Named> info = plane_pose_info();
  for (size_t k = 0; k < m; ++k) {
    state.push_back(ch.qdot[k]);
    info.push_back({GiNaC::ex_to<GiNaC::symbol>(ch.qdot[k]).get_name(), "rad/s",
                    "spin rate of wheel " + v.wheels[ch.independent[k]].name + " (independent)"});
  }
  b.set_state(state, info);
  for (const auto& w : spec.wheels)
    if (w.friction.present || w.actuator.type != "torque")
      throw UserError(w.pos, "wheels", "wheel '" + w.name + "' has friction or an actuator: these are supported by the quasi formalism only (use --formalism quasi)");
  b.set_inputs(eq.inputs(), torque_info(v));

  const matrix Ms = b.hoist("Mstar", ch.Mstar, "kinetic energy T* = qdot^T Mstar qdot / 2");
  const matrix Minv = b.inverse("Minv", Ms, "Mstar");
  const matrix H = b.hoist("H", Minv.mul(W.transpose()), "Mstar^-1 W^T (torques to accelerations)");
  std::vector<matrix> E;  // P_s = qdot^T E_s qdot / 2
  for (size_t s = 0; s < m; ++s) {
    const std::string k = std::to_string(s);
    std::string name = "E", doc = "nonholonomic term P_";  // appended, not concatenated: g++ 12 -Wrestrict false positive
    name.append(k);
    doc.append(k).append(" = qdot^T E qdot / 2");
    E.push_back(b.hoist(name, quadratic_form(ch.extra[s], ch.qdot), doc));
  }
  // Reactions (exact model only): the motion is the quasi-velocity model's, z = P qdot with P constant, so its
  // constraint torques are lambda = L P qddot - tau (Borisov Eq. 2.2). The pseudo-inverse model, Lagrange's
  // equations in independent wheel angles, has no constraint multipliers.
  const bool exact = ch.kind == "chaplygin";
  matrix LPH(1, 1), LPMinv(1, 1);  // lambda = L P (H tau - Minv P_s) - tau, the products prepared
  if (exact) {
    const matrix LP = b.hoist("LP", b.folded(eq.qv.L).mul(P), "reaction map lambda = L P qddot - tau (L of Borisov Eq. 2.2)");
    LPH = b.hoist("LPH", LP.mul(H), "L P Mstar^-1 W^T (torques to reactions, with -tau)");
    LPMinv = b.hoist("LPMinv", LP.mul(Minv), "L P Mstar^-1 (nonholonomic terms to reactions)");
  }
  // Inverse dynamics: W^T tau = M* qddot + P_s; minimum norm tau = W (W^T W)^-1 (M* qddot + P_s), which for the exact
  // model is the quasi-velocity model's minimum-norm torque (W^T = P^T G with P invertible: same solution set).
  matrix Wpinv = W;
  if (ch.kind == "chaplygin") {
    const matrix WtWinv = b.inverse("WtWinv", b.hoist("WtW", W.transpose().mul(W), "W^T W"), "W^T W");
    Wpinv = b.hoist("Wpinv", W.mul(WtWinv), "minimum-norm inverse W (W^T W)^-1 of W^T");
  }
  // Contact forces and normal loads (exact model only): the quasi-velocity header's formulas along this motion.
  ContactConstants contact;
  if (exact) contact = hoist_contact_constants(b, spec);
  // Body friction: generalised forces Q(z) on z = P qdot; on qdot they are P^T Q (the same virtual power).
  const bool body = spec.platform.friction.present;
  const matrix qd = column(ch.qdot);
  const matrix z = P.mul(qd);
  // With Vc = C P (the centre of mass's velocity v_c = Vc qdot) and Wz = P's yaw row, P^T Q = Vc^T F + Wz^T M.
  matrix Vt(1, 1), MinvVt(1, 1), LPMinvVt(1, 1), load(3, 1);  // Vt = [Vc; Wz]^T, load = (F_x, F_y, M)
  if (body) {
    const BodyFrictionCoefficients k = body_friction_coefficients(b, spec, v);
    const matrix C = {{ex(1), ex(0), -k.com_y}, {ex(0), ex(1), k.com_x}, {ex(0), ex(0), ex(1)}};
    const matrix V = b.hoist("Vc", C.mul(P), "velocity of the centre of mass and yaw rate (v_c, omega) = Vc qdot");
    Vt = V.transpose();
    const matrix vq = V.mul(qd);
    const BodyFrictionLoad f = body_friction_load(k, vq(0, 0), vq(1, 0), vq(2, 0));
    load = column({f.fx, f.fy, f.moment});
    MinvVt = b.hoist("MinvVct", Minv.mul(Vt), "Mstar^-1 Vc^T (body forces to accelerations)");
    if (exact) LPMinvVt = b.hoist("LPMinvVct", LPMinv.mul(Vt), "L P Mstar^-1 Vc^T (body forces to reactions)");
  }
  b.finish_constants();

  const ex c = GiNaC::cos(v.phi), s = GiNaC::sin(v.phi);
  std::vector<ex> rhs = {c * z(0, 0) - s * z(1, 0), s * z(0, 0) + c * z(1, 0), z(2, 0)};
  matrix extra(static_cast<unsigned>(m), 1);
  matrix extra_shared(static_cast<unsigned>(m), 1);  // P_s by name: every row of qddot uses all of them
  std::vector<ModelBuilder::Intermediate> shared;
  for (unsigned k = 0; k < m; ++k) {
    extra(k, 0) = qd.transpose().mul(E[k]).mul(qd)(0, 0) / 2;
    extra_shared(k, 0) = sym("Ps_" + std::to_string(k));
    shared.push_back({extra_shared(k, 0), extra(k, 0)});
  }
  matrix qdd = H.mul(column(eq.inputs())).sub(Minv.mul(extra_shared));
  matrix qdd_full = H.mul(column(eq.inputs())).sub(Minv.mul(extra));  // for the routines without the P_s locals
  if (body) {
    qdd = qdd.add(MinvVt.mul(load));
    qdd_full = qdd_full.add(MinvVt.mul(load));
  }
  for (unsigned k = 0; k < m; ++k) rhs.push_back(qdd(k, 0));
  b.add_dynamics_routines(rhs,
                          ch.kind == "chaplygin"
                              ? "State derivative: Chaplygin's equations M* qddot + P_s = Q (Zeidis & Zimmermann 2019, Eq. 22-25)."
                              : "State derivative of the pseudo-inverse model (Zeidis & Zimmermann 2019, Eq. 36 with 41 or 55).",
                          shared);

  Model& mo = b.model();
  Routine r_rates = b.routine("wheel_rates", "Spin rates of all wheels, W qdot.", {b.arg_x(), b.arg_c(), {"rates", true, "nw", "order of wheel_names"}},
                              {b.x(), b.c()});
  const matrix rates = W.mul(qd);
  for (unsigned i = 0; i < rates.rows(); ++i) r_rates.outputs.push_back({"rates", static_cast<int>(i), rates(i, 0)});
  Routine r_body = b.routine("body_velocity", "Body velocities (v1, v2, omega) = P qdot.", {b.arg_x(), b.arg_c(), {"z", true, "3", "v1, v2, omega"}},
                             {b.x(), b.c()});
  for (unsigned i = 0; i < 3; ++i) r_body.outputs.push_back({"z", static_cast<int>(i), z(i, 0)});
  Routine r_energy = b.routine("energy", "Kinetic energy T* = qdot^T M* qdot / 2 (J).", {b.arg_x(), b.arg_c(), {"E", true, "1", "energy"}},
                               {b.x(), b.c()});
  r_energy.outputs.push_back({"E", 0, qd.transpose().mul(Ms).mul(qd)(0, 0) / 2});
  mo.routines.insert(mo.routines.end(), {r_rates, r_body, r_energy});
  if (exact) {
    Routine r_react = b.routine("reactions",
                                "Constraint torques on the wheel spins, Borisov Eq. 2.2 along this motion: lambda = L P qddot - tau (N m); "
                                "equal to the quasi-velocity header's at the same state and torques.",
                                {b.arg_x(), b.arg_u(), b.arg_c(), {"lambda", true, "nw", "order of wheel_names"}}, {b.x(), b.u(), b.c()});
    matrix lam = LPH.mul(column(eq.inputs())).sub(LPMinv.mul(extra)).sub(column(eq.inputs()));
    if (body) lam = lam.add(LPMinvVt.mul(load));
    for (unsigned i = 0; i < lam.rows(); ++i) r_react.outputs.push_back({"lambda", static_cast<int>(i), lam(i, 0)});
    mo.routines.push_back(r_react);
    // The ground forces follow from these reactions and the loads from the body motion z = P qdot, zdot = P qddot
    // (docs/contact.md): the same forces as the quasi-velocity header's along the same motion.
    const std::vector<Routine> contact_rs =
        contact_routines(b, spec, contact, {{z(0, 0), z(1, 0), z(2, 0)}, P.mul(qdd_full), B, rates, lam});
    mo.routines.insert(mo.routines.end(), contact_rs.begin(), contact_rs.end());
  }
  std::vector<ex> acc;
  std::vector<std::string> acc_names;
  for (size_t k = 0; k < m; ++k) acc.push_back(sym(GiNaC::ex_to<GiNaC::symbol>(ch.qdot[k]).get_name() + "dot"));
  Routine r_inv = b.routine("inverse_dynamics",
                            std::string("Axle torques that produce the accelerations qddot of the state's wheel rates at state x") +
                                (exact ? "; for more than three wheels the minimum-norm solution (sum tau_i^2 minimal), the quasi-velocity "
                                         "header's torques for the same body accelerations (v1dot, v2dot, omegadot) = P qddot."
                                       : " (exact: one torque per wheel angle)."),
                            {b.arg_x(), {"zdot", false, std::to_string(m), "desired qddot, order of the state's wheel rates"}, b.arg_c(),
                             {"u", true, "nu", "axle torques"}},
                            {b.x(), {"zdot", names_of(acc), "a_"}, b.c()});
  matrix generalised = Ms.mul(column(acc)).add(extra);  // = W^T tau (+ P^T Q with body friction)
  if (body) generalised = generalised.sub(Vt.mul(load));
  const matrix tau = Wpinv.mul(generalised);
  for (unsigned i = 0; i < tau.rows(); ++i) r_inv.outputs.push_back({"u", static_cast<int>(i), tau(i, 0)});
  mo.routines.push_back(r_inv);
  std::string ind_names;
  for (size_t k : ch.independent) ind_names += (ind_names.empty() ? "" : ", ") + v.wheels[k].name;
  mo.summary = ch.kind == "chaplygin"
                   ? "Chaplygin's equations (Zeidis & Zimmermann 2019, Eq. 22-25) with the angles of " + ind_names +
                         " as independent coordinates: M* qddot + P_s(qdot) = W^T tau; phi and the other wheel angles are "
                         "integrable, xdot and ydot are the nonholonomic constraints."
                   : std::string("The pseudo-inverse model of robotics papers (Zeidis & Zimmermann 2019, Eq. 31-36): ") +
                         "z = B^+ rates, all wheel angles independent, " +
                         (ch.kind == "pseudoinverse_nh" ? "with the nonholonomic terms P_s of Eq. 51 (Eq. 55-56)."
                                                        : "Lagrange's equations of the second kind (Eq. 40-43).");
  return mo;
}

}  // namespace omnigen::emit
