#pragma once
// Optimisation of case parameters (a tank's period, fin gains, a moving mass's size) for an
// objective made of run metrics, with NLopt's derivative-free local algorithms (BOBYQA,
// COBYLA, Nelder-Mead) within bounds. Every candidate runs the same seeds (common random
// numbers: the objective is a smooth function of the parameters, not a new sample each time),
// its seeds on worker threads; the objective is the weighted sum of the seeds' mean metrics.
// Each evaluation is kept in a history that a later call replays (NLopt's algorithms are
// deterministic), so an optimisation killed part way resumes where it stopped.

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace seaway::analysis {

struct OptimiseParameter {
  std::string key;   // a case key, as `seaway run --set` takes it
  std::string unit;  // the unit text after the numbers ("s", " %"), given to the case parser
  double min = 0.0, max = 0.0, start = 0.0;  // in that unit
  double step = 0.0;                         // initial step in that unit
};

struct OptimiseTerm {
  std::string metric;  // as a sweep's metrics (summaryMetric)
  double weight = 1.0;
};

struct OptimiseConstraint {
  std::string metric;
  std::optional<double> max, min;  // on the seeds' mean
};

enum class OptimiseAlgorithm { kBobyqa, kCobyla, kNelderMead };
// How a candidate is evaluated: time-domain runs over the seeds, or the frequency domain
// (seaway spectral: RAOs times the spectrum, the passive devices linearised; seconds where the
// runs take minutes, for screening; the nonlinear effects are not in it).
enum class OptimiseMethod { kTimeDomain, kFrequencyDomain };
const char* optimiseAlgorithmName(OptimiseAlgorithm a);

struct OptimiseSpec {
  std::string path;                // the optimisation file
  std::string casePath;            // the base case (relative to the file's folder)
  std::vector<std::string> fixed;  // "key=value" overrides of every run
  std::vector<OptimiseParameter> parameters;
  std::vector<OptimiseTerm> objective;
  std::vector<OptimiseConstraint> constraints;  // COBYLA only
  std::vector<long> seeds;                      // empty: the case's own seed
  double statsFrom = 0.0;                       // s
  OptimiseAlgorithm algorithm = OptimiseAlgorithm::kBobyqa;
  OptimiseMethod method = OptimiseMethod::kTimeDomain;
  int maxEvaluations = 50;
  double tolerance = 1e-3;  // relative change of the parameters at which it stops
  // The case keys of a candidate: fixed, then each parameter at x, then waves.seed.
  std::vector<std::string> sets(const std::vector<double>& x, std::optional<long> seed) const;
  // The metrics kept for each evaluation: the objective's, then the constraints' (once each).
  std::vector<std::string> metrics() const;
};

// Parses an optimisation file. Throws InputError naming file, line and key.
OptimiseSpec loadOptimise(const std::string& path);

// One evaluated candidate.
struct OptimiseEvaluation {
  std::vector<double> x;        // parameters in their units
  double objective = 0.0;       // weighted sum of the mean metrics
  std::vector<double> metrics;  // seeds' means, in spec.metrics() order
  bool replayed = false;        // from the history, not run again
};

struct OptimiseResult {
  std::vector<OptimiseEvaluation> history;
  std::size_t best = 0;  // index into history
  std::string status;    // NLopt's reason for stopping, in words
  bool converged = false;
};

// Evaluates a candidate: the metrics of spec.metrics() at x (the seeds' means). Throws
// InputError for bad input of the candidate, Error when a run does not complete.
using CandidateEvaluator = std::function<std::vector<double>(const std::vector<double>& x)>;

// The evaluator of the real thing: spec's case with the candidate's keys, each seed run on up to
// `jobs` threads; a run that stops before its end (capsized, diverged) throws Error naming the
// candidate, since its statistics would describe another run. With the frequency-domain
// method, the case's spectral response instead: metrics rms_roll_deg, rms_pitch_deg,
// rms_heave_m or <channel>.rms, .std (the same: zero mean) and .tz of a `seaway spectral`
// channel (roll_deg, tank_tau_deg, a point's of the case's output.points ...), and of an
// acceleration its crew criteria: .wf_rms (ISO 2631-1 Wf), .msdv_2h (the dose of two hours) and
// .msi_pct (O'Hanlon and McCauley's incidence in two hours).
CandidateEvaluator runEvaluator(const OptimiseSpec& spec, int jobs);
// A frequency-domain metric of a spectral response by name (InputError for another).
struct SpectralResponse;
double spectralMetric(const SpectralResponse& r, const std::string& name);

// Minimises spec's objective. `previous` (the history of an earlier call with the same spec) is
// replayed: while the algorithm asks for exactly its candidates, their values are taken, not
// evaluated again; a candidate that differs throws InputError (the history belongs to another
// optimisation). after(e, k) is called after each evaluation (e.g. to save the history).
OptimiseResult optimise(const OptimiseSpec& spec, const CandidateEvaluator& evaluate,
                        const std::vector<OptimiseEvaluation>& previous = {},
                        const std::function<void(const OptimiseResult&)>& after = {});

// The history as CSV: a comment line with the fingerprint, then evaluation, the parameters (in
// their units, 17 digits: read back exactly), objective, metrics.
void writeOptimiseHistory(std::ostream& out, const OptimiseSpec& spec,
                          const std::string& fingerprint, const OptimiseResult& r);
// Reads a history written by writeOptimiseHistory for this spec and fingerprint; throws
// InputError (file, line) when it is damaged or belongs to another optimisation.
std::vector<OptimiseEvaluation> readOptimiseHistory(const std::string& path,
                                                    const OptimiseSpec& spec,
                                                    const std::string& fingerprint);
// A fingerprint of what the candidates and their values depend on (FNV-1a 64, hex): the case
// file's text and every setting of the optimisation but max_evaluations, which a resumed run
// may raise.
std::string optimiseFingerprint(const OptimiseSpec& spec);

}  // namespace seaway::analysis
