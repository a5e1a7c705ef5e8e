// omnigen check: the ranks and integrable/nonholonomic counts that follow from the mechanics
// (n constraints on 3 + n coordinates, rank 3 distribution, phi and n - 3 wheel combinations integrable, x and y
// not: closure rank 5), the zeidis2019 integrals of Zeidis Eq. (16), and an uncontrollable layout reported.
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "analysis/certificate.hpp"
#include "spec/spec.hpp"

using namespace omnigen;

namespace {
Certificate check(const std::string& spec_path, const std::vector<std::string>& independent = {}) {
  const Spec spec = parse_spec_file(spec_path);
  return make_certificate(spec, derive_plane(spec), independent);
}
}  // namespace

TEST_CASE("zeidis2019: 2 integrable relations, 2 nonholonomic constraints, closure rank 5 of 7") {
  const Certificate c = check(OMNIGEN_SOURCE_DIR "/specs/zeidis2019.yaml", {"fl", "fr", "rl"});
  CHECK(c.configuration_dim == 7);
  CHECK(c.constraint_rank == 4);
  CHECK(c.distribution_rank == 3);
  CHECK(c.closure_rank == 5);
  CHECK(c.reachable_dim == 5);
  REQUIRE(c.integrable.size() == 2);
  CHECK(c.integrable[0].rfind("phi = ", 0) == 0);
  CHECK(c.integrable[1].rfind("angle_rr = ", 0) == 0);
  CHECK(c.nonholonomic.size() == 2);
  CHECK(c.brackets.size() == 6);
  CHECK(c.controllable);
  CHECK(c.control.rank_G == 3);
  CHECK(c.control_fields_rank == 6);
  // r_c = 0 and a symmetric layout: Gamma = (4 J1/R^2) E, no offset, case 3.
  CHECK(c.free.kase == 3);
  CHECK(std::abs(c.free.gamma1 - 4 * 6.25e-4 / 0.0025) < 1e-12);
  const auto json = nlohmann::json::parse(certificate_json(c));
  CHECK(json["configuration_dim"] == 7);
  CHECK(json["distribution_rank"] == 3);
  CHECK(json["closure_rank"] == 5);
  CHECK(json["nonholonomic"] == 2);
  CHECK(json["controllable"] == true);
  CHECK(json["rank_G"] == 3);
  CHECK(json["free_motion"]["case"] == 3);
  CHECK(json["integrable"].size() == 2);
}

TEST_CASE("kiwi3 and hex6: ranks that follow from n") {
  const Certificate k = check(OMNIGEN_SOURCE_DIR "/specs/kiwi3.yaml");
  CHECK(k.configuration_dim == 6);
  CHECK(k.integrable.size() == 1);  // phi only: n - 3 = 0 wheel relations
  CHECK(k.nonholonomic.size() == 2);
  CHECK(k.distribution_rank == 3);
  CHECK(k.closure_rank == 5);
  const Certificate h = check(OMNIGEN_SOURCE_DIR "/specs/hex6.yaml");
  CHECK(h.configuration_dim == 9);
  CHECK(h.integrable.size() == 4);  // phi and n - 3 = 3 wheel relations
  CHECK(h.closure_rank == 5);
  CHECK(h.constraint_rank == 6);
}

TEST_CASE("a layout with all rollers parallel is reported uncontrollable, not crashed on") {
  const std::string text =
      "name: parallel\nparameters:\n  L: 0.2\nplatform: {mass: 4, inertia: 0.1}\nwheels:\n"
      "  - {name: a, position: [L, 0], drive_angle: 0, radius: 0.05, inertia_axial: 4e-4}\n"
      "  - {name: b, position: [0, L], drive_angle: 0, radius: 0.05, inertia_axial: 4e-4}\n"
      "  - {name: c, position: [0, -L], drive_angle: 0, radius: 0.05, inertia_axial: 4e-4}\n";
  const Spec spec = parse_spec_string(text, "parallel.yaml");
  const Certificate c = make_certificate(spec, derive_plane(spec), {});
  CHECK_FALSE(c.controllable);
  CHECK(c.control.rank_G == 2);
  CHECK(c.control.all_rollers_parallel);
  CHECK(c.control_fields_rank < 6);
  CHECK(certificate_text(c).find("NOT controllable") != std::string::npos);
  CHECK(certificate_json(c).find("\"controllable\": false") != std::string::npos);
}
