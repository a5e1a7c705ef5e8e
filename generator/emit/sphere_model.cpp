#include "emit/sphere_model.hpp"

#include "emit/contact_routines.hpp"
#include "emit/drive_torques.hpp"
#include "symbolic/body_friction.hpp"
#include "symbolic/symbols.hpp"

namespace omnigen::emit {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

matrix cross(const matrix& a, const matrix& b) {
  matrix c(3, 1);
  c(0, 0) = a(1, 0) * b(2, 0) - a(2, 0) * b(1, 0);
  c(1, 0) = a(2, 0) * b(0, 0) - a(0, 0) * b(2, 0);
  c(2, 0) = a(0, 0) * b(1, 0) - a(1, 0) * b(0, 0);
  return c;
}

ex dot(const matrix& a, const matrix& b) { return a(0, 0) * b(0, 0) + a(1, 0) * b(1, 0) + a(2, 0) * b(2, 0); }

// The body friction (platform.friction or vehicle.friction; docs/sphere.md, "Body friction") at omega: the plane's
// law at the whole vehicle's centre of mass r_c = (m r0) / m, the moment about the unit radius n = r_c / |r_c|
// through it. The coefficients, r_c and n are prepared constants.
SphereBodyFriction hoisted_body_friction(ModelBuilder& b, const BodyFrictionSpec& f, const SphereVehicle& v, const std::vector<ex>& w) {
  auto coefficient = [&](const std::string& what, const ex& value, const std::string& doc) {
    const ex e = GiNaC::expand(value.subs(b.fold()));
    return GiNaC::is_a<GiNaC::numeric>(e) ? e : b.constant("body_" + what, e, doc);
  };
  BodyFrictionCoefficients k{coefficient("coulomb", f.coulomb.value, "Coulomb friction force of the body (N)"),
                             coefficient("viscous", f.viscous.value, "viscous friction of the body (N s/m)"),
                             coefficient("yaw_coulomb", f.yaw_coulomb.value, "Coulomb friction moment of the body about n (N m)"),
                             coefficient("yaw_viscous", f.yaw_viscous.value, "viscous friction of the body about n (N m s)"),
                             coefficient("eps", f.eps.value, "Coulomb smoothing speed of the body (m/s)"),
                             coefficient("eps_yaw", f.eps_yaw.value, "Coulomb smoothing turn rate of the body about n (rad/s)"),
                             0, 0};
  matrix com(3, 1);
  for (unsigned a = 0; a < 3; ++a) com(a, 0) = v.moment[a] / v.mass;
  const matrix rc = b.hoist("body_com", b.folded(com), "centre of mass r_c of the whole vehicle, body axes (m)");
  const ex len = GiNaC::sqrt(rc(0, 0) * rc(0, 0) + rc(1, 0) * rc(1, 0) + rc(2, 0) * rc(2, 0));
  matrix unit(3, 1);
  for (unsigned a = 0; a < 3; ++a) unit(a, 0) = rc(a, 0) / len;
  const matrix n = b.hoist("body_normal", unit, "unit radius n = r_c / |r_c| through the centre of mass (the body friction's normal)");
  return sphere_body_friction(k, {rc(0, 0), rc(1, 0), rc(2, 0)}, {n(0, 0), n(1, 0), n(2, 0)}, w);
}

}  // namespace

Model build_sphere_model(const Spec& spec, const EmitOptions& options) {
  ModelBuilder b(spec, "quasi", options);
  // Each component of a wheel vector that depends on parameters is a prepared constant c_<r|n|alpha>_<wheel>_<k>:
  // written out, the square roots and normalisations of a symbolic geometry multiply through I-hat, J-hat and G
  // and their parameter derivatives (a 3-wheel layout with every number a parameter did not finish in minutes).
  const auto prepared = [&b](const std::string& what, const Ex3& v) {
    Ex3 out;
    for (int k = 0; k < 3; ++k) {
      const ex e = GiNaC::expand(v[static_cast<size_t>(k)].subs(b.fold()));
      const bool simple = GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e);
      out[static_cast<size_t>(k)] = simple ? e : b.constant(what + "_" + std::to_string(k), e, what + "[" + std::to_string(k) + "] (wheel geometry, body frame; b: rolling constraint rate + (b, omega) = 0)");
    }
    return out;
  };
  // So are the constraint coefficients b_i (f_i = rate_i + (b_i, omega)): I-hat, J-hat and G are then polynomials
  // in them, not in the geometry's quotients.
  const SphereEquations eq = derive_sphere(build_sphere_vehicle(sphere_geometry(spec, prepared), prepared));
  const SphereVehicle& v = eq.vehicle;
  // Inputs: the axle torques, or what the wheels' actuators take (current, voltage, PWM), as on the plane.
  std::vector<std::string> wheel_names;
  std::vector<AxleTorqueLaw> laws;
  for (const auto& w : spec.sphere().wheels) wheel_names.push_back(w.name), laws.push_back(axle_torque_law(w));
  const Drives drives = drives_of(wheel_names, laws);
  const std::vector<ex>& inputs = drives.inputs;
  std::vector<Named> states;
  for (int k = 1; k <= 3; ++k)
    states.push_back({std::string("omega") + std::to_string(k), "rad/s", std::string("angular velocity of the vehicle about the sphere's centre, body axis ") + std::to_string(k)});
  for (int k = 1; k <= 3; ++k)
    states.push_back({std::string("gamma") + std::to_string(k), "1", std::string("unit upward vertical in body axes, component ") + std::to_string(k)});
  std::vector<ex> state = eq.state();
  const std::vector<ex> q = {sym("q0"), sym("q1"), sym("q2"), sym("q3")};
  if (spec.sphere().quaternion) {
    for (int k = 0; k < 4; ++k) {
      state.push_back(q[static_cast<size_t>(k)]);
      std::string name = "q", doc = "unit quaternion of the orientation (body to world), ";
      name.append(std::to_string(k));
      doc.append(k == 0 ? "scalar part" : "vector part ").append(k == 0 ? "" : std::to_string(k));
      states.push_back({name, "1", doc});
    }
  }
  b.set_state(state, states);
  b.set_inputs(inputs, drives.info);
  for (const auto& w : v.wheels) b.model().wheels.push_back(w.geo.name);

  // Prepared constants.
  const matrix S = b.hoist("Ihat", b.folded(eq.qv.S), "I-hat of Eq. 5.2 (the reduced inertia, S)");
  const matrix Sinv = b.inverse("Ihatinv", S, "I-hat");
  const matrix P = b.hoist("Jhat", b.folded(eq.qv.P), "J-hat of Eq. 5.2 (momentum dT/domega = J-hat omega)");
  const matrix G = b.hoist("G", b.folded(eq.qv.G), "input matrix G = -(rho_i / (s_i h_i))");
  const matrix H = b.hoist("H", Sinv.mul(G), "I-hat^-1 G");
  const matrix B = b.hoist("B", b.folded(eq.qv.B), "wheel rates rate = B omega");
  const matrix L = b.hoist("L", b.folded(eq.qv.L), "reaction map lambda = L omegadot - tau");
  matrix gm_raw(3, 1);
  for (unsigned k = 0; k < 3; ++k) gm_raw(k, 0) = v.g * v.moment[k];
  const matrix gm = b.hoist("gmr0", b.folded(gm_raw), "g m r0 (gravity times the first moment about the centre)");
  // Where each wheel touches the sphere, seen from its centre: the unit vector r_i / |r_i| (body frame).
  matrix dirs(3, static_cast<unsigned>(v.wheels.size()));
  for (unsigned i = 0; i < dirs.cols(); ++i) {
    const Ex3& r = v.wheels[i].geo.r;
    const ex len = GiNaC::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    for (unsigned k = 0; k < 3; ++k) dirs(k, i) = r[k] / len;
  }
  const matrix D = b.hoist("d", dirs, "contact directions r_i / |r_i| (column i, body frame)");
  // G G^T has an inverse only for a controllable layout (rank G = 3); otherwise there is no inverse_dynamics.
  const bool drivable = spec.controllable && G.cols() >= 3;
  const matrix Gpinv = drivable ? b.input_right_inverse(G) : matrix();
  const std::vector<ex> w = {v.omega[0], v.omega[1], v.omega[2]};
  const matrix wc = column(w);
  const matrix rates = B.mul(wc);
  // Axle torques from the inputs and the wheel rates (actuator and friction law; its coefficients are constants).
  const std::vector<ex> axle = axle_torques(b, drives, rates);
  const BodyFrictionSpec& friction = spec.sphere().friction;
  SphereBodyFriction body;
  if (friction.present) body = hoisted_body_friction(b, friction, v, w);
  const SphereContactConstants contact = hoist_sphere_contact_constants(b, spec, v, D);
  b.finish_constants();

  const matrix gam = column({v.gamma[0], v.gamma[1], v.gamma[2]});
  const matrix Pw = P.mul(wc);
  std::vector<ex> K = so3_algebra(w[0], w[1], w[2]).coadjoint(w, {Pw(0, 0), Pw(1, 0), Pw(2, 0)});
  if (friction.present)
    for (unsigned a = 0; a < 3; ++a) K[a] += body.Q[a];  // the body friction joins the drift, as on the plane
  const matrix drift = column(K).sub(cross(gm, gam));  // J-hat omega x omega (+ Q_body) - g m r0 x gamma
  const matrix wdot = Sinv.mul(drift).add(H.mul(column(axle)));
  std::vector<ex> rhs;
  for (unsigned a = 0; a < 3; ++a) rhs.push_back(wdot(a, 0));
  for (const auto& e : eq.poisson) rhs.push_back(e);
  if (spec.sphere().quaternion) {
    // qdot = q (x) (0, omega) / 2 with omega in body axes; then gamma = R(q)^T e_z along the motion.
    rhs.push_back(-(q[1] * w[0] + q[2] * w[1] + q[3] * w[2]) / 2);
    rhs.push_back((q[0] * w[0] + q[2] * w[2] - q[3] * w[1]) / 2);
    rhs.push_back((q[0] * w[1] + q[3] * w[0] - q[1] * w[2]) / 2);
    rhs.push_back((q[0] * w[2] + q[1] * w[1] - q[2] * w[0]) / 2);
  }
  b.add_dynamics_routines(rhs, std::string("State derivative: I-hat omegadot = J-hat omega x omega - g m r0 x gamma + G tau (Borisov Eq. 5.2)") +
                               (friction.present ? " + Q_body(omega) (the body friction: r_c x F_c + M n, docs/sphere.md)" : "") +
                               ", gammadot = gamma x omega" + (spec.sphere().quaternion ? ", qdot = q (x) (0, omega) / 2." : "."));

  Model& m = b.model();
  const Argument ax = b.arg_x(), au = b.arg_u(), ac = b.arg_c();
  Routine r_rates = b.routine("wheel_rates", "Wheel spin rates rate_<wheel> = B omega from the rolling constraints.",
                              {ax, ac, {"rates", true, "nw", "order of wheel_names"}}, {b.x(), b.c()});
  for (unsigned i = 0; i < rates.rows(); ++i) r_rates.outputs.push_back({"rates", static_cast<int>(i), rates(i, 0)});

  Routine r_react = b.routine("reactions", "Constraint torques on the wheel spins: lambda = L omegadot - tau_axle (N m).",
                              {ax, au, ac, {"lambda", true, "nw", "order of wheel_names"}}, {b.x(), b.u(), b.c()});
  const matrix lam = L.mul(wdot).sub(column(axle));
  for (unsigned i = 0; i < lam.rows(); ++i) r_react.outputs.push_back({"lambda", static_cast<int>(i), lam(i, 0)});

  ex E = 0;
  for (unsigned a = 0; a < 3; ++a)
    for (unsigned c = 0; c < 3; ++c) E += S(a, c) * w[a] * w[c];
  E = E / 2;
  const ex U = dot(gm, gam);
  Routine r_energy = b.routine("energy", "Kinetic energy on the constraint, Borisov's E = (I-hat omega, omega) / 2 (J).",
                               {ax, ac, {"E", true, "1", "energy"}}, {b.x(), b.c()});
  r_energy.outputs.push_back({"E", 0, E});
  // With axle friction or motor damping the axle torque is not zero at zero input: E + U then decreases.
  bool damped = false;
  for (const auto& law : laws) damped = damped || !law.damping.is_zero() || !law.coulomb.is_zero();
  std::string balance = damped ? "; d(E + U)/dt = sum tau_axle_i rate_i (the axle friction and motor damping dissipate: "
                                 "E + U is not conserved at zero input)."
                               : "; E + U is conserved without torques.";
  if (friction.present)
    balance = "; d(E + U)/dt = sum tau_axle_i rate_i + (F_c, v_c) + M (omega, n) (the body friction dissipates: E + U is not "
              "conserved at zero input).";
  Routine r_pot = b.routine("potential_energy", "Potential energy in gravity, U = g m (r0, gamma) (J)" + balance,
                            {ax, ac, {"U", true, "1", "potential energy"}}, {b.x(), b.c()});
  r_pot.outputs.push_back({"U", 0, U});
  const matrix Sw = S.mul(wc);
  Routine r_int = b.routine("integrals",
                            "F[0] = F0 = (gamma, gamma); F[1] = F1 = (I-hat omega, J-hat omega) (an integral only if g = 0 and "
                            "I-hat, J-hat commute, J-hat symmetric; see omnigen check); F[2] = E + U.",
                            {ax, ac, {"F", true, "3", "F0, F1, E + U"}}, {b.x(), b.c()});
  r_int.outputs.push_back({"F", 0, dot(gam, gam)});
  r_int.outputs.push_back({"F", 1, dot(Sw, Pw)});
  r_int.outputs.push_back({"F", 2, E + U});

  const std::vector<ex> acc = {sym("omega1dot"), sym("omega2dot"), sym("omega3dot")};
  Routine r_inv = b.routine("inverse_dynamics",
                            "Inputs that produce the angular acceleration zdot = omegadot at state x (with an actuator or friction: the input "
                            "whose axle torque is the required one); for more than three wheels the minimum-norm axle torques.",
                            {ax, {"zdot", false, "3", "desired (omega1dot, omega2dot, omega3dot)"}, ac, {"u", true, "nu", "inputs, order of input_names"}},
                            {b.x(), {"zdot", names_of(acc), "a_"}, b.c()});
  if (drivable) {
    const matrix tau = Gpinv.mul(S.mul(column(acc)).sub(drift));
    for (unsigned i = 0; i < tau.rows(); ++i)
      r_inv.outputs.push_back({"u", static_cast<int>(i), input_for_torque(drives, i, axle[i], tau(i, 0))});
  }

  Routine r_dir = b.routine("contact_directions",
                             "Unit vector from the sphere's centre to each wheel's contact point, body frame: d[3 i + k] = "
                             "component k of r_i / |r_i| (the contact on the sphere is R d_i; rotated by the orientation it is "
                             "the point of the sphere the wheel touches).",
                             {ac, {"d", true, "3*nw", "row i: wheel i (order of wheel_names)"}}, {b.c()});
  for (unsigned i = 0; i < D.cols(); ++i)
    for (unsigned k = 0; k < 3; ++k) r_dir.outputs.push_back({"d", static_cast<int>(3 * i + k), D(k, i)});

  m.routines.insert(m.routines.end(), {r_rates, r_react, r_energy, r_pot, r_int});
  if (drivable) m.routines.push_back(r_inv);
  m.routines.push_back(r_dir);
  // Ground forces and normal loads (docs/contact.md, "On a sphere"), from the reactions and the linear momentum.
  std::vector<ex> body_force;
  if (friction.present) body_force.assign(body.force.begin(), body.force.end());
  const std::vector<Routine> contact_rs =
      sphere_contact_routines(b, spec, contact, {w, {v.gamma[0], v.gamma[1], v.gamma[2]}, wdot, L, axle, body_force});
  m.routines.insert(m.routines.end(), contact_rs.begin(), contact_rs.end());
  m.summary =
      std::string("Vehicle on a sphere (") + (v.inside ? "inside" : "outside") +
      "; Borisov, Kilin, Mamaev 2015, Sec. 5): quasi-velocity equations on SO(3) derived from the kinetic energy (5.1) "
      "and the rolling constraints, I-hat omegadot + omega x J-hat omega = G tau - g m r0 x gamma (Eq. 5.2) with "
      "gammadot = gamma x omega. I-hat, J-hat, G and everything else that depends only on the parameters is computed "
      "once by prepare().";
  return m;
}

}  // namespace omnigen::emit
