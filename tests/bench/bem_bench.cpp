// Panel-method timings: one frequency (assembly + LU + solves) against LAPACK's zgetrf alone
// at the same number of unknowns, measured in the same benchmark (counter `ratio`), the
// two-thread speed-up of a frequency (counter `speedup`), the cost per panel pair, and the
// potential formulation against the source formulation (counter `ratio` of bmFormulation),
// and a frequency's assembly, factorisation and solution apart (bmStages), and a frequency in
// finite depth against the same in deep water (counter `ratio` of bmFiniteDepth).
//
//   build/tests/bem_bench --benchmark_filter='bmRatio|bmSpeedup|bmPanelPair|bmFormulation|bmStages'
//   build/tests/bem_bench --benchmark_filter=bmFiniteDepth
//
// With symmetry a frequency solves two systems of N unknowns; `ratio` divides by one zgetrf
// of N and `ratio_per_system` by two.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <dlfcn.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#define lapack_complex_double std::complex<double>
#include <lapacke.h>

#include "seaway/geometry/generators.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/green.h"
#include "seaway/hydro/green_finite_depth.h"
#include "seaway/waves/dispersion.h"

namespace {

using namespace seaway;

// OpenBLAS's thread count (the pthread build ignores OpenMP's), when the library has it.
void setBlasThreads(int n) {
  using Fn = void (*)(int);
  static const Fn fn = reinterpret_cast<Fn>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (fn)
    fn(n);
}

void setThreads(int n) {
  omp_set_num_threads(n);
  setBlasThreads(n);
}

// Hemisphere of radius 1 and about `panels` faces, solved on its symmetric half or whole, in
// deep water or water `depth` deep.
const hydro::BemSolver& solver(int panels, bool symmetric = true,
                               hydro::BemFormulation formulation = hydro::BemFormulation::Potential,
                               double depth = waves::kInfiniteDepth) {
  static std::map<std::tuple<int, bool, hydro::BemFormulation, double>, hydro::BemSolver> cache;
  // Build the Green function table before anything is timed.
  benchmark::DoNotOptimize(hydro::waveTerm(1.0, -1.0));
  const std::tuple key{panels, symmetric, formulation, depth};
  auto it = cache.find(key);
  if (it == cache.end()) {
    hydro::BemOptions o;
    o.useSymmetry = symmetric;
    o.formulation = formulation;
    o.depth = depth;
    it = cache
             .emplace(key, hydro::BemSolver(
                               hydro::wettedSurface(geometry::makeHemisphere(1.0, panels)), o))
             .first;
  }
  return it->second;
}

double seconds(const std::chrono::steady_clock::time_point& t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// zgetrf of a random, diagonally dominant complex matrix of order n; seconds.
double timeZgetrf(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::complex<double>> a(std::size_t(n) * n);
  for (auto& v : a)
    v = {u(rng), u(rng)};
  for (int i = 0; i < n; ++i)
    a[std::size_t(i) * n + i] += double(n);
  std::vector<lapack_int> ipiv(static_cast<std::size_t>(n));
  const auto t0 = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, a.data(), n, ipiv.data()));
  return seconds(t0);
}

// One frequency, six radiation modes and one heading.
void bmFrequency(benchmark::State& state) {
  setThreads(int(state.range(1)));
  const hydro::BemSolver& s = solver(int(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(s.solve(3.0, {0.0}));
  state.counters["unknowns"] = s.unknowns();
}
BENCHMARK(bmFrequency)
    ->Args({500, 1})
    ->Args({500, 2})
    ->Args({2000, 1})
    ->Args({2000, 2})
    ->Args({6000, 1})
    ->Args({6000, 2})
    ->Unit(benchmark::kMillisecond);

// zgetrf alone at the orders of the symmetric solves above (242, 968, 3042 unknowns).
void bmZgetrf(benchmark::State& state) {
  setThreads(int(state.range(1)));
  const int n = int(state.range(0));
  for (auto _ : state) {
    const double t = timeZgetrf(n);
    state.SetIterationTime(t);
  }
}
BENCHMARK(bmZgetrf)
    ->Args({242, 1})
    ->Args({968, 1})
    ->Args({3042, 1})
    ->Args({3042, 2})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// A frequency against zgetrf at its N, both timed in each iteration: {panels, threads,
// symmetric}.
void bmRatio(benchmark::State& state) {
  const int threads = int(state.range(1));
  const bool symmetric = state.range(2) != 0;
  setThreads(threads);
  const hydro::BemSolver& s = solver(int(state.range(0)), symmetric);
  double solveSum = 0.0, luSum = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(s.solve(3.0, {0.0}));
    solveSum += seconds(t0);
    luSum += timeZgetrf(s.unknowns());
  }
  const int systems = s.symmetric() ? 2 : 1;
  state.counters["unknowns"] = s.unknowns();
  state.counters["frequency_s"] = solveSum / double(state.iterations());
  state.counters["zgetrf_s"] = luSum / double(state.iterations());
  state.counters["ratio"] = solveSum / luSum;
  state.counters["ratio_per_system"] = solveSum / (systems * luSum);
}
BENCHMARK(bmRatio)
    ->Args({3000, 1, 0})
    ->Args({3000, 2, 0})
    ->Args({6000, 1, 1})
    ->Args({6000, 2, 1})
    ->Iterations(2)
    ->Unit(benchmark::kSecond);

// The same frequency on one and on two threads in each iteration: {panels}.
void bmSpeedup(benchmark::State& state) {
  const hydro::BemSolver& s = solver(int(state.range(0)));
  double one = 0.0, two = 0.0;
  for (auto _ : state) {
    setThreads(1);
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(s.solve(3.0, {0.0}));
    one += seconds(t0);
    setThreads(2);
    t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(s.solve(3.0, {0.0}));
    two += seconds(t0);
  }
  state.counters["unknowns"] = s.unknowns();
  state.counters["one_thread_s"] = one / double(state.iterations());
  state.counters["two_threads_s"] = two / double(state.iterations());
  state.counters["speedup"] = one / two;
}
BENCHMARK(bmSpeedup)->Arg(2000)->Arg(6000)->Iterations(2)->Unit(benchmark::kSecond);

// Where a frequency's time goes (BemFrequency::timings: assembly, zgetrf, the rest) against
// one zgetrf of a system's order, timed in the same iteration: {panels, threads}, symmetric
// half (two systems).
void bmStages(benchmark::State& state) {
  setThreads(int(state.range(1)));
  const hydro::BemSolver& s = solver(int(state.range(0)));
  hydro::BemTimings sum;
  double lu = 0.0;
  for (auto _ : state) {
    const hydro::BemFrequency f = s.solve(3.0, {0.0});
    sum.assembly += f.timings.assembly;
    sum.factorisation += f.timings.factorisation;
    sum.solution += f.timings.solution;
    lu += timeZgetrf(s.unknowns());
  }
  const double n = double(state.iterations());
  state.counters["unknowns"] = s.unknowns();
  state.counters["assembly_s"] = sum.assembly / n;
  state.counters["factorisation_s"] = sum.factorisation / n;
  state.counters["solution_s"] = sum.solution / n;
  state.counters["zgetrf_s"] = lu / n;
  state.counters["ratio"] = (sum.assembly + sum.factorisation + sum.solution) / lu;
}
BENCHMARK(bmStages)
    ->Args({1000, 1})
    ->Args({2000, 1})
    ->Args({4000, 1})
    ->Args({6000, 1})
    ->Args({6000, 2})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// One frequency in the potential and in the source formulation, both timed in each
// iteration: {panels, threads}.
void bmFormulation(benchmark::State& state) {
  setThreads(int(state.range(1)));
  const hydro::BemSolver& p = solver(int(state.range(0)), true, hydro::BemFormulation::Potential);
  const hydro::BemSolver& q = solver(int(state.range(0)), true, hydro::BemFormulation::Source);
  double potential = 0.0, source = 0.0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(p.solve(3.0, {0.0}));
    potential += seconds(t0);
    t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(q.solve(3.0, {0.0}));
    source += seconds(t0);
  }
  state.counters["unknowns"] = p.unknowns();
  state.counters["potential_s"] = potential / double(state.iterations());
  state.counters["source_s"] = source / double(state.iterations());
  state.counters["ratio"] = potential / source;
}
BENCHMARK(bmFormulation)->Args({2048, 1})->Args({2048, 2})->Iterations(3)->Unit(benchmark::kSecond);

// One frequency in finite and in deep water on the same half hemisphere, both timed in each
// iteration, and each one's assembly apart: {panels, threads, 10 omega}; depth 5 radii, omega
// 1 and 3 rad/s (k h 0.73 and 4.6, both solved with the finite-depth Green function).
void bmFiniteDepth(benchmark::State& state) {
  setThreads(int(state.range(1)));
  const hydro::BemSolver& deep = solver(int(state.range(0)));
  const hydro::BemSolver& finite =
      solver(int(state.range(0)), true, hydro::BemFormulation::Potential, 5.0);
  const double omega = 0.1 * double(state.range(2));
  double deepSum = 0.0, finiteSum = 0.0, deepAssembly = 0.0, finiteAssembly = 0.0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    const hydro::BemFrequency d = deep.solve(omega, {0.0});
    deepSum += seconds(t0);
    t0 = std::chrono::steady_clock::now();
    const hydro::BemFrequency f = finite.solve(omega, {0.0});
    finiteSum += seconds(t0);
    deepAssembly += d.timings.assembly;
    finiteAssembly += f.timings.assembly;
  }
  const double n = double(state.iterations());
  state.counters["unknowns"] = finite.unknowns();
  state.counters["deep_s"] = deepSum / n;
  state.counters["finite_s"] = finiteSum / n;
  state.counters["deep_assembly_s"] = deepAssembly / n;
  state.counters["finite_assembly_s"] = finiteAssembly / n;
  state.counters["ratio"] = finiteSum / deepSum;
}
BENCHMARK(bmFiniteDepth)
    ->Args({2048, 1, 30})
    ->Args({2048, 2, 30})
    ->Args({2048, 1, 10})
    ->Args({2048, 2, 10})
    ->Iterations(3)
    ->Unit(benchmark::kSecond);

// The panels of a 500-face hemisphere.
std::vector<hydro::Panel> hemispherePanels() {
  const geometry::Mesh m = hydro::wettedSurface(geometry::makeHemisphere(1.0, 500));
  std::vector<hydro::Panel> panels;
  for (std::size_t i = 0; i < m.faceCount(); ++i) {
    std::array<Vec3, 4> v{};
    for (int k = 0; k < m.faces()[i].size(); ++k)
      v[k] = m.vertices()[m.faces()[i].v[k]];
    panels.push_back(hydro::makePanel(v.data(), m.faces()[i].size()));
  }
  return panels;
}

// Influence of one panel on one field point (Rankine + image + wave part), ns per pair.
void bmPanelPair(benchmark::State& state) {
  const std::vector<hydro::Panel> panels = hemispherePanels();
  const double k = 9.0 / kGravity;
  benchmark::DoNotOptimize(hydro::waveTerm(1.0, -1.0));  // the table, before timing
  std::size_t pairs = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < panels.size(); i += 7) {
      for (std::size_t j = 0; j < panels.size(); ++j) {
        benchmark::DoNotOptimize(hydro::panelInfluence(panels[i].centroid, panels[j], k, i == j));
        ++pairs;
      }
    }
  }
  state.SetItemsProcessed(int64_t(pairs));
}
BENCHMARK(bmPanelPair)->Unit(benchmark::kMillisecond);

// Influence (single and double layer) of one panel on one field point, ns per pair.
void bmPanelLayers(benchmark::State& state) {
  const std::vector<hydro::Panel> panels = hemispherePanels();
  const double k = 9.0 / kGravity;
  benchmark::DoNotOptimize(hydro::waveTerm(1.0, -1.0));
  std::size_t pairs = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < panels.size(); i += 7) {
      for (std::size_t j = 0; j < panels.size(); ++j) {
        benchmark::DoNotOptimize(hydro::panelLayers(panels[i].centroid, panels[j], k, i == j));
        ++pairs;
      }
    }
  }
  state.SetItemsProcessed(int64_t(pairs));
}
BENCHMARK(bmPanelLayers)->Unit(benchmark::kMillisecond);

// The same in water of depth 2 radii (hydro/green_finite_depth.h), nu a = 0.9.
void bmPanelPairFiniteDepth(benchmark::State& state) {
  const std::vector<hydro::Panel> panels = hemispherePanels();
  const hydro::FiniteDepthGreen g(9.0 / kGravity, 2.0);
  benchmark::DoNotOptimize(hydro::waveTerm(1.0, -1.0));  // the deep-water table, before timing
  std::size_t pairs = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < panels.size(); i += 7) {
      for (std::size_t j = 0; j < panels.size(); ++j) {
        benchmark::DoNotOptimize(
            hydro::panelInfluenceFiniteDepth(panels[i].centroid, panels[j], g, i == j));
        ++pairs;
      }
    }
  }
  state.SetItemsProcessed(int64_t(pairs));
}
BENCHMARK(bmPanelPairFiniteDepth)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
