// simulate_streamed (runtime/omnigen/simulate_stream.hpp), called directly as a C++ user would:
//  - against simulate() over the whole series at once (InputSeries of the full table, its samples as breakpoints):
//    the same rows to the bit, for every method, both holds and chunks of 2, 3, 7 and more rows than the file
//    has, with the wheel angles integrated alongside (the chunks meet at a sample, where every method restarts);
//  - a conserved quantity: zero torques on a frictionless vehicle (kiwi3 has no friction, no drive losses) keep
//    the kinetic energy T (the header's energy, the kinetic energy on the plane) at its initial value;
//  - errors: a bad header fails before anything is integrated, a bad row past the first chunk when it is read.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "kiwi3.hpp"
#include "omnigen/simulate_stream.hpp"
#include "zeidis2019.hpp"

using namespace omnigen;
namespace fs = std::filesystem;

namespace {

struct Row {
  double t;
  std::vector<double> x, u;
};

// A CSV file removed at the end of the test.
struct TempCsv {
  fs::path path;
  explicit TempCsv(const std::string& text) {
    path = fs::temp_directory_path() / ("omnigen-stream-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++) + ".csv");
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempCsv() {
    std::error_code ec;
    fs::remove(path, ec);
  }
  static int& counter() {
    static int n = 0;
    return n;
  }
};

// Torques at irregular sample times, some on the output grid (0.5, 1.0) and some off it; the last sample (1.37)
// is before the end of the run (held from there on).
std::string series_text() {
  std::string s = "t,tau_fl,tau_rr,tau_fr\n";
  double t = 0;
  for (int k = 0; k < 23; ++k) {
    s += std::to_string(t) + "," + std::to_string(0.2 * std::sin(3.0 * k)) + "," + std::to_string(0.1 * std::cos(1.7 * k)) + "," +
         std::to_string(k % 3 == 0 ? 0.05 : -0.02) + "\n";
    t += k == 4 || k == 9 ? 0.1 : 0.0625;
  }
  return s;
}

// Streams `text` in chunks of 2, 3, 7 and 1000 rows and checks every row against simulate() over the whole series.
void check_against_whole(const std::string& text, const std::vector<double>& times) {
  const AnyModel m = any_model(models::zeidis2019::table);
  std::vector<double> c(static_cast<size_t>(m.nc) + 1);
  m.prepare(m.default_params.data(), c.data());
  const TempCsv csv(text);
  Vec x0 = Vec::Zero(m.nx + m.nw);
  x0(3) = 0.2, x0(5) = 0.5;  // v1, omega
  const std::vector<double> fixed(static_cast<size_t>(m.nu), 0.01);  // tau_rl: not in the file

  for (Method method : {Method::dopri5, Method::rk4, Method::ros2})
    for (Hold hold : {Hold::zero_order, Hold::linear}) {
      CAPTURE(static_cast<int>(method));
      CAPTURE(static_cast<int>(hold));
      SimulateOptions opt;
      opt.method = method;
      opt.rtol = 1e-9;
      opt.wheel_angles = true;
      // The whole series at once.
      const CsvTable table = read_csv(csv.path.string());
      const InputSeries whole(table, m.input_names, fixed, hold);
      std::vector<Row> expected;
      opt.observer = [&](double t, const double* x, const double* u) {
        expected.push_back({t, std::vector<double>(x, x + m.nx + m.nw), std::vector<double>(u, u + m.nu)});
      };
      opt.breakpoints = whole.times();
      simulate(m, c, [&](double t, const double*, double* u) { whole.at(t, u); }, x0, times, opt);
      REQUIRE(expected.size() == times.size());
      opt.breakpoints.clear();

      for (std::size_t chunk : {std::size_t{2}, std::size_t{3}, std::size_t{7}, std::size_t{1000}}) {
        CAPTURE(chunk);
        InputCsvStream in(csv.path.string(), m.input_names, fixed, hold, chunk);
        std::vector<Row> got;
        opt.observer = [&](double t, const double* x, const double* u) {
          got.push_back({t, std::vector<double>(x, x + m.nx + m.nw), std::vector<double>(u, u + m.nu)});
        };
        const Vec last = simulate_streamed(m, c, in, x0, times, opt);
        REQUIRE(got.size() == expected.size());
        for (std::size_t k = 0; k < got.size(); ++k) {
          CAPTURE(k);
          CHECK(got[k].t == expected[k].t);
          CHECK(got[k].x == expected[k].x);  // exact: the same segments, integrated from the same states
          CHECK(got[k].u == expected[k].u);
        }
        CHECK(std::vector<double>(last.data(), last.data() + last.size()) == expected.back().x);
        CHECK_FALSE(in.more());
      }
    }
}

}  // namespace

TEST_CASE("simulate_streamed: chunk by chunk, the same rows as simulate() over the whole series, to the bit") {
  std::vector<double> times;
  for (int k = 0; k <= 32; ++k) times.push_back(0.05 * k);  // to 1.6 s, past the last sample
  check_against_whole(series_text(), times);
}

TEST_CASE("simulate_streamed: samples within rounding of output times, above and below, are the same instants") {
  // Output times as omnisim makes them (t_end k / n): 1.2 * 9 / 24 = 0.44999999999999996 is the sample 0.45 (one
  // ulp above), 1.2 * 7 / 24 = 0.35000000000000003 the sample 0.35 (one ulp below); samples there end chunks.
  std::vector<double> times;
  for (int k = 0; k <= 24; ++k) times.push_back(1.2 * k / 24);
  std::string text = "t,tau_fl,tau_rr,tau_fr\n";
  const std::vector<std::string> samples = {"0", "0.1", "0.2", "0.35", "0.4", "0.45", "0.55", "0.7", "0.8", "0.9", "0.95", "1.1", "1.3"};
  for (std::size_t k = 0; k < samples.size(); ++k)
    text += samples[k] + "," + std::to_string(0.2 * std::sin(2.0 * k)) + "," + std::to_string(0.1 * std::cos(1.3 * k)) + ",0.03\n";
  check_against_whole(text, times);
}

TEST_CASE("simulate_streamed: zero torques on a frictionless vehicle conserve its kinetic energy") {
  const AnyModel m = any_model(models::kiwi3::table);
  REQUIRE(static_cast<bool>(m.energy));
  std::vector<double> c(static_cast<size_t>(m.nc) + 1);
  m.prepare(m.default_params.data(), c.data());
  std::string text = "t";
  for (const auto& n : m.input_names) text += "," + n;
  text += "\n";
  for (int k = 0; k <= 200; ++k) {  // 200 samples of zero torque, read 5 rows at a time
    text += std::to_string(0.01 * k);
    for (int i = 0; i < m.nu; ++i) text += ",0";
    text += "\n";
  }
  const TempCsv csv(text);
  std::vector<double> times;
  for (int k = 0; k <= 40; ++k) times.push_back(0.05 * k);
  Vec x0 = Vec::Zero(m.nx);
  x0(3) = 0.4, x0(4) = -0.2, x0(5) = 1.5;  // v1, v2, omega: translating and turning
  double E0 = 0;
  m.energy(x0.data(), c.data(), &E0);
  REQUIRE(E0 > 0);
  InputCsvStream in(csv.path.string(), m.input_names, std::vector<double>(static_cast<size_t>(m.nu), 0.0), Hold::zero_order, 5);
  SimulateOptions opt;
  opt.rtol = 1e-10;
  double worst = 0;
  int seen = 0;
  opt.observer = [&](double, const double* x, const double*) {
    double E = 0;
    m.energy(x, c.data(), &E);
    worst = std::max(worst, std::abs(E - E0) / E0);
    ++seen;
  };
  simulate_streamed(m, c, in, x0, times, opt);
  CHECK(seen == static_cast<int>(times.size()));
  // dopri5 at rtol 1e-10 over ~200 restarted segments: each local error <= 1e-10 of the state, so the energy
  // (quadratic in the velocities) drifts by well under 1e-7 of itself.
  CHECK(worst < 1e-7);
}

TEST_CASE("simulate_streamed: input errors name the file and line, the header's before anything is integrated") {
  const AnyModel m = any_model(models::zeidis2019::table);
  const std::vector<double> zero(static_cast<size_t>(m.nu), 0.0);
  const TempCsv bad_column("t,tau_zz\n0,1\n1,2\n");
  CHECK_THROWS_WITH_AS(InputCsvStream(bad_column.path.string(), m.input_names, zero, Hold::zero_order),
                       doctest::Contains(":1:3: error: unknown column 'tau_zz'"), UserError);
  // A bad row in the fourth chunk: read (and reported) when the simulation gets there.
  std::string text = "t,tau_fl\n";
  for (int k = 0; k < 10; ++k) text += std::to_string(0.1 * k) + "," + (k == 8 ? "x" : "0.1") + "\n";
  const TempCsv bad_row(text);
  InputCsvStream in(bad_row.path.string(), m.input_names, zero, Hold::zero_order, 2);
  std::vector<double> c(static_cast<size_t>(m.nc) + 1);
  m.prepare(m.default_params.data(), c.data());
  int rows = 0;
  SimulateOptions opt;
  opt.observer = [&](double, const double*, const double*) { ++rows; };
  CHECK_THROWS_WITH_AS(simulate_streamed(m, c, in, Vec::Zero(m.nx), {0.0, 0.5, 1.0}, opt), doctest::Contains(":10:"), UserError);
  CHECK(rows >= 1);  // the rows before the bad one were simulated and written
}
