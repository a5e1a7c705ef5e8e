#include "emit/model_builder.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "emit/coefficients.hpp"
#include "emit/cpp_printer.hpp"
#include "symbolic/derivative.hpp"
#include "symbolic/linalg.hpp"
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

namespace {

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

ModelBuilder::ModelBuilder(const Spec& spec, const std::string& formalism, const EmitOptions& options) {
  m_.name = spec.name;
  m_.formalism = formalism;
  m_.surface = spec.on_sphere() ? "sphere" : "plane";
  m_.spec_file = spec.file;
  m_.spec_hash = content_hash(spec.text);
  m_.command = options.command;
  for (const auto& w : spec.wheels) m_.wheels.push_back(w.name);
  const bool fold_all = std::find(options.fold.begin(), options.fold.end(), "all") != options.fold.end();
  for (const auto& f : options.fold) {
    if (f == "all") continue;
    bool known = false;
    for (const auto& p : spec.parameters) known = known || p.name == f;
    if (!known) throw UserError({spec.file, 0, 0}, "--fold", "unknown parameter '" + f + "' to fold");
  }
  for (const auto& p : spec.parameters) {
    if (fold_all || std::find(options.fold.begin(), options.fold.end(), p.name) != options.fold.end()) {
      fold_[sym(p.name)] = p.value;
      m_.folded.push_back(p.name);
      continue;
    }
    params_.push_back(sym(p.name));
    // A converted value says what the spec wrote: "[m] (given as 47.5 mm) wheel radius".
    const std::string given = p.given.empty() ? "" : "(given as " + p.given + ")";
    m_.params.push_back({p.name, p.unit, given + (given.empty() || p.description.empty() ? "" : " ") + p.description});
    m_.param_values.push_back(double_literal(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(p.value)).to_double()));
  }
}

void ModelBuilder::set_state(const std::vector<ex>& symbols, const std::vector<Named>& info) {
  state_ = symbols;
  m_.states = info;
}

void ModelBuilder::set_inputs(const std::vector<ex>& symbols, const std::vector<Named>& info) {
  inputs_ = symbols;
  m_.inputs = info;
}

ex ModelBuilder::constant(const std::string& name, const ex& value, const std::string& doc) {
  m_.constants.push_back({"c_" + name, value, doc});
  return sym("c_" + name);
}

matrix ModelBuilder::hoist(const std::string& name, const matrix& M, const std::string& doc) {
  matrix R(M.rows(), M.cols());
  std::map<ex, ex, GiNaC::ex_is_less> seen;  // normalised value -> its constant
  for (unsigned i = 0; i < M.rows(); ++i)
    for (unsigned j = 0; j < M.cols(); ++j) {
      // expand, not normal: canonical enough for sharing equal entries, and linear in the size of the entry.
      const ex v = GiNaC::expand(M(i, j));
      if (GiNaC::is_a<GiNaC::numeric>(v)) {
        R(i, j) = v;
        continue;
      }
      auto it = seen.find(v);
      if (it == seen.end())
        it = seen.emplace(v, constant(name + "_" + std::to_string(i) + "_" + std::to_string(j), v,
                                      doc + " [" + std::to_string(i) + "][" + std::to_string(j) + "]")).first;
      R(i, j) = it->second;
    }
  return R;
}

matrix ModelBuilder::input_right_inverse(const matrix& G) {
  const matrix GGt = hoist("GGt", G.mul(G.transpose()), "G G^T");
  const matrix GGtinv = inverse("GGtinv", GGt, "G G^T");
  return hoist("Gpinv", G.transpose().mul(GGtinv), "minimum-norm right inverse G^T (G G^T)^-1");
}

matrix ModelBuilder::inverse(const std::string& name, const matrix& M, const std::string& doc) {
  const unsigned k = M.rows();
  if (k <= 3) {
    const ex d = M.determinant();
    // Exactly singular (e.g. G G^T of an uncontrollable layout whose spec skipped check_controllable).
    if (d.is_zero()) throw std::invalid_argument("the matrix " + doc + " is singular: it has no inverse");
    const ex det = constant(name + "_det", d, "determinant of " + doc);
    const matrix Inv = GiNaC::ex_to<matrix>(adjugate(M).mul_scalar(1 / det));
    return hoist(name, Inv, "inverse of " + doc);
  }
  // M = L L^T, then M^-1 = L^-T L^-1; every entry a named constant so the chain stays small.
  matrix L(k, k), Li(k, k);
  for (unsigned j = 0; j < k; ++j) {
    ex d = M(j, j);
    for (unsigned q = 0; q < j; ++q) d -= L(j, q) * L(j, q);
    L(j, j) = constant(name + "_L_" + std::to_string(j) + "_" + std::to_string(j), GiNaC::sqrt(d), "Cholesky factor of " + doc);
    for (unsigned i = j + 1; i < k; ++i) {
      ex s = M(i, j);
      for (unsigned q = 0; q < j; ++q) s -= L(i, q) * L(j, q);
      const ex v = GiNaC::expand(s / L(j, j));
      L(i, j) = v.is_zero() ? ex(0) : constant(name + "_L_" + std::to_string(i) + "_" + std::to_string(j), v, "Cholesky factor of " + doc);
    }
  }
  for (unsigned j = 0; j < k; ++j)
    for (unsigned i = j; i < k; ++i) {
      // forward substitution for column j of L^-1
      ex s = i == j ? ex(1) : ex(0);
      for (unsigned q = j; q < i; ++q) s -= L(i, q) * Li(q, j);
      const ex v = GiNaC::expand(s / L(i, i));
      Li(i, j) = v.is_zero() ? ex(0) : constant(name + "_Li_" + std::to_string(i) + "_" + std::to_string(j), v, "inverse Cholesky factor of " + doc);
    }
  return hoist(name, Li.transpose().mul(Li), "inverse of " + doc);
}

void ModelBuilder::finish_constants() {
  std::vector<std::string> constant_names;
  for (const auto& c : m_.constants) constant_names.push_back(c.name);
  bx_ = {"x", names_of(state_), "x_"};
  bu_ = {"u", names_of(inputs_), "u_"};
  bc_ = {"c", constant_names, ""};
  bp_ = {"p", names_of(params_), "p_"};
  m_.prepare.name = "prepare";
  m_.prepare.doc = "Computes the nc prepared constants c from the np parameters p; call once per parameter set.";
  m_.prepare.arguments = {{"p", false, "np", "parameters, order of param_names"}, {"c", true, "nc", "prepared constants"}};
  m_.prepare.inputs = {bp_};
  // Called again when hoist_coefficients adds constants: the ones already in prepare stay as they are.
  for (size_t k = m_.prepare.outputs.size(); k < m_.constants.size(); ++k) {
    m_.prepare.locals.emplace_back(m_.constants[k].name, m_.constants[k].value.subs(fold_));
    m_.prepare.outputs.push_back({"c", static_cast<int>(k), sym(m_.constants[k].name)});
  }
}

Routine ModelBuilder::routine(std::string name, std::string doc, std::vector<Argument> args, std::vector<InputBinding> ins) const {
  Routine r;
  r.name = std::move(name);
  r.doc = std::move(doc);
  r.arguments = std::move(args);
  r.inputs = std::move(ins);
  return r;
}

void ModelBuilder::add_dynamics_routines(const std::vector<ex>& rhs_shared, const std::string& rhs_doc,
                                         const std::vector<Intermediate>& intermediates) {
  GiNaC::exmap expand_shared;
  for (const auto& e : intermediates) expand_shared[e.symbol] = e.value;
  std::vector<ex> rhs;
  for (const ex& r : rhs_shared) rhs.push_back(expand_shared.empty() ? r : r.subs(expand_shared));
  const std::vector<ex>& state = state_;
  const std::vector<ex>& inputs = inputs_;
  const std::vector<ex>& params = params_;
  const std::vector<std::string> param_names = names_of(params_);
  Model& m = m_;
  const int nx = static_cast<int>(state.size()), nu = static_cast<int>(inputs.size()), np = static_cast<int>(params.size());
  const Argument ax = arg_x(), au = arg_u(), ac = arg_c(), ap = arg_p();
  const InputBinding bx = bx_, bu = bu_, bc = bc_, bp = bp_;

  Routine r_rhs = routine("rhs", rhs_doc, {ax, au, ac, {"xdot", true, "nx", "state derivative; may alias x"}}, {bx, bu, bc});
  for (int i = 0; i < nx; ++i) r_rhs.outputs.push_back({"xdot", i, rhs[static_cast<size_t>(i)]});

  Routine r_jx = routine("jac_x", "Jacobian J[i*nx + j] = d xdot_i / d x_j (row-major).",
                         {ax, au, ac, {"J", true, "nx*nx", "row-major"}}, {bx, bu, bc});
  Routine r_both = routine("rhs_jac_x", "rhs and jac_x in one call; they share temporaries.",
                           {ax, au, ac, {"xdot", true, "nx", "state derivative"}, {"J", true, "nx*nx", "row-major"}}, {bx, bu, bc});
  for (int i = 0; i < nx; ++i) r_both.outputs.push_back({"xdot", i, rhs[static_cast<size_t>(i)]});
  // Each row's partials by the states and the inputs in one walk of the row.
  std::vector<GiNaC::symbol> wrt;
  for (const ex& x : state) wrt.push_back(GiNaC::ex_to<GiNaC::symbol>(x));
  for (const ex& u : inputs) wrt.push_back(GiNaC::ex_to<GiNaC::symbol>(u));
  std::vector<std::vector<ex>> partials;
  for (int i = 0; i < nx; ++i) partials.push_back(gradient(rhs[static_cast<size_t>(i)], wrt));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nx; ++j) {
      const ex& d = partials[static_cast<size_t>(i)][static_cast<size_t>(j)];
      r_jx.outputs.push_back({"J", i * nx + j, d});
      r_both.outputs.push_back({"J", i * nx + j, d});
    }

  Routine r_ju = routine("jac_u", "Jacobian J[i*nu + j] = d xdot_i / d u_j (row-major).",
                         {ax, au, ac, {"J", true, "nx*nu", "row-major"}}, {bx, bu, bc});
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nu; ++j) r_ju.outputs.push_back({"J", i * nu + j, partials[static_cast<size_t>(i)][static_cast<size_t>(nx + j)]});

  // jac_p: d xdot / d p through the prepared constants, d c_k/d p_j = de_k/dp_j + sum_l de_k/dc_l dc_l/dp_j.
  Routine r_jp = routine("jac_p", "Jacobian J[i*np + j] = d xdot_i / d p_j (row-major), through prepare().",
                         {ax, au, ap, ac, {"J", true, "nx*np", "row-major"}}, {bx, bu, bp, bc});
  const GiNaC::exmap& fold = fold_;
  if (!reverse_parameter_jacobian(r_jp, rhs_shared, intermediates)) {
    // Forward accumulation over the constants rhs needs, in definition order. Each constant's direct
    // dependencies and partials are computed once, not once per parameter.
    const std::set<std::string> need = constant_closure(rhs, m.constants);
    struct Needed {
      GiNaC::symbol symbol;
      std::vector<ex> d;  // d c / d p_j (a local's symbol, or 0)
    };
    std::vector<Needed> done;
    std::map<std::string, size_t> index;
    // A partial de/dc that is more than a number times a symbol becomes a named local (part_<e>_wrt_<c>): it
    // multiplies dc/dp_j for every parameter, and written out it would be copied into each of them (a 3-wheel sphere
    // with every number a parameter gave a 12 MB jac_p).
    auto simple = [](const ex& d) {
      if (GiNaC::is_a<GiNaC::numeric>(d) || GiNaC::is_a<GiNaC::symbol>(d)) return true;
      return GiNaC::is_a<GiNaC::mul>(d) && d.nops() == 2 &&
             ((GiNaC::is_a<GiNaC::numeric>(d.op(0)) && GiNaC::is_a<GiNaC::symbol>(d.op(1))) ||
              (GiNaC::is_a<GiNaC::numeric>(d.op(1)) && GiNaC::is_a<GiNaC::symbol>(d.op(0))));
    };
    std::map<std::string, size_t> param_index;
    for (size_t j = 0; j < param_names.size(); ++j) param_index[param_names[j]] = j;
    struct Partials {
      std::vector<std::pair<size_t, ex>> by_quantity;  // (index into done, de/dc) for each quantity e uses directly
      std::vector<char> has_parameter;                 // e contains p_j itself
    };
    auto partials = [&](const ex& e, const std::string& owner) {
      Partials out;
      out.has_parameter.assign(params.size(), 0);
      std::set<std::string> names;
      for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it)) names.insert(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
      for (const auto& n : names) {
        if (auto j = param_index.find(n); j != param_index.end()) out.has_parameter[j->second] = 1;
        auto k = index.find(n);
        if (k == index.end()) continue;
        bool used = false;
        for (const ex& d : done[k->second].d) used = used || !d.is_zero();
        if (!used) continue;
        ex d = GiNaC::expand(derivative(e, done[k->second].symbol));
        if (!simple(d) && !owner.empty()) {
          const std::string local = "part_" + owner + "_wrt_" + n.substr(2);
          r_jp.locals.emplace_back(local, d);
          d = sym(local);
        }
        out.by_quantity.emplace_back(k->second, d);
      }
      return out;
    };
    auto chain = [&](const ex& e, const Partials& parts, int j) {
      // Only by the parameters e contains: differentiating a large constant by one it lacks still walks all of it.
      ex s = parts.has_parameter[static_cast<size_t>(j)] ? derivative(e, GiNaC::ex_to<GiNaC::symbol>(params[static_cast<size_t>(j)])) : ex(0);
      for (const auto& [k, de] : parts.by_quantity)
        if (!done[k].d[static_cast<size_t>(j)].is_zero()) s += de * done[k].d[static_cast<size_t>(j)];
      return GiNaC::expand(s);
    };
    // A quantity's derivatives by every parameter, each nonzero one a local d_<stem>_by_<parameter> (a double
    // underscore would be a reserved identifier in C++); partials by the quantities before it named for `owner`.
    auto accumulate = [&](const std::string& name, const std::string& stem, const ex& e, const std::string& owner) {
      const auto parts = partials(e, owner);
      Needed nd{GiNaC::ex_to<GiNaC::symbol>(sym(name)), std::vector<ex>(static_cast<size_t>(np))};
      for (int k = 0; k < np; ++k) {
        const ex s = chain(e, parts, k);
        if (s.is_zero()) continue;
        const std::string local = "d_" + stem + "_by_" + param_names[static_cast<size_t>(k)];
        r_jp.locals.emplace_back(local, s);
        nd.d[static_cast<size_t>(k)] = sym(local);
      }
      index[name] = done.size();
      done.push_back(nd);
    };
    for (const auto& c : m.constants)
      if (need.count(c.name)) accumulate(c.name, c.name.substr(2), c.value.subs(fold), c.name.substr(2));
    // The intermediates: a local each (the rows' partials by them use them), then their derivatives as above.
    for (const auto& sh : intermediates) {
      const std::string name = GiNaC::ex_to<GiNaC::symbol>(sh.symbol).get_name();
      const ex e = sh.value.subs(fold);
      r_jp.locals.emplace_back(name, e);
      accumulate(name, name, e, "");
    }
    for (int i = 0; i < nx; ++i) {
      const ex& row = rhs_shared[static_cast<size_t>(i)];
      const auto parts = partials(row, "");
      for (int j = 0; j < np; ++j) r_jp.outputs.push_back({"J", i * np + j, chain(row, parts, j)});
    }
  }

  // jac_p is built from the rows as derived (through the constants they use); the others are called per step.
  hoist_coefficients({&r_rhs, &r_jx, &r_both, &r_ju});
  m.routines.insert(m.routines.begin(), {r_rhs, r_jx, r_both, r_ju, r_jp});
}

void ModelBuilder::hoist_coefficients(const std::vector<Routine*>& routines) {
  std::set<std::string> names;
  for (const auto& c : m_.constants) names.insert(c.name);
  CoefficientHoister h(names, "coef");
  for (Routine* r : routines) {
    h.begin_routine();
    for (Output& o : r->outputs) o.value = h.collect(o.value, r->locals);
  }
  for (const auto& [name, value] : h.new_constants())
    m_.constants.push_back({name, value, "coefficient of a state part in rhs or its Jacobians"});
  finish_constants();
  for (Routine* r : routines) {
    for (InputBinding& in : r->inputs)
      if (in.argument == "c") in = bc_;
    // A matrix that is at least a quarter exact zeros: cleared by one loop (a few vector stores), then written
    // where nonzero. Still every entry is written, as the ABI promises.
    std::map<std::string, std::pair<int, int>> zeros;  // argument -> (zero entries, entries)
    for (const Output& o : r->outputs) {
      auto& z = zeros[o.argument];
      z.first += o.value.is_zero();
      ++z.second;
    }
    for (const auto& entry : zeros) {
      const std::string& argument = entry.first;  // a named variable: clang 14 cannot capture a structured binding
      const auto& z = entry.second;
      if (argument == "xdot" || 4 * z.first < z.second) continue;
      r->zero_fill.push_back(argument + ":" + std::to_string(z.second));
      r->outputs.erase(std::remove_if(r->outputs.begin(), r->outputs.end(),
                                      [&](const Output& o) { return o.argument == argument && o.value.is_zero(); }),
                       r->outputs.end());
    }
  }
}

}  // namespace omnigen::emit
