#include "plot.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "omnigen/atomic_file.hpp"
#include "options.hpp"
#include "process.hpp"
#include "safe_text.hpp"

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

// Every text from outside (file names, signal and model names, titles) reaches gnuplot as a single-quoted
// string literal, which gnuplot takes as it is: no backquote command substitution, no @macro expansion, no
// backslash escapes (a double-quoted string has all three). A quote is doubled (gnuplot's own escape); controls
// and bytes that are not UTF-8 become visible \xHH (a newline would end the command and start another).
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char ch : omnigen::safe_text::for_terminal(omnigen::safe_text::valid_utf8(s)))
    if (ch == '\'') q += "''";
    else if (ch == '\n' || ch == '\t') q += ch == '\n' ? "\\x0a" : "\\x09";
    else q += ch;
  return q + "'";
}

// gnuplot sees no file name of the user's: it reads and writes in a private folder of its own (mkdtemp under the
// temporary folder), data files through symbolic links named data<N>.csv, the figure as figure.<ext>, which is
// then copied beside the output and renamed into place. So a name that a single-quoted string cannot hold (a
// newline) still works, and no name can start with '<' (gnuplot reads a data file named "<cmd" from a shell
// command) or '|' (it writes an output named "|cmd" into one); "-", "+", "$name" and "" are special as well.
class GnuplotFolder {
 public:
  GnuplotFolder() {
    std::string t = (std::filesystem::absolute(std::filesystem::temp_directory_path()) / "omnisim-plot-XXXXXX").string();
    if (!mkdtemp(t.data())) throw std::runtime_error("cannot create a scratch folder for the plot");
    dir_ = t;
  }
  GnuplotFolder(const GnuplotFolder&) = delete;
  GnuplotFolder& operator=(const GnuplotFolder&) = delete;
  ~GnuplotFolder() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  const std::filesystem::path& dir() const { return dir_; }
  // The gnuplot string naming the existing file `path`.
  std::string data(const std::string& path) {
    const auto link = dir_ / ("data" + std::to_string(links_++) + ".csv");
    std::filesystem::create_symlink(std::filesystem::absolute(path), link);
    return quoted(link.string());
  }

 private:
  std::filesystem::path dir_;
  int links_ = 0;
};

// One panel: every column whose name starts with `prefix` (or equals one of `names`) against t.
void panel(std::ostream& gp, const std::string& data, const std::vector<std::string>& columns, const std::string& title,
           const std::string& ylabel, const std::vector<int>& which) {
  gp << "set title " << quoted(title) << "\nset xlabel \"t [s]\"\nset ylabel " << quoted(ylabel) << "\nplot ";
  for (size_t i = 0; i < which.size(); ++i)
    gp << (i ? ", " : "") << data << " using 1:" << which[i] << " with lines lw 1.5 title "
       << quoted(columns[static_cast<size_t>(which[i] - 1)]);
  gp << "\n";
}

// Writes a gnuplot script (terminal from the extension, a rows x cols multiplot, then `body`) into a private
// folder, runs gnuplot without a shell (an argument vector), and puts the figure in place by a rename.
void render(const std::string& out, int rows, int cols, const std::string& title,
            const std::function<void(std::ostream&, GnuplotFolder&)>& body) {
  GnuplotFolder folder;
  const std::string ext = ends_with(out, ".svg") ? ".svg" : ".png";
  const std::string figure = (folder.dir() / ("figure" + ext)).string(), script = (folder.dir() / "plot.gp").string(),
                    log = (folder.dir() / "gnuplot.log").string();
  {
    std::ofstream gp(script);
    gp << "set datafile separator \",\"\n";
    if (ext == ".svg") gp << "set terminal svg size " << 480 * cols << "," << 380 * rows << " dynamic font \"sans,11\"\n";
    else gp << "set terminal pngcairo size " << 480 * cols << "," << 380 * rows << " font \"sans,10\"\n";
    gp << "set termoption noenhanced\n";
    gp << "set output " << quoted(figure) << "\nset grid\n";
    gp << "set multiplot layout " << rows << "," << cols << " title " << quoted(title) << "\n";
    body(gp, folder);
    gp << "unset multiplot\n";
  }
  // OMNISIM_PLOT_SCRIPT=F: a copy of the gnuplot script in F (the tests read the panels from it; data files are
  // named data<N>.csv there).
  if (const char* keep = std::getenv("OMNISIM_PLOT_SCRIPT"); keep && *keep) {
    std::error_code ec;
    std::filesystem::copy_file(script, keep, std::filesystem::copy_options::overwrite_existing, ec);
  }
  const int status = omnigen::process::run({"gnuplot", script}, log);
  if (status != 0 || !std::filesystem::exists(figure)) {
    std::ifstream in(log);
    std::stringstream msg;
    msg << in.rdbuf();
    throw std::runtime_error("gnuplot failed (is gnuplot installed? scripts/setup installs gnuplot-nox): " + msg.str());
  }
  // Copied into a temporary beside the output and renamed onto it (omnigen/atomic_file.hpp): a failure on the
  // way leaves no half-written figure and an older figure as it was.
  try {
    omnigen::AtomicFile file(out);
    std::ifstream in(figure, std::ios::binary);
    file.stream() << in.rdbuf();
    file.commit();
  } catch (const std::runtime_error& e) {
    throw UserError(std::string("--plot: ") + e.what());
  }
}

}  // namespace

void check_plot_path(const std::string& out) {
  if (!ends_with(out, ".png") && !ends_with(out, ".svg"))
    throw UserError("--plot expects a file name ending in .png or .svg, got '" + out + "'");
  const auto dir = std::filesystem::absolute(out).parent_path();
  if (!std::filesystem::is_directory(dir)) throw UserError("--plot: the folder '" + dir.string() + "' does not exist");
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
  group("axle torques", "tau_");  // the inputs simulate applied, or the torques plan computed
  group("motor currents", "current_");
  group("motor voltages", "voltage_");
  group("PWM duty cycles", "pwm_");
  group("reactions (constraint torques, Eq. 2.2)", "lambda_");
  // On a sphere: each wheel's contact path on the fixed sphere, latitude over longitude (lon_<w>, lat_<w>).
  std::vector<std::pair<int, int>> paths;
  for (size_t k = 0; k < columns.size(); ++k)
    if (columns[k].rfind("lon_", 0) == 0)
      if (const int lat = col(columns, "lat_" + columns[k].substr(4))) paths.emplace_back(static_cast<int>(k) + 1, lat);
  if (!paths.empty()) group("angular velocity (body axes)", "omega");
  const int n = (cx && cy ? 1 : 0) + (paths.empty() ? 0 : 1) + static_cast<int>(panels.size()), cols = n <= 2 ? n : (n <= 4 ? 2 : 3), rows = (n + cols - 1) / cols;
  render(out, rows, cols, title, [&](std::ostream& gp, GnuplotFolder& folder) {
    const std::string data = folder.data(csv);
    // A margin above and below every curve: a constant input would sit on the frame and vanish.
    gp << "set key top left\nset offsets 0, 0, graph 0.05, graph 0.05\n";
    if (cx && cy) {
      // Equal axes unless the path is much longer one way than the other (a line would shrink to nothing).
      gp << "stats " << data << " using " << cx << ":" << cy << " nooutput\n"
         << "if (STATS_max_y - STATS_min_y > 0.25 * (STATS_max_x - STATS_min_x) && "
         << "STATS_max_x - STATS_min_x > 0.25 * (STATS_max_y - STATS_min_y)) set size ratio -1\n"
         // Equal axes squeeze one axis: gnuplot's own tick step then crowds its labels into each other
         // ("-0.50.40.3"). At most about four ticks per axis, on a 1-2-5 step, and short labels.
         << "nice(r) = (r <= 0 ? 1 : (s = 10**floor(log10(r / 4.0)), q = r / 4.0 / s, (q > 5 ? 10 : q > 2 ? 5 : q > 1 ? 2 : 1) * s))\n"
         << "set xtics nice(STATS_max_x - STATS_min_x)\nset ytics nice(STATS_max_y - STATS_min_y)\nset format x \"%.3g\"\nset format y \"%.3g\"\n"
         << "set title \"path of the reference point\"\nset xlabel \"x [m]\"\nset ylabel \"y [m]\"\n"
         << "plot " << data << " using " << cx << ":" << cy << " with lines lw 1.5 title \"path\"";
      if (rx && ry) gp << ", " << data << " using " << rx << ":" << ry << " with lines dt 2 lw 1.5 title \"reference\"";
      gp << "\nset size noratio\nset xtics autofreq\nset ytics autofreq\nset format x \"% h\"\nset format y \"% h\"\n";
    }
    if (!paths.empty()) {
      // Points, not lines: a path that crosses longitude +-180 deg would draw a line across the whole panel.
      gp << "set title \"contact paths on the sphere\"\nset xlabel \"longitude [deg]\"\nset ylabel \"latitude [deg]\"\n"
         << "set xrange [-180:180]\nset yrange [-90:90]\nplot ";
      for (size_t i = 0; i < paths.size(); ++i)
        gp << (i ? ", " : "") << data << " using ($" << paths[i].first << "*180/pi):($" << paths[i].second
           << "*180/pi) with points pt 7 ps 0.4 title " << quoted(columns[static_cast<size_t>(paths[i].first - 1)].substr(4));
      gp << "\nset autoscale\n";
    }
    for (const auto& [name, which] : panels) {
      const std::string unit = name == "coordinates" ? "[m]" : name == "heading" ? "[rad]"
                               : name == "wheel rates" || name.rfind("angular", 0) == 0 ? "[rad/s]"
                               : name == "motor currents" ? "[A]" : name == "motor voltages" ? "[V]" : name == "PWM duty cycles" ? "[1]" : "[N m]";
      panel(gp, data, columns, name, unit, which);
    }
  });
}

void plot_fit(const std::vector<FitPlotLog>& logs, const std::string& out, const std::string& title) {
  check_plot_path(out);
  size_t cols = 1;
  for (const auto& l : logs) cols = std::max(cols, l.signals.size());
  cols = std::min<size_t>(cols, 4);
  // Per log, rows of up to `cols` signals, each row with the residuals (logged - predicted) of the same signals in
  // the row under it; a short row is filled with empty panels so the residuals sit under their signals.
  size_t rows = 0;
  for (const auto& l : logs) rows += 2 * ((l.signals.size() + cols - 1) / cols);
  render(out, static_cast<int>(rows), static_cast<int>(cols), title, [&](std::ostream& gp, GnuplotFolder& folder) {
    gp << "set key top left\n";
    for (const auto& l : logs) {
      const std::string data = folder.data(l.csv);
      auto unit = [](const std::string& name) {
        return name.rfind("rate_", 0) == 0 || name == "omega" ? "[rad/s]" : name == "x" || name == "y" ? "[m]"
               : name == "v1" || name == "v2"                  ? "[m/s]"
                                                               : "[rad]";
      };
      for (size_t first = 0; first < l.signals.size(); first += cols) {
        const size_t last = std::min(first + cols, l.signals.size());
        for (size_t g = first; g < last; ++g) {
          const std::string& name = l.signals[g];
          gp << "set title " << quoted(l.label + ": " + name) << "\nset xlabel \"t [s]\"\nset ylabel " << quoted(name + " " + unit(name))
             << "\nplot " << data << " using 1:" << 2 + 2 * g << " with lines lw 1.2 lc rgb \"#888888\" title \"logged\", "
             << data << " using 1:" << 3 + 2 * g << " with lines lw 1.2 lc rgb \"#c0392b\" title \"predicted\"\n";
        }
        for (size_t g = last; g < first + cols; ++g) gp << "set multiplot next\n";
        for (size_t g = first; g < last; ++g) {
          const std::string& name = l.signals[g];
          gp << "set title " << quoted("residual " + name + " (logged - predicted)") << "\nset xlabel \"t [s]\"\nset ylabel "
             << quoted(name + " " + unit(name)) << "\nplot " << data << " using 1:($" << 2 + 2 * g << " - $" << 3 + 2 * g
             << ") with lines lw 1.2 lc rgb \"#2c7fb8\" title \"residual\"\n";
        }
        for (size_t g = last; g < first + cols; ++g) gp << "set multiplot next\n";
      }
    }
  });
}

}  // namespace omnisim
