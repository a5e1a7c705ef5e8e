// Constant coefficients of the per-call routines, hoisted into prepare(). An output such as
//     xdot_3 = v2 w Sinv_02 P_02 + v2 w Sinv_00 P_00 - v1 w Sinv_01 P_00 + ...
// costs three or four multiplies per term, and the compiler may not regroup them (no -ffast-math: a*(b*x) is not
// (a*b)*x). Written as a sum over its distinct state parts m_k (products of states, inputs and functions of them)
// with coefficients K_k that depend on prepared constants only,
//     xdot_3 = K_0 m_0 + K_1 m_1 + ...,   m_0 = v2 w, K_0 = Sinv_02 P_02 + Sinv_00 P_00,
// each term is one multiply-add: K_k becomes a new prepared constant (when it is more than a number or a plain
// constant) and m_k a named local of the routine, shared by every output that has it. The names follow the
// structural order of the Dag (expr_dag.hpp), never GiNaC's run-dependent term order.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "emit/expr_dag.hpp"

namespace omnigen::emit {

class CoefficientHoister {
 public:
  // constants: the names of the prepared constants (the symbols a coefficient may contain); new ones are named
  // c_<stem>_0, c_<stem>_1, ... in the order they are first needed.
  CoefficientHoister(std::set<std::string> constants, std::string stem);

  // e rewritten as sum_k K_k m_k; terms whose K_k are the same constant up to sign as K (m_1 - m_2 ...). A state
  // part that is a product or a sum becomes a local of the routine (appended to `locals`, named sp<k>; one per
  // distinct value in the routine). Call begin_routine() before the first output of each routine; the constants
  // are shared between routines.
  GiNaC::ex collect(const GiNaC::ex& e, std::vector<std::pair<std::string, GiNaC::ex>>& locals);
  void begin_routine();

  // The constants made so far, in definition order (each value in earlier constants only).
  const std::vector<std::pair<std::string, GiNaC::ex>>& new_constants() const { return new_constants_; }

 private:
  bool is_constant(const GiNaC::ex& e) const;
  std::uint64_t hash(const GiNaC::ex& e) { return dag_.node(dag_.from_ex(e)).hash; }
  GiNaC::ex coefficient(const GiNaC::ex& k);        // k (expanded) as a number, ± a constant, or a new constant
  GiNaC::ex named(const GiNaC::ex& value);          // a new constant of that value, or the one made before
  GiNaC::ex state_part(const GiNaC::ex& m, std::vector<std::pair<std::string, GiNaC::ex>>& locals);

  std::set<std::string> constants_;
  std::string stem_;
  Dag dag_;  // structural, run-independent hashes: the order in which terms are visited, hence the names
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> by_value_;  // looked up only, never iterated
  std::vector<std::pair<std::string, GiNaC::ex>> new_constants_;
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> locals_;     // this routine's state parts -> their symbols
  int local_count_ = 0;
};

}  // namespace omnigen::emit
