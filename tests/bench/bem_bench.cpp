// Panel-method timings: one frequency (assembly + LU + solves) against LAPACK's zgetrf alone
// at the same number of unknowns, and the assembly cost per panel pair, on one and two
// threads.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <complex>
#include <map>
#include <random>
#include <vector>

#define lapack_complex_double std::complex<double>
#include <lapacke.h>

#include "seaway/geometry/generators.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/green.h"

namespace {

using namespace seaway;

// Hemisphere of about `panels` faces, solved on its symmetric half.
const hydro::BemSolver& solver(int panels) {
  static std::map<int, hydro::BemSolver> cache;
  auto it = cache.find(panels);
  if (it == cache.end())
    it = cache
             .emplace(panels,
                      hydro::BemSolver(hydro::wettedSurface(geometry::makeHemisphere(1.0, panels)),
                                       hydro::BemOptions{}))
             .first;
  return it->second;
}

// One frequency, six radiation modes and one heading.
void bmFrequency(benchmark::State& state) {
  omp_set_num_threads(int(state.range(1)));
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

// zgetrf alone on a random complex matrix of the same size as the symmetric solve (two
// systems of `unknowns`).
void bmZgetrf(benchmark::State& state) {
  const int n = int(state.range(0));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::complex<double>> a0(std::size_t(n) * n);
  for (auto& v : a0)
    v = {u(rng), u(rng)};
  for (int i = 0; i < n; ++i)
    a0[std::size_t(i) * n + i] += double(n);
  std::vector<lapack_int> ipiv(static_cast<std::size_t>(n));
  for (auto _ : state) {
    std::vector<std::complex<double>> a = a0;
    benchmark::DoNotOptimize(LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, a.data(), n, ipiv.data()));
  }
}
BENCHMARK(bmZgetrf)->Arg(242)->Arg(968)->Arg(3042)->Unit(benchmark::kMillisecond);

// Influence of one panel on one field point (Rankine + image + wave part), ns per pair.
void bmPanelPair(benchmark::State& state) {
  const geometry::Mesh m = hydro::wettedSurface(geometry::makeHemisphere(1.0, 500));
  std::vector<hydro::Panel> panels;
  for (std::size_t i = 0; i < m.faceCount(); ++i) {
    std::array<Vec3, 4> v{};
    for (int k = 0; k < m.faces()[i].size(); ++k)
      v[k] = m.vertices()[m.faces()[i].v[k]];
    panels.push_back(hydro::makePanel(v.data(), m.faces()[i].size()));
  }
  const double k = 9.0 / kGravity;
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

}  // namespace

BENCHMARK_MAIN();
