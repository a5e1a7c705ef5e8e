// One translation unit per generated model (compiled by tests/bench/run with -DOG_HEADER="\"name.hpp\""
// -DOG_MODEL=name). It instantiates the header templates for double behind plain extern "C" functions with
// the SymPy peer's call shape f(state, torques, params, out), so the harness calls them through a pointer
// into another TU, exactly like the peer's functions: no inlining into the timing loop, no LTO.
#include OG_HEADER

namespace m = omnigen::models::OG_MODEL;

extern "C" {

void og_info(int* dims, const double** default_params, const char** name) {
  dims[0] = m::nx;
  dims[1] = m::nu;
  dims[2] = m::np;
  dims[3] = m::nc;
  *default_params = m::default_params.data();
  *name = m::model_name;
}

void og_prepare(const double* p, double* c) { m::prepare<double>(p, c); }

void og_rhs(const double* x, const double* u, const double* c, double* xdot) { m::rhs<double>(x, u, c, xdot); }

void og_jac_x(const double* x, const double* u, const double* c, double* J) { m::jac_x<double>(x, u, c, J); }

}  // extern "C"
