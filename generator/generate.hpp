// The generator as a library: a parsed spec in, the derived model out (equations, the header's content and text,
// the certificate when asked for), in-process. The omnigen program and the model cache (cache/model_cache.hpp)
// both call generate().
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "analysis/certificate.hpp"
#include "analysis/sphere_certificate.hpp"
#include "emit/model.hpp"
#include "formalism/plane.hpp"
#include "formalism/sphere.hpp"
#include "spec/spec.hpp"

namespace omnigen {

enum class Formalism { quasi, chaplygin, pseudoinverse, pseudoinverse_nh };

// "quasi", "chaplygin", "pseudoinverse", "pseudoinverse_nh".
const char* formalism_name(Formalism f);
// The formalism of that name, or nothing.
std::optional<Formalism> parse_formalism(const std::string& name);

struct GenerateOptions {
  Formalism formalism = Formalism::quasi;
  std::vector<std::string> fold;         // parameters folded to their spec values ("all": every one)
  std::vector<std::string> independent;  // Chaplygin: the independent wheels (empty: the spec's, else automatic)
  std::string name;                      // overrides the spec's name (namespace and file name of the header)
  std::string command;                   // the header banner's "Regenerate with:" line (empty: none given)
  bool certificate = false;              // also compute the certificate (omnigen check); it is the slow part
};

struct Generated {
  std::string name;                                           // the model's (namespace, file stem)
  std::variant<PlaneEquations, SphereEquations> equations;     // by the spec's surface (sphere: with the certificate only)
  std::vector<std::string> independent;                       // Chaplygin: the independent wheels used
  emit::Model model;                                          // what the header holds, before printing
  std::string header;                                         // the header's text (name + ".hpp")
  std::optional<Certificate> certificate;                     // plane, when asked for
  std::optional<SphereCertificate> sphere_certificate;        // sphere, when asked for
};

// Derives the model of `spec`. Throws UserError (file:line:column) for what the spec cannot be derived with,
// e.g. a formalism other than quasi on a sphere or an unknown independent wheel. Call check_controllable
// (analysis/controllability.hpp) on the spec first: it refuses an uncontrollable layout, or marks it so that its
// header is emitted without inverse_dynamics.
Generated generate(const Spec& spec, const GenerateOptions& options = {});

}  // namespace omnigen
