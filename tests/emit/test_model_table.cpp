// The model table every generated header ends with (omnigen/model_table.h) against the header's own namespace,
// for every committed header and one of each other formalism: sizes, names and units (the units read from the
// header's comment block, an independent rendering), which routines are there (read from the header's text: a
// routine defined in the header has a pointer, every other slot is null), and each routine's output through the
// table against the namespace's type on random inputs. Also what AnyModel reads from it.
#include <doctest/doctest.h>

#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "omnigen/any_model.hpp"
#include "omnigen/model.hpp"

#include "borisov2015_mecanum.hpp"
#include "hex6.hpp"
#include "kiwi3.hpp"
#include "omni4_x.hpp"
#include "random5_chaplygin.hpp"
#include "sphere_fig8b.hpp"
#include "sphere_quat.hpp"
#include "zeidis2019.hpp"
#include "zeidis2019_folded.hpp"
#include "zeidis2019_pinv.hpp"
#include "zeidis2019_pinv_nh.hpp"

namespace {

struct HeaderText {
  std::set<std::string> routines;                   // every `void name(` defined after `template <class T>`
  std::vector<std::string> state_units, input_units, param_units;  // from the comment block at the top
};

HeaderText read_header(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot read ", path);
  HeaderText h;
  std::string line, previous;
  const std::regex routine(R"(^void ([a-z_]+)\()"), state(R"(^//     x\[\d+\] \S+ \[([^\]]*)\])"),
      input(R"(^//     u\[\d+\] \S+ \[([^\]]*)\])"), param(R"(^//     p\[\d+\] \S+ = \S+(?: \[([^\]]*)\])?)");
  std::smatch m;
  while (std::getline(in, line)) {
    if (previous == "template <class T>" && std::regex_search(line, m, routine)) h.routines.insert(m[1]);
    if (std::regex_search(line, m, state)) h.state_units.push_back(m[1]);
    if (std::regex_search(line, m, input)) h.input_units.push_back(m[1]);
    if (std::regex_search(line, m, param)) h.param_units.push_back(m[1]);
    previous = line;
  }
  return h;
}

std::vector<double> random_vector(std::mt19937& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> d(lo, hi);
  std::vector<double> v(static_cast<size_t>(n) + 1);  // +1: n may be 0
  for (auto& x : v) x = d(rng);
  return v;
}

// The same routine through the table (f) and through the header's type (g), on the same inputs: equal outputs.
template <class F, class G, class... In>
void same_output(const char* what, F f, G g, int n_out, In... in) {
  std::vector<double> a(static_cast<size_t>(n_out) + 1, 0.0), b(static_cast<size_t>(n_out) + 1, 1.0);
  f(in..., a.data());
  g(in..., b.data());
  for (int i = 0; i < n_out; ++i) CHECK_MESSAGE(a[static_cast<size_t>(i)] == b[static_cast<size_t>(i)], what, " output ", i);
}

template <class M>
void check_table(const omnigen_model_table_v1& t, const std::string& header_path, const char* surface) {
  INFO("header ", header_path);
  const HeaderText h = read_header(header_path);
  CHECK(t.version == OMNIGEN_MODEL_TABLE_VERSION);
  CHECK(std::string(t.name) == M::model_name);
  CHECK(std::string(t.formalism) == M::formalism);
  CHECK(std::string(t.surface) == surface);
  CHECK(std::string(t.generator_version) == OMNIGEN_VERSION);
  CHECK(std::string(t.spec_hash).size() == 16);
  CHECK(t.nx == M::nx);
  CHECK(t.nu == M::nu);
  CHECK(t.np == M::np);
  CHECK(t.nc == M::nc);
  CHECK(t.nw == M::nw);
  for (int i = 0; i < M::nx; ++i) CHECK(std::string(t.state_names[i]) == M::state_names[static_cast<size_t>(i)]);
  for (int i = 0; i < M::nu; ++i) CHECK(std::string(t.input_names[i]) == M::input_names[static_cast<size_t>(i)]);
  for (int i = 0; i < M::np; ++i) CHECK(std::string(t.param_names[i]) == M::param_names[static_cast<size_t>(i)]);
  for (int i = 0; i < M::nw; ++i) CHECK(std::string(t.wheel_names[i]) == M::wheel_names[static_cast<size_t>(i)]);
  for (int i = 0; i < M::np; ++i) CHECK(t.default_params[i] == M::default_params[static_cast<size_t>(i)]);
  REQUIRE(h.state_units.size() == static_cast<size_t>(t.nx));
  REQUIRE(h.input_units.size() == static_cast<size_t>(t.nu));
  REQUIRE(h.param_units.size() == static_cast<size_t>(t.np));
  for (int i = 0; i < t.nx; ++i) CHECK(h.state_units[static_cast<size_t>(i)] == t.state_units[i]);
  for (int i = 0; i < t.nu; ++i) CHECK(h.input_units[static_cast<size_t>(i)] == t.input_units[i]);
  for (int i = 0; i < t.np; ++i) CHECK(h.param_units[static_cast<size_t>(i)] == t.param_units[i]);

  // A pointer exactly where the header defines the routine.
  const std::vector<std::pair<std::string, bool>> slots = {
      {"prepare", t.prepare}, {"rhs", t.rhs}, {"jac_x", t.jac_x}, {"rhs_jac_x", t.rhs_jac_x}, {"jac_u", t.jac_u},
      {"jac_p", t.jac_p}, {"wheel_rates", t.wheel_rates}, {"body_velocity", t.body_velocity},
      {"reactions", t.reactions}, {"energy", t.energy}, {"potential_energy", t.potential_energy},
      {"integrals", t.integrals}, {"inverse_dynamics", t.inverse_dynamics}, {"regressor", t.regressor},
      {"base_parameters", t.base_parameters}, {"contact_forces", t.contact_forces}, {"normal_loads", t.normal_loads},
      {"friction_coefficients", t.friction_coefficients}, {"contact_directions", t.contact_directions}};
  std::set<std::string> in_table;
  for (const auto& slot : slots) {  // no structured binding: doctest's messages capture it (clang 14 refuses)
    const std::string& name = slot.first;
    const bool present = slot.second;
    CHECK_MESSAGE(present == (h.routines.count(name) == 1), name);
    if (present) in_table.insert(name);
  }
  CHECK(in_table == h.routines);  // no routine of the header is missing from the table

  std::mt19937 rng(14);
  for (int trial = 0; trial < 5; ++trial) {
    INFO("trial ", trial);
    std::vector<double> p(M::default_params.begin(), M::default_params.end());
    std::uniform_real_distribution<double> scale(0.8, 1.2);
    for (auto& v : p) v *= scale(rng);
    p.push_back(0);
    std::vector<double> ct(static_cast<size_t>(t.nc) + 1), cm(static_cast<size_t>(t.nc) + 1);
    t.prepare(p.data(), ct.data());
    M::prepare(p.data(), cm.data());
    for (int i = 0; i < t.nc; ++i) CHECK(ct[static_cast<size_t>(i)] == cm[static_cast<size_t>(i)]);
    const double* c = ct.data();
    std::vector<double> x = random_vector(rng, t.nx, -1, 1), u = random_vector(rng, t.nu, -0.5, 0.5),
                        zd = random_vector(rng, 3, -1, 1);
    const double *X = x.data(), *U = u.data(), *Z = zd.data(), *P = p.data();
    const int nx = t.nx, nu = t.nu, np = t.np, nw = t.nw;
    same_output("rhs", t.rhs, [](auto... a) { M::rhs(a...); }, nx, X, U, c);
    same_output("jac_x", t.jac_x, [](auto... a) { M::jac_x(a...); }, nx * nx, X, U, c);
    if constexpr (requires(const double* a, double* o) { M::rhs_jac_x(a, a, a, o, o); }) {
      std::vector<double> f1(static_cast<size_t>(nx)), J1(static_cast<size_t>(nx * nx)), f2 = f1, J2 = J1;
      t.rhs_jac_x(X, U, c, f1.data(), J1.data());
      M::rhs_jac_x(X, U, c, f2.data(), J2.data());
      CHECK(f1 == f2);
      CHECK(J1 == J2);
    }
    if constexpr (requires(const double* a, double* o) { M::jac_u(a, a, a, o); })
      same_output("jac_u", t.jac_u, [](auto... a) { M::jac_u(a...); }, nx * nu, X, U, c);
    if constexpr (requires(const double* a, double* o) { M::jac_p(a, a, a, a, o); })
      same_output("jac_p", t.jac_p, [](auto... a) { M::jac_p(a...); }, nx * np, X, U, P, c);
    same_output("wheel_rates", t.wheel_rates, [](auto... a) { M::wheel_rates(a...); }, nw, X, c);
    if constexpr (requires(const double* a, double* o) { M::body_velocity(a, a, o); })
      same_output("body_velocity", t.body_velocity, [](auto... a) { M::body_velocity(a...); }, 3, X, c);
    if constexpr (requires(const double* a, double* o) { M::reactions(a, a, a, o); })
      same_output("reactions", t.reactions, [](auto... a) { M::reactions(a...); }, nw, X, U, c);
    same_output("energy", t.energy, [](auto... a) { M::energy(a...); }, 1, X, c);
    if constexpr (requires(const double* a, double* o) { M::contact_forces(a, a, a, o); }) {
      // (Fx, Fy) per wheel on the plane, the tangential 3-vector on a sphere (model_table.h).
      const int per_wheel = std::string(t.surface) == "sphere" ? 3 : 2;
      same_output("contact_forces", t.contact_forces, [](auto... a) { M::contact_forces(a...); }, per_wheel * nw, X, U, c);
      same_output("normal_loads", t.normal_loads, [](auto... a) { M::normal_loads(a...); }, nw, X, U, c);
      same_output("friction_coefficients", t.friction_coefficients, [](auto... a) { M::friction_coefficients(a...); }, nw, c);
    }
    if constexpr (requires(const double* a, double* o) { M::contact_directions(a, o); })
      same_output("contact_directions", t.contact_directions, [](auto... a) { M::contact_directions(a...); }, 3 * nw, c);
    if constexpr (requires(const double* a, double* o) { M::potential_energy(a, a, o); })
      same_output("potential_energy", t.potential_energy, [](auto... a) { M::potential_energy(a...); }, 1, X, c);
    if constexpr (requires(const double* a, double* o) { M::integrals(a, a, o); }) {
      CHECK(t.nintegrals == 3);  // the header documents F[3]
      same_output("integrals", t.integrals, [](auto... a) { M::integrals(a...); }, t.nintegrals, X, c);
    } else {
      CHECK(t.nintegrals == 0);
    }
    if constexpr (requires(const double* a, double* o) { M::inverse_dynamics(a, a, a, o); }) {
      // zdot = (v1dot, v2dot, omegadot), the sphere's angular accelerations, or the wheel accelerations of the
      // Chaplygin (3) and pseudo-inverse (n = nx - 3) models' independent coordinates.
      CHECK((t.nz == 3 || t.nz == M::nx - 3));
      same_output("inverse_dynamics", t.inverse_dynamics, [](auto... a) { M::inverse_dynamics(a...); }, nu, X, Z, c);
    }
    if constexpr (requires(const double* a, double* o) { M::regressor(a, a, a, a, o, o); }) {
      CHECK(t.ntheta == M::ntheta);
      CHECK(t.nbase == M::nbase);
      for (int j = 0; j < M::ntheta; ++j) {
        CHECK(std::string(t.theta_names[j]) == M::theta_names[static_cast<size_t>(j)]);
        CHECK(t.theta_index[j] == M::theta_index[static_cast<size_t>(j)]);
      }
      for (int k = 0; k < M::nbase; ++k) {
        CHECK(std::string(t.base_formulas[k]) == M::base_formulas[static_cast<size_t>(k)]);
        CHECK(t.base_columns[k] == M::base_columns[static_cast<size_t>(k)]);
      }
      std::vector<double> Y1(static_cast<size_t>(3 * M::ntheta)), b1(3), Y2 = Y1, b2 = b1;
      t.regressor(X, Z, U, P, Y1.data(), b1.data());
      M::regressor(X, Z, U, P, Y2.data(), b2.data());
      CHECK(Y1 == Y2);
      CHECK(b1 == b2);
      same_output("base_parameters", t.base_parameters, [](auto... a) { M::base_parameters(a...); }, M::nbase, P);
    } else {
      CHECK(t.ntheta == 0);
      CHECK(t.theta_names == nullptr);
    }
  }

  // AnyModel reads the same.
  const omnigen::AnyModel a = omnigen::any_model(t);
  CHECK(a.name == M::model_name);
  CHECK(a.nx == M::nx);
  CHECK(a.state_names == std::vector<std::string>(M::state_names.begin(), M::state_names.end()));
  CHECK(a.param_units == h.param_units);
  CHECK(a.default_params == std::vector<double>(M::default_params.begin(), M::default_params.end()));
  CHECK((a.rhs == t.rhs));
  CHECK((a.regressor == t.regressor));
  CHECK((a.base_parameters == t.base_parameters));
  static_assert(omnigen::GeneratedModel<M>);
}

const std::string kGenerated = OMNIGEN_SOURCE_DIR "/generated/", kDerived = OMNIGEN_TEST_MODEL_DIR "/";

}  // namespace

TEST_CASE("model table: every committed header") {
  namespace m = omnigen::models;
  check_table<m::zeidis2019::model>(m::zeidis2019::table, kGenerated + "zeidis2019.hpp", "plane");
  check_table<m::borisov2015_mecanum::model>(m::borisov2015_mecanum::table, kGenerated + "borisov2015_mecanum.hpp", "plane");
  check_table<m::kiwi3::model>(m::kiwi3::table, kGenerated + "kiwi3.hpp", "plane");
  check_table<m::omni4_x::model>(m::omni4_x::table, kGenerated + "omni4_x.hpp", "plane");
  check_table<m::hex6::model>(m::hex6::table, kGenerated + "hex6.hpp", "plane");
  check_table<m::sphere_fig8b::model>(m::sphere_fig8b::table, kGenerated + "sphere_fig8b.hpp", "sphere");
}

TEST_CASE("model table: the other formalisms, a folded model, a sphere with a quaternion") {
  namespace m = omnigen::models;
  check_table<m::random5_chaplygin::model>(m::random5_chaplygin::table, kDerived + "random5_chaplygin.hpp", "plane");
  check_table<m::zeidis2019_pinv::model>(m::zeidis2019_pinv::table, kDerived + "zeidis2019_pinv.hpp", "plane");
  check_table<m::zeidis2019_pinv_nh::model>(m::zeidis2019_pinv_nh::table, kDerived + "zeidis2019_pinv_nh.hpp", "plane");
  check_table<m::zeidis2019_folded::model>(m::zeidis2019_folded::table, kDerived + "zeidis2019_folded.hpp", "plane");
  check_table<m::sphere_quat::model>(m::sphere_quat::table, kDerived + "sphere_quat.hpp", "sphere");
}

TEST_CASE("model table: a table of another layout version is refused") {
  omnigen_model_table_v1 t = omnigen::models::kiwi3::table;
  t.version = 2;
  CHECK_THROWS_AS(omnigen::any_model(t), std::invalid_argument);
}
