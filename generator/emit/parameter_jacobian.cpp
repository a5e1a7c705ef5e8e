// jac_p by reverse accumulation. The forward sweep (ModelBuilder::add_dynamics_routines) writes d c/d p_j for every
// prepared constant c and parameter p_j: with B^+ mixing every wheel, each of random8's 533 constants depends on all
// 68 parameters, ~36 000 locals. Reverse: for each row i of xdot the adjoints a_q = d xdot_i / d q of the quantities q
// (constants, then the intermediates) it depends on, from the last to the first,
//     a_q = d xdot_i/dq (direct) + sum over the quantities u that use q of a_u * du/dq,
// and then J[i][j] = d xdot_i/d p_j (direct) + sum_q a_q * dq/dp_j. The locals are one per row and quantity plus the
// direct partials, so this is chosen when it needs clearly fewer of them than the forward sweep would (many
// parameters, few rows); the bundled specs, with few parameters, keep the forward sweep.
#include <map>
#include <set>

#include "emit/model_builder.hpp"
#include "symbolic/derivative.hpp"
#include "symbolic/symbols.hpp"

namespace omnigen::emit {

using GiNaC::ex;

namespace {

// A number, a symbol, or a number times a symbol: written out where used rather than named.
bool simple(const ex& d) {
  if (GiNaC::is_a<GiNaC::numeric>(d) || GiNaC::is_a<GiNaC::symbol>(d)) return true;
  return GiNaC::is_a<GiNaC::mul>(d) && d.nops() == 2 &&
         ((GiNaC::is_a<GiNaC::numeric>(d.op(0)) && GiNaC::is_a<GiNaC::symbol>(d.op(1))) ||
          (GiNaC::is_a<GiNaC::numeric>(d.op(1)) && GiNaC::is_a<GiNaC::symbol>(d.op(0))));
}

struct Quantity {
  std::string stem;           // name without c_ (constants) or as is (intermediates)
  GiNaC::symbol symbol;
  ex value;                   // folded
  std::vector<size_t> uses;   // earlier quantities its value contains
  std::vector<size_t> params; // parameters its value contains
  std::vector<char> reach;    // the parameters it depends on, directly or through others
  size_t reached = 0;         // how many
};

}  // namespace

bool ModelBuilder::reverse_parameter_jacobian(Routine& r, const std::vector<ex>& rows,
                                              const std::vector<Intermediate>& intermediates) const {
  const size_t np = params_.size();
  if (np == 0) return false;
  std::map<std::string, size_t> param_index;
  for (size_t j = 0; j < np; ++j) param_index[GiNaC::ex_to<GiNaC::symbol>(params_[j]).get_name()] = j;

  std::vector<Quantity> qs;
  std::map<std::string, size_t> index;
  auto add_quantity = [&](const std::string& name, const std::string& stem, const ex& value) {
    Quantity q{stem, GiNaC::ex_to<GiNaC::symbol>(sym(name)), value, {}, {}, std::vector<char>(np, 0), 0};
    for (const auto& n : symbol_names(value)) {
      if (auto j = param_index.find(n); j != param_index.end()) q.params.push_back(j->second), q.reach[j->second] = 1;
      if (auto k = index.find(n); k != index.end()) q.uses.push_back(k->second);
    }
    for (size_t k : q.uses)
      for (size_t j = 0; j < np; ++j) q.reach[j] = q.reach[j] || qs[k].reach[j];
    for (char c : q.reach) q.reached += c != 0;
    index[name] = qs.size();
    qs.push_back(std::move(q));
  };
  for (const auto& c : m_.constants) add_quantity(c.name, c.name.substr(2), c.value.subs(fold_));
  for (const auto& sh : intermediates) {
    const std::string name = GiNaC::ex_to<GiNaC::symbol>(sh.symbol).get_name();
    add_quantity(name, name, sh.value.subs(fold_));
  }

  // The quantities each row depends on (and that depend on a parameter), and the two sweeps' sizes.
  struct Row {
    std::vector<size_t> uses, params;
    std::vector<char> upstream;
  };
  std::vector<Row> rs(rows.size());
  std::vector<char> needed(qs.size(), 0);
  size_t reverse_size = 0, forward_size = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    Row& row = rs[i];
    for (const auto& n : symbol_names(rows[i])) {
      if (auto j = param_index.find(n); j != param_index.end()) row.params.push_back(j->second);
      if (auto k = index.find(n); k != index.end() && qs[k->second].reached) row.uses.push_back(k->second);
    }
    row.upstream.assign(qs.size(), 0);
    std::vector<size_t> work = row.uses;
    while (!work.empty()) {
      const size_t q = work.back();
      work.pop_back();
      if (row.upstream[q]) continue;
      row.upstream[q] = 1;
      ++reverse_size;
      for (size_t l : qs[q].uses)
        if (qs[l].reached) work.push_back(l);
    }
    for (size_t q = 0; q < qs.size(); ++q) needed[q] = needed[q] || row.upstream[q];
  }
  for (size_t q = 0; q < qs.size(); ++q)
    if (needed[q]) forward_size += qs[q].reached, reverse_size += qs[q].params.size();
  if (2 * reverse_size >= forward_size) return false;

  // The intermediates are locals (the rows' partials by the quantities may contain them).
  for (const auto& sh : intermediates) r.locals.emplace_back(GiNaC::ex_to<GiNaC::symbol>(sh.symbol).get_name(), sh.value.subs(fold_));
  auto named = [&](const std::string& name, const ex& value) {
    if (simple(value)) return value;
    r.locals.emplace_back(name, value);
    return ex(sym(name));
  };
  // Direct partials of the needed quantities: by the earlier quantities they use, and by the parameters.
  std::vector<std::vector<std::pair<size_t, ex>>> by_quantity(qs.size());
  std::vector<std::vector<std::pair<size_t, ex>>> by_parameter(qs.size());
  // The partials of e by the quantities `uses` (those reached) and the parameters `params`, in one walk of e.
  auto partials = [&](const ex& e, const std::vector<size_t>& uses, const std::vector<size_t>& params) {
    std::vector<GiNaC::symbol> wrt;
    for (size_t l : uses)
      if (qs[l].reached) wrt.push_back(qs[l].symbol);
    for (size_t j : params) wrt.push_back(GiNaC::ex_to<GiNaC::symbol>(params_[j]));
    return gradient(e, wrt);
  };
  for (size_t q = 0; q < qs.size(); ++q) {
    if (!needed[q]) continue;
    const std::vector<ex> g = partials(qs[q].value, qs[q].uses, qs[q].params);
    size_t k = 0;
    for (size_t l : qs[q].uses)
      if (qs[l].reached) {
        const ex d = GiNaC::expand(g[k++]);
        if (!d.is_zero()) by_quantity[q].emplace_back(l, named("part_" + qs[q].stem + "_wrt_" + qs[l].stem, d));
      }
    for (size_t j : qs[q].params) {
      const ex d = GiNaC::expand(g[k++]);
      if (!d.is_zero()) by_parameter[q].emplace_back(j, named("part_" + qs[q].stem + "_by_" + GiNaC::ex_to<GiNaC::symbol>(params_[j]).get_name(), d));
    }
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& row = rs[i];
    const std::vector<ex> g = partials(rows[i], row.uses, row.params);  // row.uses are all reached
    std::vector<GiNaC::exvector> adjoint(qs.size());  // terms, summed once when the quantity is reached
    size_t k = 0;
    for (size_t q : row.uses) adjoint[q].push_back(g[k++]);
    std::vector<GiNaC::exvector> J(np);
    for (size_t j : row.params) J[j].push_back(g[k++]);
    for (size_t q = qs.size(); q-- > 0;) {
      if (!row.upstream[q]) continue;
      const ex a = GiNaC::expand(GiNaC::add(adjoint[q]));
      if (a.is_zero()) continue;
      const ex a_name = named("part_xdot" + std::to_string(i) + "_wrt_" + qs[q].stem, a);
      for (const auto& [l, d] : by_quantity[q]) adjoint[l].push_back(a_name * d);
      for (const auto& [j, d] : by_parameter[q]) J[j].push_back(a_name * d);
    }
    for (size_t j = 0; j < np; ++j) r.outputs.push_back({"J", static_cast<int>(i * np + j), GiNaC::expand(GiNaC::add(J[j]))});
  }
  return true;
}

}  // namespace omnigen::emit
