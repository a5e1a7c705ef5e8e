#include "plot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>

#include "options.hpp"

namespace omnisim {

namespace {

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

// 1-based gnuplot column of `name`, 0 if absent.
int col(const std::vector<std::string>& columns, const std::string& name) {
  for (size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return static_cast<int>(k) + 1;
  return 0;
}

std::string esc(const std::string& s) {
  std::string q;
  for (char ch : s) q.append(ch == '"' || ch == '\\' ? std::string("\\") + ch : std::string(1, ch));
  return q;
}

// One panel: every column whose name starts with `prefix` (or equals one of `names`) against t.
void panel(std::ostream& gp, const std::string& data, const std::vector<std::string>& columns, const std::string& title,
           const std::string& ylabel, const std::vector<int>& which) {
  gp << "set title \"" << esc(title) << "\"\nset xlabel \"t [s]\"\nset ylabel \"" << esc(ylabel) << "\"\nplot ";
  for (size_t i = 0; i < which.size(); ++i)
    gp << (i ? ", " : "") << "\"" << esc(data) << "\" using 1:" << which[i] << " with lines lw 1.5 title \""
       << esc(columns[static_cast<size_t>(which[i] - 1)]) << "\"";
  gp << "\n";
}

// Writes a gnuplot script (terminal from the extension, a rows x cols multiplot, then `body`), runs gnuplot
// without a shell in between the user's path and the command (all paths quoted), renames the figure into place.
void render(const std::string& out, int rows, int cols, const std::string& title, const std::function<void(std::ostream&)>& body) {
  const std::string tmp = out + ".tmp." + std::to_string(getpid()) + (ends_with(out, ".svg") ? ".svg" : ".png");
  const std::string script = tmp + ".gp";
  {
    std::ofstream gp(script);
    gp << "set datafile separator \",\"\n";
    if (ends_with(out, ".svg")) gp << "set terminal svg size " << 480 * cols << "," << 380 * rows << " dynamic font \"sans,11\"\n";
    else gp << "set terminal pngcairo size " << 480 * cols << "," << 380 * rows << " font \"sans,10\"\n";
    gp << "set termoption noenhanced\n";
    gp << "set output \"" << esc(tmp) << "\"\nset grid\n";
    gp << "set multiplot layout " << rows << "," << cols << " title \"" << esc(title) << "\"\n";
    body(gp);
    gp << "unset multiplot\n";
  }
  const std::string command = "gnuplot " + shell_quote(script) + " > " + shell_quote(script + ".log") + " 2>&1";
  const int status = std::system(command.c_str());
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !std::filesystem::exists(tmp)) {
    std::ifstream log(script + ".log");
    std::stringstream msg;
    msg << log.rdbuf();
    std::filesystem::remove(tmp, ec), std::filesystem::remove(script, ec), std::filesystem::remove(script + ".log", ec);
    throw std::runtime_error("gnuplot failed (is gnuplot installed? scripts/setup installs gnuplot-nox): " + msg.str());
  }
  std::filesystem::rename(tmp, out);
  std::filesystem::remove(script, ec), std::filesystem::remove(script + ".log", ec);
}

}  // namespace

void check_plot_path(const std::string& out) {
  if (!ends_with(out, ".png") && !ends_with(out, ".svg"))
    throw BadInput("--plot expects a file name ending in .png or .svg, got '" + out + "'");
  const auto dir = std::filesystem::absolute(out).parent_path();
  if (!std::filesystem::is_directory(dir)) throw BadInput("--plot: the folder '" + dir.string() + "' does not exist");
}

void plot_csv(const std::string& csv, const std::vector<std::string>& columns, const std::string& out,
              const std::string& title) {
  check_plot_path(out);
  std::vector<std::pair<std::string, std::vector<int>>> panels;  // (title, columns)
  auto group = [&](const std::string& name, const std::string& prefix) {
    std::vector<int> w;
    for (size_t k = 0; k < columns.size(); ++k)
      if (columns[k].rfind(prefix, 0) == 0) w.push_back(static_cast<int>(k) + 1);
    if (!w.empty()) panels.emplace_back(name, w);
  };
  const int cx = col(columns, "x"), cy = col(columns, "y"), cphi = col(columns, "phi");
  const int rx = col(columns, "x_ref"), ry = col(columns, "y_ref"), rphi = col(columns, "phi_ref");
  auto present = [](std::vector<int> v) {
    v.erase(std::remove(v.begin(), v.end(), 0), v.end());
    return v;
  };
  if (cx && cy) panels.emplace_back("coordinates", present({cx, cy, rx, ry}));
  if (cphi) panels.emplace_back("heading", present({cphi, rphi}));
  group("wheel rates", "rate_");
  group("axle torques", "tau_");
  group("reactions (constraint torques, Eq. 2.2)", "lambda_");
  const int n = (cx && cy ? 1 : 0) + static_cast<int>(panels.size()), cols = n <= 2 ? n : (n <= 4 ? 2 : 3), rows = (n + cols - 1) / cols;
  render(out, rows, cols, title, [&](std::ostream& gp) {
    gp << "set key top left\n";
    if (cx && cy) {
      // Equal axes unless the path is much longer one way than the other (a line would shrink to nothing).
      gp << "stats \"" << esc(csv) << "\" using " << cx << ":" << cy << " nooutput\n"
         << "if (STATS_max_y - STATS_min_y > 0.25 * (STATS_max_x - STATS_min_x) && "
         << "STATS_max_x - STATS_min_x > 0.25 * (STATS_max_y - STATS_min_y)) set size ratio -1\n"
         << "set title \"path of the reference point\"\nset xlabel \"x [m]\"\nset ylabel \"y [m]\"\n"
         << "plot \"" << esc(csv) << "\" using " << cx << ":" << cy << " with lines lw 1.5 title \"path\"";
      if (rx && ry) gp << ", \"" << esc(csv) << "\" using " << rx << ":" << ry << " with lines dt 2 lw 1.5 title \"reference\"";
      gp << "\nset size noratio\n";
    }
    for (const auto& [name, which] : panels) {
      const std::string unit = name == "coordinates" ? "[m]" : name == "heading" ? "[rad]" : name == "wheel rates" ? "[rad/s]" : "[N m]";
      panel(gp, csv, columns, name, unit, which);
    }
  });
}

void plot_fit(const std::vector<FitPlotLog>& logs, const std::string& out, const std::string& title) {
  check_plot_path(out);
  size_t cols = 1;
  for (const auto& l : logs) cols = std::max(cols, l.signals.size());
  cols = std::min<size_t>(cols, 4);
  size_t rows = 0;
  for (const auto& l : logs) rows += (l.signals.size() + cols - 1) / cols;
  render(out, static_cast<int>(rows), static_cast<int>(cols), title, [&](std::ostream& gp) {
    gp << "set key top left\n";
    for (const auto& l : logs)
      for (size_t g = 0; g < l.signals.size(); ++g) {
        const std::string& name = l.signals[g];
        const std::string unit = name.rfind("rate_", 0) == 0 || name == "omega" ? "[rad/s]" : name == "x" || name == "y" ? "[m]"
                                 : name == "v1" || name == "v2"                  ? "[m/s]"
                                                                                 : "[rad]";
        gp << "set title \"" << esc(l.label + ": " + name) << "\"\nset xlabel \"t [s]\"\nset ylabel \"" << esc(name + " " + unit)
           << "\"\nplot \"" << esc(l.csv) << "\" using 1:" << 2 + 2 * g << " with lines lw 1.2 lc rgb \"#888888\" title \"logged\", \""
           << esc(l.csv) << "\" using 1:" << 3 + 2 * g << " with lines lw 1.2 lc rgb \"#c0392b\" title \"predicted\"\n";
      }
  });
}

}  // namespace omnisim
