#include "emit/contact_routines.hpp"

#include <string>
#include <utility>
#include <vector>

#include "symbolic/symbols.hpp"

namespace omnigen::emit {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// Folded numeric or parameter expression of a spec quantity.
ex folded(const ModelBuilder& b, const ex& e) { return GiNaC::expand(e.subs(b.fold())); }

// friction_coefficients(c, mu): mu[i] the hoisted coefficient of wheel i, 0 where the spec gives none.
Routine friction_routine(const ModelBuilder& b, const std::vector<bool>& given, const matrix& mu) {
  Routine r = b.routine("friction_coefficients",
                        "Friction coefficient mu of each wheel's contact (0 where the spec gives none: see mu_given).",
                        {b.arg_c(), {"mu", true, "nw", "order of wheel_names"}}, {b.c()});
  for (unsigned i = 0; i < given.size(); ++i) r.outputs.push_back({"mu", static_cast<int>(i), given[i] ? mu(i, 0) : ex(0)});
  return r;
}

std::string mu_given_declaration(const std::vector<bool>& given) {
  std::string list;
  for (size_t i = 0; i < given.size(); ++i) list += std::string(i ? ", " : "") + (given[i] ? "true" : "false");
  return "inline constexpr std::array<bool, nw> mu_given = {" + list + "};";
}

}  // namespace

ContactConstants hoist_contact_constants(ModelBuilder& b, const Spec& spec) {
  const unsigned n = static_cast<unsigned>(spec.wheels.size());
  // An ideal roller turns freely about its axis a_i, so the ground force on it lies along a_i (its moment about
  // the roller axis vanishes). Its moment about the axle is -r_i F . tau_i and equals the constraint torque lambda_i
  // on the spin, hence F_i = -lambda_i a_i / (r_i cos gamma_i). The same force is sum_k lambda_k df_k/dz.
  matrix F(n, 2), A(3, n);
  for (unsigned i = 0; i < n; ++i) {
    const WheelSpec& w = spec.wheels[i];
    const ex s = -1 / (w.radius.value * w.cos_gamma);
    F(i, 0) = folded(b, s * w.roller_x);
    F(i, 1) = folded(b, s * w.roller_y);
    A(0, i) = 1;
    A(1, i) = folded(b, w.x.value);
    A(2, i) = folded(b, w.y.value);
  }
  ContactConstants k;
  k.force_map = b.hoist("Fmap", F, "ground force per unit reaction, -a_i / (r_i cos gamma_i)");
  // Loads N_i = alpha + beta x_i + gamma y_i (a rigid platform on equal vertical wheel stiffnesses): the
  // minimum-norm solution A^T (A A^T)^-1 of the three balance rows A N = (W, Mx, My); exact for three wheels.
  // Undetermined loads (the wheel centres on one line, or fewer than three wheels): no load map.
  if (spec.loads_determined) {
    const matrix AAt = b.hoist("AAt", A.mul(A.transpose()), "contact-position moments A A^T, A = [1; x_i; y_i]");
    const matrix AAtinv = b.inverse("AAtinv", AAt, "A A^T");
    k.load_map = b.hoist("Nmap", A.transpose().mul(AAtinv), "normal-load map A^T (A A^T)^-1");
  }
  matrix body(n + 1, 4), spin(n, 3);
  body(0, 0) = folded(b, spec.platform.mass.value);
  body(0, 1) = folded(b, spec.platform.com_x.value);
  body(0, 2) = folded(b, spec.platform.com_y.value);
  body(0, 3) = folded(b, spec.platform.com_height.value);
  for (unsigned i = 0; i < n; ++i) {
    const WheelSpec& w = spec.wheels[i];
    body(i + 1, 0) = folded(b, w.mass.value);
    body(i + 1, 1) = A(1, i);
    body(i + 1, 2) = A(2, i);
    body(i + 1, 3) = folded(b, w.radius.value);
    spin(i, 0) = folded(b, w.inertia_axial.value);
    spin(i, 1) = folded(b, w.drive_x);
    spin(i, 2) = folded(b, w.drive_y);
  }
  k.bodies = b.hoist("Nbody", body, "mass, x, y, height of the platform and each wheel");
  k.spin = b.hoist("Nspin", spin, "axial inertia and drive direction of each wheel");
  const ex g = folded(b, spec.gravity.value);
  matrix mu(n, 1);
  for (unsigned i = 0; i < n; ++i) mu(i, 0) = spec.wheels[i].mu_given ? folded(b, spec.wheels[i].mu.value) : ex(0);
  k.mu = b.hoist("mu", mu, "friction coefficient of each wheel's contact");
  k.gravity = GiNaC::is_a<GiNaC::numeric>(g) ? g : b.constant("gravity", g, "gravity on the plane (m/s^2)");
  return k;
}

std::vector<Routine> contact_routines(ModelBuilder& b, const Spec& spec, const ContactConstants& k, const ContactMotion& m) {
  const unsigned n = static_cast<unsigned>(spec.wheels.size());
  const Argument ax = b.arg_x(), au = b.arg_u(), ac = b.arg_c();
  Routine r_force = b.routine(
      "contact_forces",
      "Ground force on each wheel at its contact, body frame, F[2*i] = Fx, F[2*i+1] = Fy (N): along the roller axis "
      "(ideal rollers), F_i = -lambda_i a_i / (r_i cos gamma_i); sum_i F_i = m a_c.",
      {ax, au, ac, {"F", true, "2*nw", "(Fx, Fy) per wheel, order of wheel_names"}}, {b.x(), b.u(), b.c()});
  // Named intermediates keep the printed routines small: the outputs are short combinations of them.
  auto local = [](Routine& r, const std::string& name, const ex& value) {
    r.locals.emplace_back(name, value);
    return sym(name);
  };
  for (unsigned a = 0; a < 3; ++a) local(r_force, kBodyAccelerationNames[a], m.zdot(a, 0));  // lambda may use them
  for (unsigned i = 0; i < n; ++i) {
    const ex lam = local(r_force, "lambda_" + spec.wheels[i].name, m.lambda(i, 0));
    for (unsigned j = 0; j < 2; ++j) r_force.outputs.push_back({"F", static_cast<int>(2 * i + j), k.force_map(i, j) * lam});
  }
  std::vector<bool> given;
  for (const WheelSpec& w : spec.wheels) given.push_back(w.mu_given);
  Model& model = b.model();
  model.declarations.push_back("// Contact (contact_forces, normal_loads): whether the spec gives platform.com_height (else 0) and each wheel's mu.");
  model.declarations.push_back(std::string("inline constexpr bool com_height_given = ") +
                               (spec.platform.com_height_given ? "true" : "false") + ";");
  model.declarations.push_back(mu_given_declaration(given));
  if (!spec.loads_determined) return {r_force, friction_routine(b, given, k.mu)};

  // Balance of the whole vehicle about the ground point below O, horizontal components (docs/contact.md):
  //   sum_i N_i (y_i, -x_i) = sum_k m_k (g y_k - z_k a_ky, -g x_k + z_k a_kx) + sum_i I_i (ratedot_i n_i - rate_i omega tau_i)
  // over the bodies k (platform CoM at com_height, each wheel's mass at its axle, height r_i) with their body-frame
  // accelerations a_k; the last sum is the rate of the wheels' spin momentum I_i rate_i n_i about axles turning with
  // the body (d n_i/dt = -omega tau_i).
  Routine r_load = b.routine(
      "normal_loads",
      "Normal load on each wheel N[i] (N, > 0 while in contact): the whole vehicle's balance of weight, the moments "
      "of the horizontal inertial forces at the bodies' heights and the wheels' spin momentum rate; for more than "
      "three wheels the loads of a rigid platform on equal vertical wheel stiffnesses (linear in the contact position).",
      {ax, au, ac, {"N", true, "nw", "order of wheel_names"}}, {b.x(), b.u(), b.c()});
  const ex v1 = m.z[0], v2 = m.z[1], om = m.z[2];
  const ex v1dot = local(r_load, kBodyAccelerationNames[0], m.zdot(0, 0)), v2dot = local(r_load, kBodyAccelerationNames[1], m.zdot(1, 0));
  const ex a0x = v1dot - om * v2, a0y = v2dot + om * v1, omdot = local(r_load, kBodyAccelerationNames[2], m.zdot(2, 0));
  const ex g = k.gravity;
  ex W = 0, Dx = 0, Dy = 0;
  auto body = [&](const ex& mass, const ex& px, const ex& py, const ex& pz) {
    const ex ax_k = a0x - omdot * py - om * om * px, ay_k = a0y + omdot * px - om * om * py;
    W += mass * g;
    Dx += mass * (g * py - pz * ay_k);
    Dy += mass * (-g * px + pz * ax_k);
  };
  for (unsigned r = 0; r <= n; ++r) body(k.bodies(r, 0), k.bodies(r, 1), k.bodies(r, 2), k.bodies(r, 3));
  for (unsigned i = 0; i < n; ++i) {
    const ex I = k.spin(i, 0), tx = k.spin(i, 1), ty = k.spin(i, 2);
    // n_i = e_z x tau_i = (-tau_y, tau_x)
    const std::string& w = spec.wheels[i].name;
    const ex rate = local(r_load, "rate_" + w, m.rates(i, 0));
    const ex ratedot = m.B(i, 0) * v1dot + m.B(i, 1) * v2dot + m.B(i, 2) * omdot;  // B z is the spin rate
    Dx += I * (ratedot * (-ty) - rate * om * tx);
    Dy += I * (ratedot * tx - rate * om * ty);
  }
  // sum N_i, sum N_i x_i, sum N_i y_i: named, since every wheel's load is a combination of all three (written out,
  // a 64-wheel ring's normal_loads was 3 MB).
  const ex rhs[3] = {local(r_load, "load_sum", W), local(r_load, "load_moment_x", -Dy), local(r_load, "load_moment_y", Dx)};
  for (unsigned i = 0; i < n; ++i) {
    ex Ni = 0;
    for (unsigned j = 0; j < 3; ++j) Ni += k.load_map(i, j) * rhs[j];
    r_load.outputs.push_back({"N", static_cast<int>(i), Ni});
  }
  return {r_force, r_load, friction_routine(b, given, k.mu)};
}

SphereContactConstants hoist_sphere_contact_constants(ModelBuilder& b, const Spec& spec, const SphereVehicle& v, const matrix& d) {
  const unsigned n = static_cast<unsigned>(v.wheels.size());
  const int sigma = v.inside ? 1 : -1;
  // The tangential force at Q_i = R r_i / |r_i| is Lambda_i alpha_i (a massless free roller transmits nothing across
  // its axis); its moment about the axle n_i is the constraint torque on the spin, lambda_i = (n_i, (Q_i - r_i) x
  // alpha_i) Lambda_i (the normal force passes through the wheel's centre: no moment). alpha_i may have any length.
  matrix F(n, 3), E(3, n), mu(n, 1);
  for (unsigned i = 0; i < n; ++i) {
    const SphereWheelGeometry& w = v.wheels[i].geo;
    const ex len = GiNaC::sqrt(w.r[0] * w.r[0] + w.r[1] * w.r[1] + w.r[2] * w.r[2]);
    Ex3 q;  // Q_i - r_i
    for (unsigned k = 0; k < 3; ++k) q[k] = (v.R / len - 1) * w.r[k];
    const Ex3 qa = {q[1] * w.alpha[2] - q[2] * w.alpha[1], q[2] * w.alpha[0] - q[0] * w.alpha[2], q[0] * w.alpha[1] - q[1] * w.alpha[0]};
    const ex arm = w.n[0] * qa[0] + w.n[1] * qa[1] + w.n[2] * qa[2];
    for (unsigned k = 0; k < 3; ++k) {
      F(i, k) = w.alpha[k] / arm;
      // e_i: the direction of the normal force on the wheel, toward the centre inside, away from it outside.
      E(k, i) = -sigma * d(k, i);
    }
    const SphereWheelSpec& ws = spec.sphere().wheels[i];
    mu(i, 0) = ws.mu_given ? folded(b, ws.mu.value) : ex(0);
  }
  SphereContactConstants k;
  k.force_map = b.hoist("Fmap", b.folded(F), "tangential force per unit reaction, alpha_i / (n_i . ((Q_i - r_i) x alpha_i))");
  // sum_i N_i e_i = E N is all the linear momentum balance fixes. Equal radial stiffnesses: a small translation t of
  // the body (a rotation about the centre deflects no contact) loads wheel i by N_i ~ (e_i, t), N = E^T t: the
  // minimum-norm solution E^T (E E^T)^-1; E^-1 for three wheels.
  // Undetermined loads (contacts in one plane through the centre, or fewer than three): no load map.
  if (spec.loads_determined) {
    const matrix EEt = b.hoist("EEt", E.mul(E.transpose()), "contact-normal moments E E^T, E = [e_1 ... e_nw]");
    const matrix EEtinv = b.inverse("EEtinv", EEt, "E E^T");
    k.load_map = b.hoist("Nmap", E.transpose().mul(EEtinv), "normal-load map E^T (E E^T)^-1");
  }
  k.moment = b.hoist("mr0", b.folded(column({v.moment[0], v.moment[1], v.moment[2]})), "m r0 (first moment about the centre)");
  k.weight = b.hoist("gM", b.folded(matrix{{v.g * v.mass}}), "g m (weight)")(0, 0);
  k.mu = b.hoist("mu", mu, "friction coefficient of each wheel's contact");
  return k;
}

std::vector<Routine> sphere_contact_routines(ModelBuilder& b, const Spec& spec, const SphereContactConstants& k,
                                             const SphereContactMotion& m) {
  const std::vector<SphereWheelSpec>& wheels = spec.sphere().wheels;
  const unsigned n = static_cast<unsigned>(wheels.size());
  const Argument ax = b.arg_x(), au = b.arg_u(), ac = b.arg_c();
  auto local = [](Routine& r, const std::string& name, const ex& value) {
    r.locals.emplace_back(name, value);
    return sym(name);
  };
  // omegadot and the reactions by name (locals), as on the plane: every lambda_i is then L_i . acc - tau_i.
  auto reactions = [&](Routine& r) {
    matrix acc(3, 1);
    for (unsigned a = 0; a < 3; ++a) acc(a, 0) = local(r, kSphereAccelerationNames[a], m.omegadot(a, 0));
    const matrix La = m.L.mul(acc);
    std::vector<ex> lam;
    for (unsigned i = 0; i < n; ++i) lam.push_back(local(r, "lambda_" + wheels[i].name, La(i, 0) - m.axle[i]));
    return std::make_pair(acc, lam);
  };
  Routine r_force = b.routine(
      "contact_forces",
      "Tangential ground force on each wheel at its contact Q_i, body axes, 3 components per wheel: F[3*i + k] = "
      "component k of Lambda_i alpha_i (N), along the roller axis (ideal rollers), Lambda_i = lambda_i / (n_i . ((Q_i - "
      "r_i) x alpha_i)). The normal force N_i is normal_loads' (it passes through the sphere's centre).",
      {ax, au, ac, {"F", true, "3*nw", "(F1, F2, F3) per wheel, body axes, order of wheel_names"}}, {b.x(), b.u(), b.c()});
  const std::vector<ex> lam_f = reactions(r_force).second;
  for (unsigned i = 0; i < n; ++i)
    for (unsigned c = 0; c < 3; ++c) r_force.outputs.push_back({"F", static_cast<int>(3 * i + c), k.force_map(i, c) * lam_f[i]});

  // Linear momentum of the whole vehicle, body axes (the vehicle turns about the fixed centre O):
  //   sum_i N_i e_i = m a_G + g m gamma - sum_i Lambda_i alpha_i (- F_c, the body friction's force, if any),
  //   m a_G = omegadot x m r0 + omega x (omega x m r0)
  // (the wheels' masses sit at their centres, fixed in the body; gravity is -g gamma per unit mass).
  Routine r_load = b.routine(
      "normal_loads",
      std::string("Normal load on each wheel N[i] (N, > 0 while in contact), along the sphere's normal at the contact (pushing the "
      "wheel toward the centre inside, away from it outside): from the whole vehicle's linear momentum balance, ") +
      std::string("sum_i N_i e_i = m a_G + g m gamma - sum_i Lambda_i alpha_i") +
          (m.body_force.empty() ? "" : " - F_c (the body friction's force at the centre of mass)") +
          "; for more than three wheels the loads of equal radial wheel stiffnesses (the minimum-norm solution).",
      {ax, au, ac, {"N", true, "nw", "order of wheel_names"}}, {b.x(), b.u(), b.c()});
  std::vector<bool> given;
  for (const SphereWheelSpec& ws : wheels) given.push_back(ws.mu_given);
  b.model().declarations.push_back("// Contact (contact_forces, normal_loads): whether the spec gives each wheel's mu.");
  b.model().declarations.push_back(mu_given_declaration(given));
  if (!spec.loads_determined) return {r_force, friction_routine(b, given, k.mu)};
  const auto [acc, lam] = reactions(r_load);
  const matrix& r0 = k.moment;
  const std::vector<ex>& w = m.omega;
  const ex wr[3] = {w[1] * r0(2, 0) - w[2] * r0(1, 0), w[2] * r0(0, 0) - w[0] * r0(2, 0), w[0] * r0(1, 0) - w[1] * r0(0, 0)};
  ex load[3];
  for (unsigned a = 0; a < 3; ++a) {
    const unsigned b1 = (a + 1) % 3, b2 = (a + 2) % 3;
    ex f = acc(b1, 0) * r0(b2, 0) - acc(b2, 0) * r0(b1, 0) + w[b1] * wr[b2] - w[b2] * wr[b1] + k.weight * m.gamma[a];
    for (unsigned i = 0; i < n; ++i) f -= k.force_map(i, a) * lam[i];
    if (!m.body_force.empty()) f -= m.body_force[a];  // the body friction is a further floor force on the vehicle
    load[a] = local(r_load, "load_" + std::to_string(a + 1), f);
  }
  for (unsigned i = 0; i < n; ++i) {
    ex Ni = 0;
    for (unsigned a = 0; a < 3; ++a) Ni += k.load_map(i, a) * load[a];
    r_load.outputs.push_back({"N", static_cast<int>(i), Ni});
  }
  return {r_force, r_load, friction_routine(b, given, k.mu)};
}

}  // namespace omnigen::emit
