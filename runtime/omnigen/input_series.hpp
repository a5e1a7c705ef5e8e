// Inputs as a time series (a CSV with t and some of the input names): held constant between samples
// (zero-order hold) or interpolated linearly, and held at the first/last value outside the samples.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "omnigen/csv.hpp"

namespace omnigen {

enum class Hold { zero_order, linear };

class InputSeries {
 public:
  // Columns of `table` named like inputs fill those inputs; inputs without a column stay at `fixed`. Every other
  // column but t is an error (a misspelt name must not be silently ignored).
  InputSeries(const CsvTable& table, const std::vector<std::string>& input_names, std::vector<double> fixed, Hold hold)
      : t_(table.column("t")), u_(fixed), hold_(hold), nu_(input_names.size()) {
    require_increasing(table, "t");
    columns_.assign(nu_, {});
    given_.assign(nu_, false);
    for (std::size_t k = 0; k < table.names.size(); ++k) {
      const std::string& name = table.names[k];
      if (name == "t") continue;
      const auto it = std::find(input_names.begin(), input_names.end(), name);
      if (it == input_names.end()) {
        std::string valid;
        for (const auto& n : input_names) valid.append(valid.empty() ? "" : ", ").append(n);
        throw UserError({table.path, table.header_line, k < table.name_columns.size() ? table.name_columns[k] : 0},
                       "unknown column '" + name + "' (expected t and inputs among: " + valid + ")");
      }
      const auto i = static_cast<std::size_t>(it - input_names.begin());
      columns_[i] = table.columns[k];
      given_[i] = true;
    }
  }

  const std::vector<double>& times() const { return t_; }

  // The inputs at time t into u[nu].
  void at(double t, double* u) const {
    // The sample interval [t_k, t_k+1) that holds t.
    const std::size_t n = t_.size();
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
    for (std::size_t i = 0; i < nu_; ++i) {
      if (!given_[i]) {
        u[i] = u_[i];
        continue;
      }
      const std::vector<double>& v = columns_[i];
      if (k == 0) u[i] = v.front();
      else if (k == n) u[i] = v.back();
      else if (hold_ == Hold::zero_order) u[i] = v[k - 1];
      else u[i] = v[k - 1] + (v[k] - v[k - 1]) * (t - t_[k - 1]) / (t_[k] - t_[k - 1]);
    }
  }

 private:
  std::vector<double> t_;
  std::vector<double> u_;
  std::vector<std::vector<double>> columns_;  // by input index
  std::vector<bool> given_;
  Hold hold_;
  std::size_t nu_;
};

}  // namespace omnigen
