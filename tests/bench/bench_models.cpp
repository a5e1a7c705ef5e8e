// Timing + cross-check harness for one generated omnigen model and, when PEER_N is defined, the SymPy peer's
// generated C for the same wheel count (sympy_{rhs,jac}_n<N>_{xpow,plain}.c, written by
// tests/bench/peers/sympy/generate_c.py). Built and run by tests/bench/run; every benchmarked function lives in
// its own object file. The peer uses our state order and torque sign, so its outputs compare one to one.
//
//   bench_<model> [max_evals] [reps] [seconds_per_rep]
//
// Output: one "key value..." record per line, parsed by the run script:
//   model <name> nx nu np nc        check <what> <max_abs> <max_rel>        time <fn> <evals> <min_ns> <median_ns>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using Fn = void (*)(const double*, const double*, const double*, double*);

extern "C" {
void og_info(int* dims, const double** default_params, const char** name);
void og_prepare(const double* p, double* c);
void og_rhs(const double* x, const double* u, const double* c, double* xdot);
void og_jac_x(const double* x, const double* u, const double* c, double* J);
void bench_noop(const double*, const double*, const double*, double*);
void bench_floor(const double*, const double*, const double*, double*);

#ifdef PEER_N
// The peer's names carry the wheel count: sympy_rhs_n4_xpow etc. (the middle macro makes PEER_N expand
// before it is pasted).
#define PEER_NAME_PASTE(kind, n, variant) sympy_##kind##_n##n##_##variant
#define PEER_NAME_EXPAND(kind, n, variant) PEER_NAME_PASTE(kind, n, variant)
#define PEER_NAME(kind, variant) PEER_NAME_EXPAND(kind, PEER_N, variant)
#define PEER_PARAMS_PASTE(n) sympy_params_n##n
#define PEER_PARAMS_EXPAND(n) PEER_PARAMS_PASTE(n)
#define PEER_PARAMS PEER_PARAMS_EXPAND(PEER_N)
void PEER_NAME(rhs, xpow)(const double*, const double*, const double*, double*);
void PEER_NAME(rhs, plain)(const double*, const double*, const double*, double*);
void PEER_NAME(jac, xpow)(const double*, const double*, const double*, double*);
void PEER_NAME(jac, plain)(const double*, const double*, const double*, double*);
extern const double PEER_PARAMS[];  // sympy_params_n<N>.c: `omnigen ring --wheels N`, 4 + 10 N values
#endif
}

namespace {

constexpr int kSets = 1024;  // input sets cycled through (power of two: k & mask)

// xorshift64*: a fixed, portable sequence, so every run and both sides see identical inputs.
struct XorShift64Star {
  unsigned long long state = 0x9E3779B97F4A7C15ull;
  double uniform(double lo, double hi) {
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    const unsigned long long r = state * 2685821657736338717ull;
    return lo + (hi - lo) * (static_cast<double>(r >> 11) * (1.0 / 9007199254740992.0));
  }
};

double now_s() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

// The timed loop: cycle through the input sets, consume two outputs so the calls are not dead; the function
// is behind a pointer into another TU. The output buffer starts on a 64-byte boundary for every function: where
// the heap puts a small vector decides whether a function's vector stores straddle a cache line or a page, and
// that lottery had moved one function by 60% (ring4's rhs, its 6 outputs at page offset 0xff0: a 32-byte store
// across the page boundary, 24 ns instead of 15; the floor, stored as scalars, did not notice).
double ns_per_call(Fn f, const double* X, const double* U, int nu, const double* P, int nout, long evals,
                   double& sink) {
  std::vector<double> storage(static_cast<size_t>(nout) + 8, 0.0);
  double* out = storage.data();
  while (reinterpret_cast<std::uintptr_t>(out) % 64 != 0) ++out;  // doubles are 8-aligned: at most 7 steps
  double acc = 0.0;
  const double t0 = now_s();
  for (long k = 0; k < evals; ++k) {
    const long j = k & (kSets - 1);
    f(X + 6 * j, U + nu * j, P, out);
    acc += out[0] + out[nout / 2];
  }
  const double t1 = now_s();
  sink += acc;
  return (t1 - t0) / static_cast<double>(evals) * 1e9;
}

double ns_per_prepare(const double* p, double* c, long evals, double& sink) {
  double acc = 0.0;
  const double t0 = now_s();
  for (long k = 0; k < evals; ++k) {
    og_prepare(p, c);
    acc += c[0];
  }
  const double t1 = now_s();
  sink += acc;
  return (t1 - t0) / static_cast<double>(evals) * 1e9;
}

// Normwise relative difference of one output vector: max_i |a_i - b_i| / max(1, max_i |b_i|).
// Normwise (not per component) because many Jacobian entries are exactly 0 or cancel to ~0.
struct Diff {
  double max_abs = 0.0, max_rel = 0.0;
  void add(const double* a, const double* b, int n) {
    double d = 0.0, scale = 1.0;
    for (int i = 0; i < n; ++i) {
      d = std::max(d, std::fabs(a[i] - b[i]));
      scale = std::max(scale, std::fabs(b[i]));
    }
    if (!(d == d)) d = INFINITY;  // a NaN must not pass as "0 difference"
    max_abs = std::max(max_abs, d);
    max_rel = std::max(max_rel, d / scale);
  }
};

void print_check(const char* what, const Diff& d) { std::printf("check %s %.3e %.3e\n", what, d.max_abs, d.max_rel); }

struct Timed {
  std::string name;
  Fn f;  // nullptr: prepare()
  const double *X, *U, *P;
  int nout;
  long evals;
  std::vector<double> ns;
};

}  // namespace

int main(int argc, char** argv) {
  const long max_evals = argc > 1 ? std::atol(argv[1]) : 10000000L;
  const int reps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const double rep_seconds = argc > 3 ? std::atof(argv[3]) : 0.5;

  int dims[4];
  const double* defaults = nullptr;
  const char* name = nullptr;
  og_info(dims, &defaults, &name);
  const int nx = dims[0], nu = dims[1], np = dims[2], nc = dims[3];
  std::printf("model %s %d %d %d %d\n", name, nx, nu, np, nc);
  if (nx != 6) {
    std::fprintf(stderr, "bench: expected nx = 6, got %d\n", nx);
    return 1;
  }

  // Inputs, per set: the state U(-2,2), then the torques U(-3,3). The peer takes them as they are.
  XorShift64Star rng;
  std::vector<double> X(6 * kSets), U(static_cast<size_t>(nu) * kSets);
  for (int j = 0; j < kSets; ++j) {
    for (int i = 0; i < 6; ++i) X[6 * j + i] = rng.uniform(-2.0, 2.0);
    for (int i = 0; i < nu; ++i) U[nu * j + i] = rng.uniform(-3.0, 3.0);
  }

  std::vector<double> p(defaults, defaults + np), c(nc);
  og_prepare(p.data(), c.data());

  // ---- correctness, once, before timing ----
  {
    // Our jac_x against central differences of our rhs (step ~ cbrt(eps) scaled): FD truncation level ~1e-9.
    Diff fd;
    for (int j = 0; j < kSets; j += 8) {
      double J[36], Jfd[36], xp[6], xm[6], fp[6], fm[6];
      og_jac_x(&X[6 * j], &U[nu * j], c.data(), J);
      for (int k = 0; k < 6; ++k) {
        std::copy(&X[6 * j], &X[6 * j] + 6, xp);
        std::copy(&X[6 * j], &X[6 * j] + 6, xm);
        const double h = 1e-5 * (1.0 + std::fabs(X[6 * j + k]));
        xp[k] += h;
        xm[k] -= h;
        og_rhs(xp, &U[nu * j], c.data(), fp);
        og_rhs(xm, &U[nu * j], c.data(), fm);
        for (int i = 0; i < 6; ++i) Jfd[6 * i + k] = (fp[i] - fm[i]) / (xp[k] - xm[k]);
      }
      fd.add(J, Jfd, 36);
    }
    print_check("jac_x_vs_fd", fd);
  }
#ifdef PEER_N
  {
    Diff rx, rp, jx, jp;
    for (int j = 0; j < kSets; ++j) {
      const double *x = &X[6 * j], *u = &U[nu * j];
      double ours[6], ours_J[36], peer[36];
      og_rhs(x, u, c.data(), ours);
      og_jac_x(x, u, c.data(), ours_J);
      PEER_NAME(rhs, xpow)(x, u, PEER_PARAMS, peer);
      rx.add(ours, peer, 6);
      PEER_NAME(rhs, plain)(x, u, PEER_PARAMS, peer);
      rp.add(ours, peer, 6);
      PEER_NAME(jac, xpow)(x, u, PEER_PARAMS, peer);
      jx.add(ours_J, peer, 36);
      PEER_NAME(jac, plain)(x, u, PEER_PARAMS, peer);
      jp.add(ours_J, peer, 36);
    }
    print_check("rhs_vs_peer_xpow", rx);
    print_check("rhs_vs_peer_plain", rp);
    print_check("jac_x_vs_peer_xpow", jx);
    print_check("jac_x_vs_peer_plain", jp);
  }
#endif

  // ---- timing ----
  std::vector<Timed> fns;
  fns.push_back({"noop", bench_noop, X.data(), U.data(), c.data(), 6, 0, {}});
  fns.push_back({"floor", bench_floor, X.data(), U.data(), c.data(), 6, 0, {}});
  fns.push_back({"ours_prepare", nullptr, nullptr, nullptr, nullptr, 0, 0, {}});
  fns.push_back({"ours_rhs", og_rhs, X.data(), U.data(), c.data(), 6, 0, {}});
  fns.push_back({"ours_jac_x", og_jac_x, X.data(), U.data(), c.data(), 36, 0, {}});
#ifdef PEER_N
  fns.push_back({"peer_rhs_xpow", PEER_NAME(rhs, xpow), X.data(), U.data(), PEER_PARAMS, 6, 0, {}});
  fns.push_back({"peer_rhs_plain", PEER_NAME(rhs, plain), X.data(), U.data(), PEER_PARAMS, 6, 0, {}});
  fns.push_back({"peer_jac_xpow", PEER_NAME(jac, xpow), X.data(), U.data(), PEER_PARAMS, 36, 0, {}});
  fns.push_back({"peer_jac_plain", PEER_NAME(jac, plain), X.data(), U.data(), PEER_PARAMS, 36, 0, {}});
#endif

  double sink = 0.0;
  std::vector<double> c_scratch(nc);  // prepare() writes here, so c used by the others stays untouched
  auto run = [&](Timed& t, long evals) {
    return t.f ? ns_per_call(t.f, t.X, t.U, nu, t.P, t.nout, evals, sink)
               : ns_per_prepare(p.data(), c_scratch.data(), evals, sink);
  };
  // Calls per repetition: up to max_evals, fewer for slow functions so one repetition takes ~rep_seconds
  // (keeps the whole run within a few minutes at 32 wheels). A short calibration run doubles as warm-up.
  for (Timed& t : fns) {
    const long cal = std::max(1000L, std::min(max_evals / 20, 200000L));
    run(t, cal / 10);
    const double ns = std::max(run(t, cal), 0.1);
    t.evals = std::clamp(static_cast<long>(rep_seconds * 1e9 / ns), std::min(100000L, max_evals), max_evals);
  }
  // Repetitions are interleaved across functions so slow drifts of a shared VM hit all of them alike.
  for (int r = 0; r < reps; ++r)
    for (Timed& t : fns) t.ns.push_back(run(t, t.evals));

  for (Timed& t : fns) {
    std::sort(t.ns.begin(), t.ns.end());
    std::printf("time %s %ld %.3f %.3f\n", t.name.c_str(), t.evals, t.ns.front(), t.ns[t.ns.size() / 2]);
  }
  std::printf("sink %g\n", sink);
  return 0;
}
