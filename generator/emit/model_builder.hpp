// What every formalism's model builder shares: parameters (with folding), prepared constants (hoisting matrices,
// inverses), and the routines that follow mechanically from rhs (jac_x, rhs_jac_x, jac_u, jac_p).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "emit/model.hpp"
#include "spec/spec.hpp"

namespace omnigen::emit {

struct EmitOptions {
  std::vector<std::string> fold;  // parameter names folded to their spec values ("all" folds every one)
  std::string command;            // how the header was produced, for its banner
};

class ModelBuilder {
 public:
  ModelBuilder(const Spec& spec, const std::string& formalism, const EmitOptions& options);

  Model& model() { return m_; }
  const GiNaC::exmap& fold() const { return fold_; }
  GiNaC::matrix folded(const GiNaC::matrix& M) const { return GiNaC::ex_to<GiNaC::matrix>(M.subs(fold_)); }

  void set_state(const std::vector<GiNaC::ex>& symbols, const std::vector<Named>& info);
  void set_inputs(const std::vector<GiNaC::ex>& symbols, const std::vector<Named>& info);

  // Prepared constants. hoist: each entry of M that is not a plain number becomes c_<name>_<i>_<j> (equal entries
  // share one). inverse: of a matrix of constants, by cofactors up to 3x3, by a Cholesky chain above (the
  // matrices inverted here are mass matrices, symmetric positive definite).
  GiNaC::matrix hoist(const std::string& name, const GiNaC::matrix& M, const std::string& doc);
  GiNaC::ex constant(const std::string& name, const GiNaC::ex& value, const std::string& doc);
  GiNaC::matrix inverse(const std::string& name, const GiNaC::matrix& M, const std::string& doc);
  // The minimum-norm right inverse G^T (G G^T)^-1 of the input matrix (constants GGt, GGtinv, Gpinv), for
  // inverse_dynamics; G must have full row rank.
  GiNaC::matrix input_right_inverse(const GiNaC::matrix& G);

  // After all constants: the prepare routine and input bindings for the routines below.
  void finish_constants();

  const InputBinding& x() const { return bx_; }
  const InputBinding& u() const { return bu_; }
  const InputBinding& c() const { return bc_; }
  const InputBinding& p() const { return bp_; }
  Argument arg_x() const { return {"x", false, "nx", "state, order of state_names"}; }
  Argument arg_u() const { return {"u", false, "nu", "inputs (axle torques), order of input_names"}; }
  Argument arg_c() const { return {"c", false, "nc", "prepared constants from prepare()"}; }
  Argument arg_p() const { return {"p", false, "np", "parameters"}; }

  Routine routine(std::string name, std::string doc, std::vector<Argument> args, std::vector<InputBinding> ins) const;

  // A quantity of the state, inputs and constants that the state derivative shares between its rows (e.g.
  // Chaplygin's P_s): rhs may be written in its symbol.
  struct Intermediate {
    GiNaC::ex symbol, value;
  };
  // rhs, jac_x, rhs_jac_x, jac_u, jac_p from the state derivative (in state, inputs, constants and the
  // intermediates). rhs, jac_x and jac_u see the intermediates substituted; jac_p differentiates through them
  // (d rhs/d p = direct + sum_e d rhs/d e * d e/d p), which keeps it linear in their size instead of a product.
  void add_dynamics_routines(const std::vector<GiNaC::ex>& rhs, const std::string& rhs_doc,
                             const std::vector<Intermediate>& intermediates = {});

 private:
  // jac_p by reverse accumulation (adjoints of the prepared constants per row of xdot) when that needs clearly fewer
  // locals than the forward sweep (one per constant and parameter); false (r untouched) otherwise.
  bool reverse_parameter_jacobian(Routine& r, const std::vector<GiNaC::ex>& rows, const std::vector<Intermediate>& intermediates) const;

  // The per-call routines' outputs as sums of (constant coefficient) x (state part), each coefficient that is more
  // than a number or a constant a new prepared constant (coefficients.hpp); prepare() and the routines' c binding
  // are rebuilt. A matrix output that is mostly zeros is cleared first and written where nonzero.
  void hoist_coefficients(const std::vector<Routine*>& routines);

  Model m_;
  GiNaC::exmap fold_;
  std::vector<GiNaC::ex> params_, state_, inputs_;
  InputBinding bx_, bu_, bc_, bp_;
};

std::vector<std::string> names_of(const std::vector<GiNaC::ex>& symbols);
GiNaC::matrix column(const std::vector<GiNaC::ex>& v);

}  // namespace omnigen::emit
