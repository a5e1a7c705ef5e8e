#include "symbolic/sphere_vehicle.hpp"

#include "spec/sphere_spec.hpp"
#include "symbolic/polynomial.hpp"
#include "symbolic/symbols.hpp"

namespace omnigen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

ex dot(const Ex3& a, const Ex3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Ex3 cross(const Ex3& a, const Ex3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Ex3 add(const Ex3& a, const Ex3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Ex3 scale(const ex& k, const Ex3& a) { return {k * a[0], k * a[1], k * a[2]}; }

// Inertia about O of a point mass at r: m (r^2 E - r r^T).
matrix point_inertia(const ex& m, const Ex3& r) {
  matrix M(3, 3);
  const ex r2 = dot(r, r);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) M(i, j) = m * ((i == j ? r2 : ex(0)) - r[i] * r[j]);
  return M;
}

// Axially symmetric wheel about its centre: J along n (unit), Jt across.
matrix wheel_inertia(const ex& J, const ex& Jt, const Ex3& n) {
  matrix M(3, 3);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) M(i, j) = Jt * (i == j ? 1 : 0) + (J - Jt) * n[i] * n[j];
  return M;
}

ex quad(const matrix& M, const Ex3& a) {
  ex s = 0;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) s += a[i] * M(i, j) * a[j];
  return s;
}

}  // namespace

SphereVehicle build_sphere_vehicle(const SphereGeometry& geo, const std::function<Ex3(const std::string&, const Ex3&)>& prepare) {
  SphereVehicle v;
  v.name = geo.name;
  v.inside = geo.inside;
  v.R = geo.R;
  v.g = geo.g;
  v.omega = {sym("omega1"), sym("omega2"), sym("omega3")};
  v.gamma = {sym("gamma1"), sym("gamma2"), sym("gamma3")};
  const Ex3 w = {v.omega[0], v.omega[1], v.omega[2]}, gam = {v.gamma[0], v.gamma[1], v.gamma[2]};
  const int sigma = geo.inside ? 1 : -1;

  // Platform: a rigid body turning about O.
  ex T = quad(geo.platform_inertia, w) / 2;
  ex mass = geo.platform_mass;
  Ex3 moment = geo.platform_moment;
  matrix I = geo.platform_inertia;

  for (const auto& wg : geo.wheels) {
    SphereWheel sw{wg, cross(wg.r, wg.alpha), 0, 0, sym("rate_" + wg.name), sym("angle_" + wg.name), sym("tau_" + wg.name)};
    // The wheel: its centre moves with omega x r_i; it turns with omega_i = omega + rate n_i.
    const matrix Iw = wheel_inertia(wg.inertia_axial, wg.inertia_diametral, wg.n);
    const Ex3 wi = add(w, scale(sw.rate, wg.n));
    const Ex3 vk = cross(w, wg.r);
    T += wg.mass * dot(vk, vk) / 2 + quad(Iw, wi) / 2;
    mass += wg.mass;
    moment = add(moment, scale(wg.mass, wg.r));
    I = I.add(point_inertia(wg.mass, wg.r)).add(Iw);

    // Contact Q_i on the radial line through the centre: Q_i - r_i = sigma h r_i / (R - sigma h).
    // V_Q = omega x r_i + omega_i x (Q_i - r_i); no slip along the roller axis: (V_Q, alpha_i) = 0.
    const ex Rw = geo.R - sigma * wg.radius;
    const Ex3 offset = scale(sigma * wg.radius / Rw, wg.r);
    const ex vq_alpha = GiNaC::expand(dot(add(vk, cross(wi, offset)), wg.alpha));
    std::vector<ex> vars = {w[0], w[1], w[2], sw.rate};
    const std::vector<ex> c = linear_form(vq_alpha, vars);
    sw.s_geometric = sigma * dot(cross(wg.n, wg.r), wg.alpha) / geo.R;
    ex f = sw.rate;
    if (wg.has_s_override) {
      sw.s = wg.s_override;
      for (unsigned k = 0; k < 3; ++k) f += w[k] * sw.rho[k] / (sw.s * wg.radius);
    } else {
      sw.s = sw.s_geometric;
      // No normal(): its choice of signs for the denominators varies from run to run, the header must not.
      Ex3 b = {c[0] / c[3], c[1] / c[3], c[2] / c[3]};
      if (prepare) b = prepare("b_" + wg.name, b);
      for (unsigned k = 0; k < 3; ++k) f += w[k] * b[k];
    }
    v.constraints.push_back(f);
    v.wheels.push_back(sw);
  }
  v.mass = mass;
  v.moment = moment;
  v.inertia = I;
  v.kinetic_energy = GiNaC::expand(T);
  const Ex3 tg = cross(moment, gam);
  v.gravity_torque = {-geo.g * tg[0], -geo.g * tg[1], -geo.g * tg[2]};
  v.potential = geo.g * dot(moment, gam);
  return v;
}

SphereGeometry sphere_geometry(const Spec& spec, const std::function<Ex3(const std::string&, const Ex3&)>& prepare) {
  const SphereSpec& sp = spec.sphere();
  SphereGeometry g;
  g.name = spec.name;
  g.inside = sp.inside;
  g.R = sp.radius.value;
  g.g = sp.gravity.value;
  for (const auto& w : sp.wheels) {
    SphereWheelGeometry wg;
    wg.name = w.name;
    wg.r = {w.position[0].value, w.position[1].value, w.position[2].value};
    wg.n = {w.axle[0], w.axle[1], w.axle[2]};
    wg.alpha = {w.roller[0], w.roller[1], w.roller[2]};
    if (prepare) {
      wg.r = prepare("r_" + w.name, wg.r);
      wg.n = prepare("n_" + w.name, wg.n);
      wg.alpha = prepare("alpha_" + w.name, wg.alpha);
    }
    wg.radius = w.radius.value;
    wg.mass = w.mass.value;
    wg.inertia_axial = w.inertia_axial.value;
    wg.inertia_diametral = w.inertia_diametral.value;
    wg.has_s_override = w.s_given;
    if (w.s_given) wg.s_override = w.s.value;
    g.wheels.push_back(wg);
  }
  matrix given(3, 3);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) given(i, j) = sp.inertia[i][j].value;
  const Ex3 com = {sp.com[0].value, sp.com[1].value, sp.com[2].value};
  if (!sp.totals) {
    // Platform inertia about its own centre of mass, moved to O (parallel axes).
    g.platform_mass = sp.mass.value;
    g.platform_moment = scale(sp.mass.value, com);
    g.platform_inertia = given.add(point_inertia(sp.mass.value, com));
  } else {
    // Totals of the whole vehicle: the platform is what remains after the wheels.
    ex m0 = sp.mass.value;
    Ex3 mc = scale(sp.mass.value, com);
    matrix I0 = given;
    for (const auto& wg : g.wheels) {
      m0 -= wg.mass;
      mc = add(mc, scale(-wg.mass, wg.r));
      I0 = I0.sub(point_inertia(wg.mass, wg.r)).sub(wheel_inertia(wg.inertia_axial, wg.inertia_diametral, wg.n));
    }
    g.platform_mass = m0;
    g.platform_moment = mc;
    g.platform_inertia = I0;
  }
  return g;
}

}  // namespace omnigen
