// Vortex-lattice benchmarks: the cost of one time step of two fins of 8 x 4 panels with a
// 40-row wake (a ship with a pair of stabiliser fins rolling in waves), prescribed and free;
// one step of the frozen-wake FinLattice (one fin and two); and a ship step of the S175
// stabiliser case (body-nonlinear Froude-Krylov, active fins) with the fins on the frozen-wake
// lattice against the quasi-steady lift curve (counter ms_per_step; compare the two).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <string>
#include <vector>

#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/forces/fin_lattice.h"
#include "seaway/forces/vortex_lattice.h"

namespace {

using seaway::Vec3;
using seaway::forces::FoilKinematics;
using seaway::forces::LatticeOptions;
using seaway::forces::Planform;
using seaway::forces::VortexLatticeSurface;
using seaway::forces::WakeModel;

// The benchmarks' fin: span 1.2 m, chords 0.8 / 0.6 m, root to tip; 8 x 4 panels, 40 wake rows.
Planform benchFin() {
  Planform p;
  p.span = 1.2;
  p.rootChord = 0.8;
  p.tipChord = 0.6;
  p.layout = seaway::forces::PlanformLayout::kRootToTip;
  return p;
}

LatticeOptions benchLattice() {
  LatticeOptions l;
  l.spanwise = 8;
  l.chordwise = 4;
  l.maxWakeRows = 40;
  return l;
}

// Two fins stepped together at 5 m/s with roll-driven heave and deflection; the wakes are
// filled to 40 rows before timing.
void twoFins(benchmark::State& state, WakeModel wake) {
  const Planform p = benchFin();
  LatticeOptions l = benchLattice();
  l.wake = wake;
  VortexLatticeSurface fins[2] = {VortexLatticeSurface(p, l), VortexLatticeSurface(p, l)};
  const Vec3 flow(-5.0, 0.0, 0.0);
  const double dt = 0.05;
  double t = 0.0;
  const auto advance = [&] {
    t += dt;
    for (int f = 0; f < 2; ++f) {
      FoilKinematics k;
      k.position = Vec3(0.0, f == 0 ? 3.0 : -3.0, -2.0);
      k.heave = 0.1 * std::sin(0.8 * t);
      k.heaveRate = 0.08 * std::cos(0.8 * t);
      k.deflection = 0.1 * std::sin(0.8 * t + 0.5);
      k.deflectionRate = 0.08 * std::cos(0.8 * t + 0.5);
      fins[f].step(dt, k, flow);
    }
  };
  for (int n = 0; n < 45; ++n)
    advance();
  for (auto _ : state) {
    advance();
    benchmark::DoNotOptimize(fins[0].loads().lift + fins[1].loads().lift);
  }
  state.counters["wake_rows"] = fins[0].wakeRows();
}

void twoFinsPrescribedWake(benchmark::State& state) {
  twoFins(state, WakeModel::kPrescribed);
}
BENCHMARK(twoFinsPrescribedWake)->Unit(benchmark::kMicrosecond);

void twoFinsFreeWake(benchmark::State& state) {
  twoFins(state, WakeModel::kFree);
}
BENCHMARK(twoFinsFreeWake)->Unit(benchmark::kMicrosecond);

// Frozen-wake lattices of the same fin at 5 m/s, dt 0.05 s, stepped with heave and deflection.
void finLattices(benchmark::State& state, int count) {
  const Planform p = benchFin();
  const LatticeOptions l = benchLattice();
  const double dt = 0.05;
  std::vector<seaway::forces::FinLattice> fins(static_cast<std::size_t>(count),
                                               seaway::forces::FinLattice(p, l, 5.0, dt, 0.01));
  double t = 0.0;
  for (auto _ : state) {
    t += dt;
    double lift = 0.0;
    for (seaway::forces::FinLattice& fin : fins) {
      seaway::forces::FinKinematics k;
      k.inflow = Vec3(-5.0, 0.0, -0.08 * std::cos(0.8 * t));
      k.angularVelocity = Vec3(0.02 * std::cos(0.8 * t), 0.0, 0.0);
      k.deflection = 0.1 * std::sin(0.8 * t + 0.5);
      k.deflectionRate = 0.08 * std::cos(0.8 * t + 0.5);
      fin.step(k);
      lift += fin.loads().lift;
    }
    benchmark::DoNotOptimize(lift);
  }
  state.counters["wake_rows"] = fins.front().wakeRows();
}

void finLatticeStep(benchmark::State& state) {
  finLattices(state, 1);
}
BENCHMARK(finLatticeStep)->Unit(benchmark::kMicrosecond);

void twoFinLatticesStep(benchmark::State& state) {
  finLattices(state, 2);
}
BENCHMARK(twoFinLatticesStep)->Unit(benchmark::kMicrosecond);

class NullRecorder : public seaway::build::Recorder {
 public:
  void begin(const std::vector<std::string>&) override {}
  void row(const std::vector<double>&) override {}
};

// 20 s (200 steps of 0.1 s) of resources/cases/stabilisers_s175_fins.yaml with active fins,
// the fin pair on the given lift model. Counter ms_per_step: CPU time per ship step.
void shipStep(benchmark::State& state, const std::string& liftModel) {
  std::vector<std::string> overrides = {"simulation.duration=20 s",
                                        "control.roll_stabiliser.mode=active_fins"};
  if (!liftModel.empty())
    overrides.push_back("appendages.1.lift=" + liftModel);
  const seaway::Case c = seaway::loadCase(
      std::string(SEAWAY_SOURCE_DIR) + "/resources/cases/stabilisers_s175_fins.yaml", overrides);
  double cpu = 0.0, steps = 0.0, finLift = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    seaway::build::Run run(c);
    NullRecorder rec;
    state.ResumeTiming();
    const std::clock_t c0 = std::clock();
    const seaway::build::RunSummary s = run.execute(rec);
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    steps += static_cast<double>(s.steps);
    const auto lift = s.stats.find("fin_a_lift_kN");
    finLift = lift != s.stats.end() ? lift->second.maxAbs : 0.0;
  }
  state.counters["ms_per_step"] = 1e3 * cpu / steps;
  state.counters["fin_lift_max_kN"] = finLift;
}

void shipStepQuasiSteadyFins(benchmark::State& state) {
  shipStep(state, "");
}
BENCHMARK(shipStepQuasiSteadyFins)->Unit(benchmark::kMillisecond)->Iterations(3);

void shipStepVortexLatticeFins(benchmark::State& state) {
  shipStep(state, "{model: vortex-lattice, spanwise: 8, chordwise: 4, wake_rows: 40}");
}
BENCHMARK(shipStepVortexLatticeFins)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
