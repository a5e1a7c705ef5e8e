#include "emit/plane_model.hpp"

#include "emit/contact_routines.hpp"

#include "formalism/regressor.hpp"
#include "emit/drive_torques.hpp"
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

BodyFrictionCoefficients body_friction_coefficients(ModelBuilder& b, const Spec& spec, const Vehicle& v) {
  const BodyFrictionSpec& f = spec.platform.friction;
  auto coefficient = [&](const std::string& what, const ex& value, const std::string& doc) {
    const ex e = GiNaC::normal(GiNaC::expand(value.subs(b.fold())));
    return GiNaC::is_a<GiNaC::numeric>(e) ? e : b.constant("body_" + what, e, doc);
  };
  return {
      coefficient("coulomb", f.coulomb.value, "Coulomb friction force of the body (N)"),
      coefficient("viscous", f.viscous.value, "viscous friction of the body (N s/m)"),
      coefficient("yaw_coulomb", f.yaw_coulomb.value, "Coulomb friction moment of the body about z (N m)"),
      coefficient("yaw_viscous", f.yaw_viscous.value, "viscous friction of the body about z (N m s)"),
      coefficient("eps", f.eps.value, "Coulomb smoothing speed of the body (m/s)"),
      coefficient("eps_yaw", f.eps_yaw.value, "Coulomb smoothing yaw rate of the body (rad/s)"),
      coefficient("com_x", v.com_x, "centre of mass of the whole vehicle, body x (m)"),
      coefficient("com_y", v.com_y, "centre of mass of the whole vehicle, body y (m)")};
}

Model build_plane_model(const Spec& spec, const PlaneEquations& eq, const EmitOptions& options) {
  ModelBuilder b(spec, "quasi", options);
  const Vehicle& v = eq.vehicle;
  // Inputs: the axle torques, or what the spec's actuators take (current, voltage, PWM).
  std::vector<std::string> wheel_names;
  std::vector<AxleTorqueLaw> laws;
  for (const auto& w : spec.wheels) wheel_names.push_back(w.name), laws.push_back(axle_torque_law(w));
  const Drives drives = drives_of(wheel_names, laws);
  const std::vector<ex>& inputs = drives.inputs;
  std::vector<Named> states = plane_pose_info();
  states.push_back({"v1", "m/s", "velocity of O, body x axis"});
  states.push_back({"v2", "m/s", "velocity of O, body y axis"});
  states.push_back({"omega", "rad/s", "yaw rate"});
  b.set_state(eq.state(), states);
  b.set_inputs(inputs, drives.info);

  // Prepared constants.
  const matrix S = b.hoist("S", b.folded(eq.qv.S), "reduced mass matrix S");
  const matrix Sinv = b.inverse("Sinv", S, "S");
  const matrix G = b.hoist("G", b.folded(eq.qv.G), "input matrix G");
  const matrix H = b.hoist("H", Sinv.mul(G), "S^-1 G");
  const matrix P = b.hoist("P", b.folded(eq.qv.P), "momentum map dT/dz = P z");
  const matrix B = b.hoist("B", b.folded(eq.qv.B), "wheel rates rate = B z");
  const matrix L = b.hoist("L", b.folded(eq.qv.L), "reaction map lambda = L zdot - tau");
  // G G^T has an inverse only for a controllable layout (rank G = 3); otherwise there is no inverse_dynamics.
  const bool drivable = spec.controllable && G.cols() >= 3;
  const matrix Gpinv = drivable ? b.input_right_inverse(G) : matrix();
  // Axle torques from inputs and wheel rates (actuator and friction law; its coefficients are constants).
  const std::vector<ex> z = {v.v1, v.v2, v.omega};
  const matrix rates = B.mul(column(z));
  const std::vector<ex> axle = axle_torques(b, drives, rates);
  std::vector<ex> body;
  if (spec.platform.friction.present) body = body_friction_forces(body_friction_coefficients(b, spec, v), z);
  const ContactConstants contact = hoist_contact_constants(b, spec);
  b.finish_constants();

  // zdot = S^-1 (K(z, P z) + Q_body(z)) + H tau.
  const matrix Pz = P.mul(column(z));
  std::vector<ex> K = se2_algebra(v.v1, v.v2, v.omega).coadjoint(z, {Pz(0, 0), Pz(1, 0), Pz(2, 0)});
  if (spec.platform.friction.present)
    for (unsigned a = 0; a < 3; ++a) K[a] += body[a];  // the body friction joins the drift (X0 of Borisov Eq. 2.3)
  const matrix zdot = Sinv.mul(column(K)).add(H.mul(column(axle)));
  std::vector<ex> rhs = eq.kinematics;
  for (unsigned a = 0; a < 3; ++a) rhs.push_back(zdot(a, 0));
  b.add_dynamics_routines(rhs, "State derivative xdot = f(x, u) (Borisov Eq. 2.3 with the kinematics).");

  Model& m = b.model();
  const Argument ax = b.arg_x(), au = b.arg_u(), ac = b.arg_c();
  Routine r_rates = b.routine("wheel_rates", "Wheel spin rates rate_<wheel> = B z from the rolling constraints.",
                              {ax, ac, {"rates", true, "nw", "order of wheel_names"}}, {b.x(), b.c()});
  for (unsigned i = 0; i < rates.rows(); ++i) r_rates.outputs.push_back({"rates", static_cast<int>(i), rates(i, 0)});

  Routine r_react = b.routine("reactions", "Constraint torques on the wheel spins, Borisov Eq. 2.2: lambda = L zdot - tau (N m).",
                              {ax, au, ac, {"lambda", true, "nw", "order of wheel_names"}}, {b.x(), b.u(), b.c()});
  // lambda in the named body accelerations acc_* (locals of each routine that uses it): written out, every
  // lambda_i holds every torque (a 64-wheel ring's reactions were O(n^2) terms); named, it is L_i . acc - tau_i.
  matrix acc_named(3, 1);
  for (unsigned a = 0; a < 3; ++a) {
    acc_named(a, 0) = sym(kBodyAccelerationNames[a]);
    r_react.locals.emplace_back(kBodyAccelerationNames[a], zdot(a, 0));
  }
  const matrix lam = L.mul(acc_named).sub(column(axle));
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
  if (drivable) {
    const matrix tau = Gpinv.mul(S.mul(column(acc)).sub(column(K)));
    for (unsigned i = 0; i < tau.rows(); ++i) {
      // With an actuator or friction: solve tau_axle(u, rate) = tau for u (the law is affine in u).
      r_inv.outputs.push_back({"u", static_cast<int>(i), input_for_torque(drives, i, axle[i], tau(i, 0))});
    }
  }

  // The regressor: S zdot - X0 - G tau_axle = Y theta - bu, linear in theta (masses, inertias, friction).
  const Regressor reg = derive_regressor(spec, eq, b.fold());
  const int nt = static_cast<int>(reg.theta.size()), nb = static_cast<int>(reg.base.size());
  const std::vector<std::string> theta_names = names_of(reg.theta);
  std::string theta_list, index_list, base_cols, base_list;
  for (int j = 0; j < nt; ++j) {
    int idx = 0;
    for (size_t k = 0; k < m.params.size(); ++k)
      if (m.params[k].name == theta_names[static_cast<size_t>(j)]) idx = static_cast<int>(k);
    theta_list += std::string(j ? ", " : "") + "\"" + theta_names[static_cast<size_t>(j)] + "\"";
    index_list += (j ? ", " : "") + std::to_string(idx);
  }
  for (int k = 0; k < nb; ++k) {
    base_cols += (k ? ", " : "") + std::to_string(reg.base_columns[static_cast<size_t>(k)]);
    base_list += std::string(k ? ", " : "") + "\"" + reg.base_formulas[static_cast<size_t>(k)] + "\"";
  }
  m.declarations = {
      "// Regressor (see regressor()): theta = the parameters the equations are linear in, theta_index their",
      "// places in p; base parameters = the combinations of theta the equations depend on (base_parameters()).",
      "inline constexpr int ntheta = " + std::to_string(nt) + ";",
      "inline constexpr int nbase = " + std::to_string(nb) + ";",
      "inline constexpr std::array<const char*, ntheta> theta_names = {" + theta_list + "};",
      "inline constexpr std::array<int, ntheta> theta_index = {" + index_list + "};",
      "inline constexpr std::array<int, nbase> base_columns = {" + base_cols + "};  // theta column of each base parameter",
      "inline constexpr std::array<const char*, nbase> base_formulas = {" + base_list + "};"};
  Routine r_reg = b.routine(
      "regressor",
      "Inverse-dynamics regressor: residual = Y theta - bu = S zdot - X0(z) - G tau_axle(u, rates), zero exactly on "
      "the equations of motion; Y[a*ntheta + j] (row-major 3 x ntheta) = d residual_a / d theta_j, theta = "
      "p[theta_index[j]] (masses, inertias, friction); bu = the theta-free part (actuator torques through G). "
      "Geometry and actuator constants are read from p.",
      {ax, {"zdot", false, "3", "body accelerations (v1dot, v2dot, omegadot)"}, au, b.arg_p(),
       {"Y", true, "3*ntheta", "row-major"}, {"bu", true, "3", "theta-free part"}},
      {b.x(), {"zdot", names_of(acc), "a_"}, b.u(), b.p()});
  for (unsigned a = 0; a < 3; ++a) {
    for (int j = 0; j < nt; ++j) r_reg.outputs.push_back({"Y", static_cast<int>(a) * nt + j, reg.Y(a, static_cast<unsigned>(j))});
    r_reg.outputs.push_back({"bu", static_cast<int>(a), reg.bu(a, 0)});
  }
  Routine r_base = b.routine("base_parameters",
                             "Base parameters beta[k] (formulas in base_formulas): Y theta = Y[:, base_columns] beta for "
                             "every state, so beta is what the data can determine.",
                             {b.arg_p(), {"beta", true, "nbase", "base parameters"}}, {b.p()});
  for (int k = 0; k < nb; ++k) r_base.outputs.push_back({"beta", k, reg.base[static_cast<size_t>(k)]});

  m.routines.insert(m.routines.end(), {r_rates, r_react, r_energy});
  if (drivable) m.routines.push_back(r_inv);
  m.routines.insert(m.routines.end(), {r_reg, r_base});
  const std::vector<Routine> contact_rs = contact_routines(b, spec, contact, {z, zdot, B, rates, lam});
  m.routines.insert(m.routines.end(), contact_rs.begin(), contact_rs.end());
  m.summary =
      "Quasi-velocity equations (Borisov, Kilin, Mamaev 2015, Eq. 2.3) derived from the kinetic energy and the "
      "rolling constraints: S zdot = X0(z) + G tau with z = (v1, v2, omega), plus xdot = v1 cos phi - v2 sin phi, "
      "ydot = v1 sin phi + v2 cos phi, phidot = omega. S, G and everything else that depends only on the "
      "parameters is computed once by prepare().";
  return m;
}

}  // namespace omnigen::emit
