// Figures of an omnisim CSV with gnuplot, as the papers draw them: the path in the plane, the coordinates and the
// heading over time, and whichever of wheel rates, torques and reactions the CSV has.
#pragma once

#include <string>
#include <vector>

namespace omnisim {

// Draws the CSV at `csv` (header `columns`) into `out` (.png or .svg), written atomically; throws UserError for
// an unknown extension, std::runtime_error when gnuplot fails.
void plot_csv(const std::string& csv, const std::vector<std::string>& columns, const std::string& out,
              const std::string& title);

// omnisim fit --plot: per log, a panel per signal with the logged and the predicted values over time, and under
// it a panel of the residual (logged - predicted). `csv` holds the columns t, then logged and predicted for each
// signal in turn.
struct FitPlotLog {
  std::string label, csv;
  std::vector<std::string> signals;
};
void plot_fit(const std::vector<FitPlotLog>& logs, const std::string& out, const std::string& title);

// Checks --plot's extension before any work is done.
void check_plot_path(const std::string& out);

}  // namespace omnisim
