// Empty function with the benchmarked signature, in its own TU: its time per call is the harness's call + loop
// overhead (printed, not subtracted). The asm statement stops the compiler from treating it as pure.
extern "C" void bench_noop(const double*, const double*, const double*, double*) { __asm__ __volatile__("" ::: "memory"); }
