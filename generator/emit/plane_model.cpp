#include "emit/plane_model.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "emit/cpp_printer.hpp"
#include "symbolic/symbols.hpp"

namespace omnigen::emit {

using GiNaC::ex;
using GiNaC::matrix;

std::string content_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

// Collects prepared constants: every parameter-only quantity the routines need, computed once in prepare().
class Constants {
 public:
  explicit Constants(std::vector<PreparedConstant>& out) : out_(out) {}

  // Replaces each entry of M that is not a plain number by a constant c_<name>_<i>_<j> (equal entries share one).
  matrix hoist(const std::string& name, const matrix& M, const std::string& doc) {
    matrix R(M.rows(), M.cols());
    std::map<ex, ex, GiNaC::ex_is_less> seen;  // normalised value -> its constant
    for (unsigned i = 0; i < M.rows(); ++i)
      for (unsigned j = 0; j < M.cols(); ++j) {
        const ex v = GiNaC::normal(M(i, j));
        if (GiNaC::is_a<GiNaC::numeric>(v)) {
          R(i, j) = v;
          continue;
        }
        auto it = seen.find(v);
        if (it == seen.end())
          it = seen.emplace(v, add(name + "_" + std::to_string(i) + "_" + std::to_string(j), v,
                                   doc + " [" + std::to_string(i) + "][" + std::to_string(j) + "]")).first;
        R(i, j) = it->second;
      }
    return R;
  }

  ex add(const std::string& name, const ex& value, const std::string& doc) {
    out_.push_back({"c_" + name, value, doc});
    return sym("c_" + name);
  }

  // Inverse of a matrix of constants: determinant once, then cofactor / determinant.
  matrix inverse(const std::string& name, const matrix& M, const std::string& doc) {
    const unsigned k = M.rows();
    const ex det = add(name + "_det", M.determinant(), "determinant of " + doc);
    matrix Inv(k, k);
    for (unsigned i = 0; i < k; ++i)
      for (unsigned j = 0; j < k; ++j) {
        matrix minor(k - 1, k - 1);
        for (unsigned a = 0, ra = 0; a < k; ++a) {
          if (a == j) continue;
          for (unsigned b = 0, cb = 0; b < k; ++b) {
            if (b == i) continue;
            minor(ra, cb++) = M(a, b);
          }
          ++ra;
        }
        const ex cof = ((i + j) % 2 ? -1 : 1) * (k == 1 ? ex(1) : minor.determinant());
        Inv(i, j) = cof / det;
      }
    return hoist(name, Inv, "inverse of " + doc);
  }

 private:
  std::vector<PreparedConstant>& out_;
};

std::vector<std::string> names_of(const std::vector<ex>& syms) {
  std::vector<std::string> n;
  for (const auto& s : syms) n.push_back(GiNaC::ex_to<GiNaC::symbol>(s).get_name());
  return n;
}

matrix column(const std::vector<ex>& v) {
  matrix m(static_cast<unsigned>(v.size()), 1);
  for (size_t i = 0; i < v.size(); ++i) m(static_cast<unsigned>(i), 0) = v[i];
  return m;
}

// The constants that `roots` depend on, directly or through other constants.
std::set<std::string> constant_closure(const std::vector<ex>& roots, const std::vector<PreparedConstant>& cs) {
  std::set<std::string> need;
  std::map<std::string, const PreparedConstant*> by_name;
  for (const auto& c : cs) by_name[c.name] = &c;
  std::vector<ex> work = roots;
  while (!work.empty()) {
    const ex e = work.back();
    work.pop_back();
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it)) {
        const std::string n = GiNaC::ex_to<GiNaC::symbol>(*it).get_name();
        auto c = by_name.find(n);
        if (c != by_name.end() && need.insert(n).second) work.push_back(c->second->value);
      }
  }
  return need;
}

}  // namespace

Model build_plane_model(const Spec& spec, const PlaneEquations& eq, const EmitOptions& options) {
  Model m;
  m.name = spec.name;
  m.formalism = "quasi";
  m.spec_file = spec.file;
  m.spec_hash = content_hash(spec.text);
  m.command = options.command;
  const Vehicle& v = eq.vehicle;
  for (const auto& w : v.wheels) m.wheels.push_back(w.name);

  // Parameters: folded ones become their values everywhere.
  const bool fold_all = std::find(options.fold.begin(), options.fold.end(), "all") != options.fold.end();
  GiNaC::exmap fold;
  std::vector<ex> params;
  for (const auto& f : options.fold) {
    if (f == "all") continue;
    bool known = false;
    for (const auto& p : spec.parameters) known = known || p.name == f;
    if (!known) throw InputError({spec.file, 0, 0}, "--fold", "unknown parameter '" + f + "' to fold");
  }
  for (const auto& p : spec.parameters) {
    if (fold_all || std::find(options.fold.begin(), options.fold.end(), p.name) != options.fold.end()) {
      fold[sym(p.name)] = p.value;
      m.folded.push_back(p.name);
      continue;
    }
    params.push_back(sym(p.name));
    m.params.push_back({p.name, p.unit, p.description});
    m.param_values.push_back(double_literal(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(p.value)).to_double()));
  }
  auto folded = [&](const matrix& M) { return GiNaC::ex_to<matrix>(M.subs(fold)); };

  const std::vector<ex> state = eq.state();
  const std::vector<ex> inputs = eq.inputs();
  for (const char* s : {"x", "y", "phi", "v1", "v2", "omega"}) {
    const std::string n = s;
    const bool angle = n == "phi", rate = n == "omega", lin = n == "v1" || n == "v2";
    m.states.push_back({n, angle ? "rad" : rate ? "rad/s" : lin ? "m/s" : "m",
                        angle ? "heading" : rate ? "yaw rate" : lin ? "velocity of O, body axis" : "position of O, world"});
  }
  for (const auto& w : v.wheels) m.inputs.push_back({"tau_" + w.name, "N m", "axle torque of wheel " + w.name});

  // Prepared constants.
  Constants C(m.constants);
  const matrix S = C.hoist("S", folded(eq.qv.S), "reduced mass matrix S");
  const matrix Sinv = C.inverse("Sinv", S, "S");
  const matrix G = C.hoist("G", folded(eq.qv.G), "input matrix G");
  const matrix H = C.hoist("H", Sinv.mul(G), "S^-1 G");
  const matrix P = C.hoist("P", folded(eq.qv.P), "momentum map dT/dz = P z");
  const matrix B = C.hoist("B", folded(eq.qv.B), "wheel rates rate = B z");
  const matrix L = C.hoist("L", folded(eq.qv.L), "reaction map lambda = L zdot - tau");
  const matrix GGt = C.hoist("GGt", G.mul(G.transpose()), "G G^T");
  const matrix GGtinv = C.inverse("GGtinv", GGt, "G G^T");
  const matrix Gpinv = C.hoist("Gpinv", G.transpose().mul(GGtinv), "minimum-norm right inverse G^T (G G^T)^-1");

  // z = (v1, v2, omega); zdot = S^-1 K(z, P z) + H tau.
  const std::vector<ex> z = {v.v1, v.v2, v.omega};
  const matrix Pz = P.mul(column(z));
  const std::vector<ex> K = se2_algebra(v.v1, v.v2, v.omega).coadjoint(z, {Pz(0, 0), Pz(1, 0), Pz(2, 0)});
  const matrix zdot = Sinv.mul(column(K)).add(H.mul(column(inputs)));
  std::vector<ex> rhs = eq.kinematics;
  for (unsigned a = 0; a < 3; ++a) rhs.push_back(zdot(a, 0));

  const std::vector<std::string> state_names = names_of(state), input_names = names_of(inputs);
  std::vector<std::string> param_names, constant_names;
  for (const auto& p : params) param_names.push_back(GiNaC::ex_to<GiNaC::symbol>(p).get_name());
  for (const auto& c : m.constants) constant_names.push_back(c.name);
  const InputBinding bx{"x", state_names, "x_"}, bu{"u", input_names, "u_"}, bc{"c", constant_names, ""},
      bp{"p", param_names, "p_"};
  const int nx = 6, nu = static_cast<int>(inputs.size()), np = static_cast<int>(params.size());

  // prepare(p, c)
  m.prepare.name = "prepare";
  m.prepare.doc = "Computes the nc prepared constants c from the np parameters p; call once per parameter set.";
  m.prepare.arguments = {{"p", false, "np", "parameters, order of param_names"}, {"c", true, "nc", "prepared constants"}};
  m.prepare.inputs = {bp};
  for (size_t k = 0; k < m.constants.size(); ++k) {
    m.prepare.locals.emplace_back(m.constants[k].name, m.constants[k].value.subs(fold));
    m.prepare.outputs.push_back({"c", static_cast<int>(k), sym(m.constants[k].name)});
  }

  auto routine = [&](std::string name, std::string doc, std::vector<Argument> args, std::vector<InputBinding> ins) {
    Routine r;
    r.name = std::move(name);
    r.doc = std::move(doc);
    r.arguments = std::move(args);
    r.inputs = std::move(ins);
    return r;
  };
  const Argument ax{"x", false, "nx", "state, order of state_names"}, au{"u", false, "nu", "inputs (axle torques), order of input_names"},
      ac{"c", false, "nc", "prepared constants from prepare()"}, ap{"p", false, "np", "parameters"};

  Routine r_rhs = routine("rhs", "State derivative xdot = f(x, u) (Borisov Eq. 2.3 with the kinematics).",
                          {ax, au, ac, {"xdot", true, "nx", "state derivative; may alias x"}}, {bx, bu, bc});
  for (int i = 0; i < nx; ++i) r_rhs.outputs.push_back({"xdot", i, rhs[static_cast<size_t>(i)]});

  Routine r_jx = routine("jac_x", "Jacobian J[i*nx + j] = d xdot_i / d x_j (row-major).",
                         {ax, au, ac, {"J", true, "nx*nx", "row-major"}}, {bx, bu, bc});
  Routine r_both = routine("rhs_jac_x", "rhs and jac_x in one call; they share temporaries.",
                           {ax, au, ac, {"xdot", true, "nx", "state derivative"}, {"J", true, "nx*nx", "row-major"}}, {bx, bu, bc});
  for (int i = 0; i < nx; ++i) r_both.outputs.push_back({"xdot", i, rhs[static_cast<size_t>(i)]});
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nx; ++j) {
      const ex d = rhs[static_cast<size_t>(i)].diff(GiNaC::ex_to<GiNaC::symbol>(state[static_cast<size_t>(j)]));
      r_jx.outputs.push_back({"J", i * nx + j, d});
      r_both.outputs.push_back({"J", i * nx + j, d});
    }

  Routine r_ju = routine("jac_u", "Jacobian J[i*nu + j] = d xdot_i / d u_j (row-major).",
                         {ax, au, ac, {"J", true, "nx*nu", "row-major"}}, {bx, bu, bc});
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nu; ++j)
      r_ju.outputs.push_back({"J", i * nu + j, rhs[static_cast<size_t>(i)].diff(GiNaC::ex_to<GiNaC::symbol>(inputs[static_cast<size_t>(j)]))});

  // jac_p: d xdot / d p through the prepared constants, d c_k/d p_j = de_k/dp_j + sum_l de_k/dc_l dc_l/dp_j.
  Routine r_jp = routine("jac_p", "Jacobian J[i*np + j] = d xdot_i / d p_j (row-major), through prepare().",
                         {ax, au, ap, ac, {"J", true, "nx*np", "row-major"}}, {bx, bu, bp, bc});
  {
    // Forward accumulation over the constants rhs needs, in definition order. Each constant's direct
    // dependencies and partials are computed once, not once per parameter.
    const std::set<std::string> need = constant_closure(rhs, m.constants);
    struct Needed {
      GiNaC::symbol symbol;
      std::vector<ex> d;  // d c / d p_j (a local's symbol, or 0)
    };
    std::vector<Needed> done;
    std::map<std::string, size_t> index;
    auto partials = [&](const ex& e) {
      // (index into done, de/dc) for each constant e uses directly
      std::vector<std::pair<size_t, ex>> out;
      std::set<std::string> names;
      for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it)) names.insert(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
      for (const auto& n : names) {
        auto k = index.find(n);
        if (k != index.end()) out.emplace_back(k->second, e.diff(done[k->second].symbol));
      }
      return out;
    };
    auto chain = [&](const ex& e, const std::vector<std::pair<size_t, ex>>& parts, int j) {
      ex s = e.diff(GiNaC::ex_to<GiNaC::symbol>(params[static_cast<size_t>(j)]));
      for (const auto& [k, de] : parts)
        if (!done[k].d[static_cast<size_t>(j)].is_zero()) s += de * done[k].d[static_cast<size_t>(j)];
      return GiNaC::expand(s);
    };
    for (const auto& c : m.constants) {
      if (!need.count(c.name)) continue;
      const ex e = c.value.subs(fold);
      const auto parts = partials(e);
      Needed nd{GiNaC::ex_to<GiNaC::symbol>(sym(c.name)), std::vector<ex>(static_cast<size_t>(np))};
      for (int j = 0; j < np; ++j) {
        const ex s = chain(e, parts, j);
        if (s.is_zero()) continue;
        const std::string local = "d_" + c.name.substr(2) + "__" + param_names[static_cast<size_t>(j)];
        r_jp.locals.emplace_back(local, s);
        nd.d[static_cast<size_t>(j)] = sym(local);
      }
      index[c.name] = done.size();
      done.push_back(nd);
    }
    for (int i = 0; i < nx; ++i) {
      const auto parts = partials(rhs[static_cast<size_t>(i)]);
      for (int j = 0; j < np; ++j) r_jp.outputs.push_back({"J", i * np + j, chain(rhs[static_cast<size_t>(i)], parts, j)});
    }
  }

  Routine r_rates = routine("wheel_rates", "Wheel spin rates rate_<wheel> = B z from the rolling constraints.",
                            {ax, ac, {"rates", true, "nw", "order of wheel_names"}}, {bx, bc});
  const matrix rates = B.mul(column(z));
  for (unsigned i = 0; i < rates.rows(); ++i) r_rates.outputs.push_back({"rates", static_cast<int>(i), rates(i, 0)});

  Routine r_react = routine("reactions", "Constraint torques on the wheel spins, Borisov Eq. 2.2: lambda = L zdot - tau (N m).",
                            {ax, au, ac, {"lambda", true, "nw", "order of wheel_names"}}, {bx, bu, bc});
  const matrix lam = L.mul(zdot).sub(column(inputs));
  for (unsigned i = 0; i < lam.rows(); ++i) r_react.outputs.push_back({"lambda", static_cast<int>(i), lam(i, 0)});

  Routine r_energy = routine("energy", "Kinetic energy of platform and wheels on the constraint, E[0] = z^T S z / 2 (J).",
                             {ax, ac, {"E", true, "1", "energy"}}, {bx, bc});
  ex E = 0;
  for (unsigned a = 0; a < 3; ++a)
    for (unsigned b = 0; b < 3; ++b) E += S(a, b) * z[a] * z[b];
  r_energy.outputs.push_back({"E", 0, E / 2});

  // inverse_dynamics: tau = G^+ (S zdot - K(z)); exact for n = 3, minimum-norm for n > 3.
  const std::vector<ex> acc = {sym("v1dot"), sym("v2dot"), sym("omegadot")};
  Routine r_inv = routine("inverse_dynamics",
                          "Axle torques that produce the body accelerations zdot = (v1dot, v2dot, omegadot) at state x; "
                          "for more than three wheels the minimum-norm solution (sum tau_i^2 minimal).",
                          {ax, {"zdot", false, "3", "desired (v1dot, v2dot, omegadot)"}, ac, {"u", true, "nu", "axle torques"}},
                          {bx, {"zdot", names_of(acc), "a_"}, bc});
  const matrix need_force = S.mul(column(acc)).sub(column(K));
  const matrix tau = Gpinv.mul(need_force);
  for (unsigned i = 0; i < tau.rows(); ++i) r_inv.outputs.push_back({"u", static_cast<int>(i), tau(i, 0)});

  m.routines = {r_rhs, r_jx, r_both, r_ju, r_jp, r_rates, r_react, r_energy, r_inv};
  m.summary =
      "Quasi-velocity equations (Borisov, Kilin, Mamaev 2015, Eq. 2.3) derived from the kinetic energy and the "
      "rolling constraints: S zdot = X0(z) + G tau with z = (v1, v2, omega), plus xdot = v1 cos phi - v2 sin phi, "
      "ydot = v1 sin phi + v2 cos phi, phidot = omega. S, G and everything else that depends only on the "
      "parameters is computed once by prepare().";
  return m;
}

}  // namespace omnigen::emit
