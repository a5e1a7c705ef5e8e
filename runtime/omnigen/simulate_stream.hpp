// Simulation under an input series read from a CSV in chunks of rows, never held whole (omnisim simulate
// --input-csv): a log of hours at 1 kHz runs in the memory of one chunk.
//
//   omnigen::InputCsvStream in("inputs.csv", m.input_names, fixed_u, omnigen::Hold::zero_order);
//   omnigen::SimulateOptions opt;
//   opt.observer = [&](double t, const double* x, const double* u) { /* one output row */ };
//   omnigen::simulate_streamed(m, c, in, x0, times, opt);
//
// Every method restarts at each input sample anyway (a breakpoint), so chunks joined at a sample give the same
// states as simulate() over the whole series at once (tests/runtime/test_simulate_stream.cpp: to the bit).
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "omnigen/csv.hpp"
#include "omnigen/input_series.hpp"
#include "omnigen/simulate.hpp"

namespace omnigen {

// The input series of a CSV (t and some of the inputs, as InputSeries reads them), one chunk of rows at a time;
// each chunk starts with the previous chunk's last row, so that the series is continuous across the join.
class InputCsvStream {
 public:
  static constexpr std::size_t kDefaultChunkRows = std::size_t{1} << 16;  // ~0.5 MB per input column

  // Reads the header and the first chunk: their errors (UserError, file:line:column) come from here, before any
  // output. Inputs without a column stay at `fixed`. chunk_rows >= 2.
  InputCsvStream(const std::string& path, const std::vector<std::string>& input_names, std::vector<double> fixed, Hold hold,
                 std::size_t chunk_rows = kDefaultChunkRows)
      : reader_(path), names_(input_names), fixed_(std::move(fixed)), hold_(hold), chunk_rows_(std::max<std::size_t>(chunk_rows, 2)) {
    next();
  }

  const InputSeries& series() const { return *series_; }  // the current chunk
  bool more() const { return more_; }                     // rows remain after the current chunk
  // The next chunk (UserError on a bad row; every row of the file is checked, also those past the end time).
  void next() {
    CsvTable next = table_header(reader_);
    if (!chunk_.lines.empty()) {  // overlap: the previous chunk's last row
      for (std::size_t k = 0; k < chunk_.columns.size(); ++k) next.columns[k].push_back(chunk_.columns[k].back());
      next.lines.push_back(chunk_.lines.back());
    }
    more_ = append_rows(reader_, next, chunk_rows_);
    chunk_ = std::move(next);
    series_.emplace(chunk_, names_, fixed_, hold_);
  }

 private:
  CsvReader reader_;
  std::vector<std::string> names_;
  std::vector<double> fixed_;
  Hold hold_;
  std::size_t chunk_rows_;
  CsvTable chunk_;
  std::optional<InputSeries> series_;
  bool more_ = false;
};

namespace detail {

// The output times in (lo, hi] not written yet (from `next` on) and not after `until`, framed by lo and hi: `grid`
// marks the entries that are output times (lo is one when the output time `next` is lo itself).
struct ChunkTimes {
  std::vector<double> times;
  std::vector<char> grid;
};

inline ChunkTimes chunk_times(const std::vector<double>& out, std::size_t next, double lo, double hi, double until) {
  ChunkTimes c;
  c.times = {lo};
  c.grid = {static_cast<char>(next < out.size() && out[next] == lo)};
  for (std::size_t k = next + (c.grid[0] ? 1 : 0); k < out.size() && out[k] <= hi && out[k] <= until; ++k)
    if (out[k] > lo) c.times.push_back(out[k]), c.grid.push_back(1);
  if (c.times.back() < hi) c.times.push_back(hi), c.grid.push_back(0);
  return c;
}

}  // namespace detail

// simulate() with the inputs of `input`, chunk by chunk over [lo, hi]: lo = the chunk's first sample (times[0] for
// the first), hi = its last sample (times.back() for the last); the state at hi starts the next chunk. The
// observer (opt.observer) sees exactly the output `times`, in order, as simulate() would call it; the input
// series' samples are breakpoints (added to opt.breakpoints). Reads `input` to its end. Returns the state at
// times.back() (x0's size: the integrated state of `opt`, as for simulate()).
inline Vec simulate_streamed(const AnyModel& m, const std::vector<double>& c, InputCsvStream& input, const Vec& x0,
                             const std::vector<double>& times, SimulateOptions opt) {
  const InputFn u_of = [&](double t, const double*, double* u) { input.series().at(t, u); };
  const Observer write = opt.observer ? opt.observer : [](double, const double*, const double*) {};
  const std::vector<double> given = opt.breakpoints;
  Vec x = x0;
  double lo = times.front();
  std::size_t next = 0;  // first output time not written yet
  for (;;) {
    const bool last = !input.more();
    // The chunk ends at its last sample, or at the output time that is the same instant: simulate() snaps that
    // breakpoint so, and both runs must cut the time axis at the same places. An output time after the last
    // sample (the snapped one) is written by the next chunk, whose series holds the samples after it.
    const double sample = input.series().times().back();
    const double hi = last ? times.back() : std::min(times.back(), detail::snapped_to_output(sample, times));
    if (hi > lo || (next < times.size() && times[next] == lo)) {
      const detail::ChunkTimes chunk = detail::chunk_times(times, next, lo, hi, last ? times.back() : sample);
      std::size_t at = 0;
      opt.observer = [&](double t, const double* xs, const double* u) {
        if (chunk.grid[at++]) write(t, xs, u), ++next;
      };
      opt.breakpoints = given;  // the input jumps (zoh) or kinks (linear) at its samples
      opt.breakpoints.insert(opt.breakpoints.end(), input.series().times().begin(), input.series().times().end());
      if (chunk.times.size() > 1) {
        x = simulate(m, c, u_of, x, chunk.times, opt).back();
      } else if (chunk.grid[0]) {  // only the start (a series that ends before times[0])
        std::vector<double> u(static_cast<std::size_t>(m.nu));
        u_of(lo, x.data(), u.data());
        write(lo, x.data(), u.data()), ++next;
      }
      lo = std::max(lo, hi);
    }
    if (last) break;
    input.next();
  }
  return x;
}

}  // namespace omnigen
