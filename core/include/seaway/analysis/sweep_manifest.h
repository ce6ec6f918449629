#pragma once
// Sweeps as a manifest of independent cases, for engines beyond one process (local threads,
// SLURM job arrays): `plan` expands the grid and the Monte Carlo seeds into entries, each a pure
// function of what it names (the base case's text, its overrides, its seed, the bytes of every
// file the case refers to, the statistics window and this program's version), identified by a
// hash of all that. Each case's result is written atomically under that hash; whatever runs a
// case (a thread here, an array task on another node) writes the same bytes, a rerun skips
// what is done, and `merge` builds the table from whatever is finished.
//
// DIR/manifest.json     the plan (format seaway-sweep-manifest 1)
// DIR/results/H.json    one finished case (written through a unique temporary and renamed)
// DIR/running/H.lock    who is computing it now (host, pid, start): advisory, for status only

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seaway/analysis/sweep.h"

namespace seaway::analysis {

inline constexpr int kManifestFormat = 1;

struct ManifestEntry {
  std::size_t index = 0;
  std::vector<std::string> values;  // one per grid axis
  std::optional<long> seed;         // the waves.seed of this entry (a Monte Carlo sweep)
  std::vector<std::string> sets;    // every override, in order: fixed, grid, seed
  // Files the case refers to (as written in it) and the FNV-1a hash of their bytes.
  std::vector<std::pair<std::string, std::string>> files;
  std::string hash;  // 16 hex digits over all of the above, the case and the version
};

struct SweepManifest {
  SweepSpec spec;
  std::string caseText;  // the base case's bytes, as they were at planning
  std::string version;   // the seaway that planned it
  std::vector<ManifestEntry> entries;
};

// Expands and checks the sweep: every entry's case parses (a grid key the case schema does not
// know is an error naming it), the metrics exist on the first and the last entry's run.
// Throws InputError naming the sweep file and key.
SweepManifest planSweep(const SweepSpec& spec);

// Writes DIR/manifest.json (atomically). Results already in DIR stay: those whose entry is
// unchanged count as done, the others are simply not read.
void writeManifest(const std::filesystem::path& dir, const SweepManifest& m);
// Reads DIR/manifest.json; throws InputError naming the file (and line) when it is missing,
// damaged, of another format or written by another version of seaway ("plan it again").
SweepManifest readManifest(const std::filesystem::path& dir);

// The outcome of one case.
struct CaseResult {
  std::string hash;
  int exitStatus = 0;  // 0 ran (whatever its stop reason), 2 bad input, 1 failed
  std::string error;
  double waveFrequency = 0.0;
  double encounterFrequency = 0.0;
  double wallTime = 0.0;  // s, kept for cost estimates; never part of the table
  build::RunSummary summary;
};

// Runs one entry in this thread (its loops on this thread alone, so that every engine gives
// the same bits). Throws InputError when the base case or a file it refers to has changed
// since planning (the result would not belong to the hash).
CaseResult runEntry(const SweepManifest& m, const ManifestEntry& e,
                    const std::atomic<bool>* cancel = nullptr);

std::filesystem::path resultPath(const std::filesystem::path& dir, const std::string& hash);
// Writes the result atomically under a temporary name unique to this process and thread.
void writeResult(const std::filesystem::path& dir, const CaseResult& r);
// A finished result of this hash, or nothing when there is none or it is unreadable (a
// damaged file is never taken as done).
std::optional<CaseResult> readResult(const std::filesystem::path& dir, const std::string& hash);

// Entries (indices) with no finished result.
std::vector<std::size_t> missingEntries(const std::filesystem::path& dir, const SweepManifest& m);

// Runs the given entries on up to `jobs` threads, writing each result as it finishes, with a
// lock file while it runs. progress(done, total) after each (serialised). Returns how many ran.
// A cancelled case writes no result.
std::size_t runEntries(const std::filesystem::path& dir, const SweepManifest& m,
                       const std::vector<std::size_t>& indices, int jobs,
                       const std::function<void(std::size_t, std::size_t)>& progress = {},
                       const std::atomic<bool>* cancel = nullptr);

// The points of the table from whatever is finished (unfinished ones flagged missing).
std::vector<SweepPoint> collectPoints(const std::filesystem::path& dir, const SweepManifest& m);

// With seeds: per grid point and metric, the mean, the sample standard deviation, minimum and
// maximum over the seeds that finished, and their count.
void writeSeedStatsCsv(std::ostream& out, const SweepSpec& spec,
                       const std::vector<SweepPoint>& pts);

struct SweepStatus {
  std::size_t done = 0, failed = 0, running = 0, missing = 0;
  std::size_t stale = 0;  // lock files of processes on this host that are gone (a kill)
  std::vector<std::size_t> failedEntries, runningEntries, missingEntries;
};
SweepStatus sweepStatus(const std::filesystem::path& dir, const SweepManifest& m);

}  // namespace seaway::analysis
