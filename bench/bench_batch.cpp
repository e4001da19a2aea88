// bench/bench_batch.cpp — Google Benchmark of the batched kernels (rollkin/batch.hpp) over
// 2^20 sphere contacts, against a streaming pass that reads the same input bytes through the
// same contact list and writes the same output bytes, in the same binary run, on 1 and 2
// OpenMP threads, double and float, on every vector path the CPU has (rollkin::SimdPath:
// generic, avx2, avx512; docs/performance.md).
//
// Workload (seeded): 3D, 2^20 contacts between 2^20/3 particles (about 6 contacts per particle,
// as in a dense packing); contact k is between particle p = k/3 and q = p + 1..64 (mod N), the
// locality of a DEM neighbour list over spatially sorted particles; positions uniform in a box,
// radii in [0.245, 0.675], velocities and spins in [-1, 1]. Particle arrays are AoS (x, v, ω:
// 3 per particle; radius), as in LAMMPS; the outputs are y (12 per contact, AoS) and a Status
// per contact.
//
// Before timing, the batched results of the first 65,536 contacts are checked against the
// per-contact checked path (make_sphere_contact + decompose) in this -O3 build: bitwise on the
// generic path, to the documented bound on the others (docs/api.md; the largest deviation is
// printed); a mismatch aborts the run.
//
//   rollkin_bench_batch --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//   bench/run_batch.sh   (the same, and the ratios of the medians)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <rollkin/batch.hpp>
#include <rollkin/spheres.hpp>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

constexpr std::ptrdiff_t kContacts = std::ptrdiff_t(1) << 20;
constexpr int W = rollkin::motion_dim(3);

/// splitmix64, uniform doubles in [0, 1).
struct Rng {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

template <class S>
struct Batch {
  std::ptrdiff_t nc = kContacts, np = kContacts / 3;
  std::vector<S> x, v, w, radius;
  std::vector<int> p, q;
  std::vector<S> y;
  std::vector<rollkin::Status> status;
  Batch() {
    Rng g{20261212};
    const auto unp = static_cast<std::size_t>(np), unc = static_cast<std::size_t>(nc);
    x.resize(3 * unp);
    v.resize(3 * unp);
    w.resize(3 * unp);
    radius.resize(unp);
    for (auto& a : x) a = S(60.0 * g.uniform());
    for (auto& a : v) a = S(2.0 * g.uniform() - 1.0);
    for (auto& a : w) a = S(2.0 * g.uniform() - 1.0);
    for (auto& a : radius) a = S(0.245 + 0.43 * g.uniform());
    p.resize(unc);
    q.resize(unc);
    for (std::ptrdiff_t k = 0; k < nc; ++k) {
      p[std::size_t(k)] = int(k / 3 % np);  // 2^20 is not a multiple of 3: the last contact wraps
      q[std::size_t(k)] = int((k / 3 + 1 + std::ptrdiff_t(g.next() % 64)) % np);
    }
    y.assign(W * unc, S(0));
    status.assign(unc, rollkin::Status::ok);
  }
  rollkin::SphereBatch<S, 3, int> view(std::ptrdiff_t first = 0, std::ptrdiff_t count = kContacts) const {
    using MX = Eigen::Map<const Eigen::Matrix<S, 3, Eigen::Dynamic>>;
    using MI = Eigen::Map<const Eigen::VectorXi>;
    return rollkin::sphere_batch(MX(x.data(), 3, np), MX(v.data(), 3, np), MX(w.data(), 3, np),
                                 Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>>(radius.data(), np),
                                 MI(p.data() + first, count), MI(q.data() + first, count));
  }
  void decompose(int threads, rollkin::SimdPath path) {
    rollkin::batch::decompose(view(), Eigen::Map<Eigen::Matrix<S, W, Eigen::Dynamic>>(y.data(), W, nc),
                              status.data(), {}, rollkin::Execution{threads, path});
  }
  /// The streaming pass: the same gathers through the contact list (x, v, ω at p and q: 18
  /// values, the two radii, the two indices), the same 12 values and one Status written per
  /// contact, the least arithmetic that uses every input; same OpenMP schedule.
  void stream(int threads) {
    const S* X = x.data();
    const S* V = v.data();
    const S* Wm = w.data();
    const S* Rd = radius.data();
    const int* P = p.data();
    const int* Q = q.data();
    S* Y = y.data();
    rollkin::Status* St = status.data();
    const std::ptrdiff_t n = nc;
#ifdef _OPENMP
#pragma omp parallel for schedule(static) num_threads(threads) if (threads != 1)
#else
    (void)threads;
#endif
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      const std::ptrdiff_t a = P[k], b = Q[k];
      S* o = Y + W * k;
      for (int c = 0; c < 3; ++c) {
        o[c] = X[3 * a + c] + X[3 * b + c];
        o[3 + c] = V[3 * a + c] + V[3 * b + c];
        o[6 + c] = Wm[3 * a + c] + Wm[3 * b + c];
      }
      o[9] = Rd[a] + Rd[b];
      o[10] = Rd[a] * Rd[b];
      o[11] = Rd[a] - Rd[b];
      St[k] = rollkin::Status::ok;
    }
  }
};

template <class S>
Batch<S>& batch() {
  static Batch<S> b;
  return b;
}

/// The batched result against the per-contact checked path (first 65,536 contacts): bitwise on
/// the generic path, else within kSimdUlps ε times the contact's motion scale (docs/api.md).
constexpr double kSimdUlps = 16;
template <class S>
void verify(rollkin::SimdPath path) {
  Batch<S>& b = batch<S>();
  b.decompose(2, path);
  double worst = 0;
  for (std::ptrdiff_t k = 0; k < 65536; ++k) {
    const std::size_t a = std::size_t(b.p[std::size_t(k)]), c = std::size_t(b.q[std::size_t(k)]);
    using CV = Eigen::Map<const rollkin::Vec<S, 3>>;
    const auto sc = rollkin::make_sphere_contact(CV(&b.x[3 * a]), CV(&b.x[3 * c]), b.radius[a], b.radius[c]);
    const rollkin::PairMotion<S, 3> m{CV(&b.v[3 * a]), CV(&b.v[3 * c]), CV(&b.w[3 * a]), CV(&b.w[3 * c])};
    const auto d = rollkin::decompose(sc.value_or_fallback(), m);
    const S* y = &b.y[std::size_t(W * k)];
    const auto& ref = d.value_or_fallback().y;
    // The contact's motion scale (tests/unit/test_batch.cpp, motion_scales): max |du|, L|dθ| with
    // L = max(1, ρ_p, ρ_q, ℓ) (the lever arms are at most ℓ/2 + |ρ_p − ρ_q|/2).
    double ell2 = 0;
    for (int i = 0; i < 3; ++i) ell2 += std::pow(double(b.x[3 * c + std::size_t(i)]) - double(b.x[3 * a + std::size_t(i)]), 2);
    const double rho = std::max({1.0, double(b.radius[a]), double(b.radius[c]), std::sqrt(ell2)});
    double scale = 0, err = 0;
    for (int i = 0; i < 3; ++i) {
      scale = std::max({scale, double(std::abs(b.v[3 * a + std::size_t(i)])), double(std::abs(b.v[3 * c + std::size_t(i)])),
                        rho * double(std::abs(b.w[3 * a + std::size_t(i)])), rho * double(std::abs(b.w[3 * c + std::size_t(i)]))});
    }
    for (int i = 0; i < W; ++i) err = std::max(err, double(std::abs(ref(i) - y[i])));
    const double ulps = err / (scale * double(std::numeric_limits<S>::epsilon()));
    worst = std::max(worst, ulps);
    const bool same = path == rollkin::SimdPath::generic ? std::memcmp(ref.data(), y, sizeof(S) * W) == 0
                                                         : ulps <= kSimdUlps;
    if (!sc.ok() || d.status() != b.status[std::size_t(k)] || !same) {
      std::fprintf(stderr, "bench_batch: contact %td differs from the per-contact path\n", k);
      std::abort();
    }
  }
  // A contact's bits do not depend on its place in a block (vector body or remainder): the same
  // contacts from contact 5 on, so that every one sits 5 lanes further along.
  std::vector<S> shifted(std::size_t(W * 65536));
  rollkin::batch::decompose(b.view(5, 65536), Eigen::Map<Eigen::Matrix<S, W, Eigen::Dynamic>>(shifted.data(), W, 65536),
                            nullptr, {}, rollkin::Execution{1, path});
  if (std::memcmp(shifted.data(), &b.y[std::size_t(W * 5)], sizeof(S) * W * 65536) != 0) {
    std::fprintf(stderr, "bench_batch: path %d: a contact's result depends on its place in the block\n", int(path));
    std::abort();
  }
  std::fprintf(stderr, "# %s path %d: largest deviation from the per-contact path %.2f eps x motion scale\n",
               sizeof(S) == 8 ? "double" : "float", int(path), worst);
}

template <class S>
void BM_batch_decompose(benchmark::State& st, rollkin::SimdPath path) {
  Batch<S>& b = batch<S>();
  const int threads = int(st.range(0));
  for (auto _ : st) {
    b.decompose(threads, path);
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(st.iterations() * b.nc);
  st.counters["ns_per_contact"] = benchmark::Counter(double(st.iterations()) * double(b.nc),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

template <class S>
void BM_stream(benchmark::State& st) {
  Batch<S>& b = batch<S>();
  const int threads = int(st.range(0));
  for (auto _ : st) {
    b.stream(threads);
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(st.iterations() * b.nc);
  st.counters["ns_per_contact"] = benchmark::Counter(double(st.iterations()) * double(b.nc),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK_TEMPLATE(BM_stream, double)->Arg(1)->Arg(2)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_stream, float)->Arg(1)->Arg(2)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);

const char* path_name(rollkin::SimdPath p) {
  return p == rollkin::SimdPath::avx512 ? "avx512" : p == rollkin::SimdPath::avx2 ? "avx2" : "generic";
}

/// BM_batch_decompose<S>/<path>/<threads> for every path this CPU runs, after its check.
template <class S>
void register_paths(const char* scalar) {
  for (const rollkin::SimdPath p : {rollkin::SimdPath::generic, rollkin::SimdPath::avx2, rollkin::SimdPath::avx512}) {
    if (!rollkin::batch::simd_supported(p)) continue;
    verify<S>(p);
    const std::string name = std::string("BM_batch_decompose<") + scalar + ">/" + path_name(p);
    benchmark::RegisterBenchmark(name.c_str(), BM_batch_decompose<S>, p)
        ->Arg(1)->Arg(2)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_paths<double>("double");
  register_paths<float>("float");
#ifdef _OPENMP
  benchmark::AddCustomContext("openmp", "yes");
#else
  benchmark::AddCustomContext("openmp", "no (Execution::threads runs serially)");
#endif
  benchmark::AddCustomContext("contacts", std::to_string(kContacts));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
