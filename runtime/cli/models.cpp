#include "models.hpp"

#include "bundled_models.hpp"
#include "cache/model_cache.hpp"
#include "omnigen/body.hpp"

namespace omnisim {

using omnigen::AnyModel;

namespace {

bool is_path(const std::string& m) {
  auto ends = [&](const std::string& s) { return m.size() >= s.size() && m.compare(m.size() - s.size(), s.size(), s) == 0; };
  return m.find('/') != std::string::npos || ends(".yaml") || ends(".yml");
}

const std::vector<std::string> kFormalisms = {"quasi", "chaplygin", "pseudoinverse"};

}  // namespace

const AnyModel& model_named(const std::string& name, const std::string& formalism) {
  if (std::find(kFormalisms.begin(), kFormalisms.end(), formalism) == kFormalisms.end())
    throw UserError("--formalism expects one of: " + join(kFormalisms) + "; got '" + formalism + "'");
  if (is_path(name)) {
    return omnigen::load_spec_model(name, *omnigen::parse_formalism(formalism));
  }
  std::vector<std::string> names;
  for (const auto& m : omnigen::bundled_models()) {
    if (m.spec == name && m.formalism == formalism) return m;
    if (names.empty() || names.back() != m.spec) names.push_back(m.spec);
  }
  throw UserError("unknown model '" + name + "' (compiled-in models: " + join(names) +
                 "; or give the path of a spec, e.g. specs/kiwi3.yaml)");
}

const AnyModel& find_model(const Options& o) {
  if (!o.count("--model")) throw UserError("missing --model M (a compiled-in model, see omnisim list, or a spec path)");
  return model_named(o.at("--model"), o.count("--formalism") ? o.at("--formalism") : "quasi");
}

std::vector<double> state_from(const AnyModel& m, const std::vector<double>& c, const std::string& list,
                               const std::string& option) {
  std::vector<double> x(static_cast<size_t>(m.nx), 0.0);
  if (m.is_quasi()) {
    assign(list, m.state_names, x, option);
    return x;
  }
  // Chaplygin / pseudo-inverse: own names, plus v1, v2, omega converted to wheel rates.
  std::vector<std::string> names = m.state_names;
  for (const char* n : {"v1", "v2", "omega"}) names.push_back(n);
  std::vector<double> values(names.size(), 0.0);
  assign(list, names, values, option);
  std::copy(values.begin(), values.begin() + m.nx, x.begin());
  const Eigen::Vector3d z(values[names.size() - 3], values[names.size() - 2], values[names.size() - 1]);
  if (z.isZero()) return x;
  for (const auto& [k, v] : pairs(list, option))
    if (k.rfind("rate_", 0) == 0)
      throw UserError(option + ": give the body velocities (v1, v2, omega) or the wheel rates, not both ('" + k + "')");
  return omnigen::state_from_body(m, c, x.data(), z.data());
}

}  // namespace omnisim
