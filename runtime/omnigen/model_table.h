/* The model table, layout version 1: one generated model for type-erased, double-precision use (omnigen::AnyModel,
   a model compiled into a shared library, a C caller). Every generated header ends with this definition (the same
   text, behind the same guard) and one table, omnigen::models::<name>::table. Sizes and names are those of the
   header's namespace; arrays are row-major as documented at the top of the header; a routine the header does not
   have is a null pointer. Bump the version (and the guard) whenever the layout changes. */
#ifndef OMNIGEN_MODEL_TABLE_V1
#define OMNIGEN_MODEL_TABLE_V1
#define OMNIGEN_MODEL_TABLE_VERSION 1
#ifdef __cplusplus
extern "C" {
#endif
typedef struct omnigen_model_table_v1 {
  int version;                   /* OMNIGEN_MODEL_TABLE_VERSION */
  const char* name;              /* the model (namespace) name */
  const char* formalism;         /* quasi, chaplygin, pseudoinverse, pseudoinverse_nh */
  const char* surface;           /* plane, sphere */
  const char* generator_version; /* omnigen version that wrote the header */
  const char* spec_hash;         /* FNV-1a 64 of the spec text, 16 hex digits */
  int nx, nu, np, nc, nw;        /* states, inputs, parameters, prepared constants, wheels */
  int nz;                        /* body accelerations zdot read by inverse_dynamics and regressor (0: neither) */
  int ntheta, nbase;             /* regressor: parameters it is linear in, base parameters (0: no regressor) */
  int nintegrals;                /* outputs of integrals (0: no integrals) */
  const char* const* state_names;
  const char* const* state_units;
  const char* const* input_names;
  const char* const* input_units;
  const char* const* param_names;
  const char* const* param_units; /* "" where the spec gives none */
  const double* default_params;
  const char* const* wheel_names;
  const char* const* theta_names; /* ntheta; null without a regressor, as the next three */
  const int* theta_index;
  const int* base_columns;
  const char* const* base_formulas;
  void (*prepare)(const double* p, double* c);
  void (*rhs)(const double* x, const double* u, const double* c, double* xdot);
  void (*jac_x)(const double* x, const double* u, const double* c, double* J);
  void (*rhs_jac_x)(const double* x, const double* u, const double* c, double* xdot, double* J);
  void (*jac_u)(const double* x, const double* u, const double* c, double* J);
  void (*jac_p)(const double* x, const double* u, const double* p, const double* c, double* J);
  void (*wheel_rates)(const double* x, const double* c, double* rates);
  void (*body_velocity)(const double* x, const double* c, double* z);
  void (*reactions)(const double* x, const double* u, const double* c, double* lambda);
  void (*energy)(const double* x, const double* c, double* E);
  void (*potential_energy)(const double* x, const double* c, double* U);
  void (*integrals)(const double* x, const double* c, double* F);
  void (*inverse_dynamics)(const double* x, const double* zdot, const double* c, double* u);
  void (*regressor)(const double* x, const double* zdot, const double* u, const double* p, double* Y, double* bu);
  void (*base_parameters)(const double* p, double* beta);
  /* Contact (quasi-velocity and Chaplygin headers of plane vehicles, sphere headers): ground force per wheel,
     F[2 nw] (Fx, Fy, body frame) on the plane, F[3 nw] (the tangential force, body axes) on a sphere (surface
     "sphere"); normal loads N[nw], friction coefficients mu[nw] (0 where the spec gives none), whether the spec
     gives the CoM height (plane; 0 on a sphere). */
  void (*contact_forces)(const double* x, const double* u, const double* c, double* F);
  void (*normal_loads)(const double* x, const double* u, const double* c, double* N);
  void (*friction_coefficients)(const double* c, double* mu);
  int com_height_given;
  /* Sphere headers: unit vector from the sphere's centre to each wheel's contact, body frame, d[3 nw]; else null. */
  void (*contact_directions)(const double* c, double* d);
} omnigen_model_table_v1;
#ifdef __cplusplus
}
#endif
#endif /* OMNIGEN_MODEL_TABLE_V1 */
