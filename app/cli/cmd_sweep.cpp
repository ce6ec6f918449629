// seaway sweep: parameter sweeps over case keys, as a manifest of independent cases run by an
// engine (threads here, or a SLURM job array), with results that survive a kill.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "command.h"
#include "seaway/analysis/sweep.h"
#include "seaway/analysis/sweep_manifest.h"
#include "seaway/atomic_file.h"
#include "seaway/error.h"

namespace seaway::cli {
namespace {

namespace fs = std::filesystem;
using analysis::SweepManifest;

const char* kHelp =
    "usage: seaway sweep SWEEP.yaml [--out DIR] [--jobs N] [--no-resume]\n"
    "       seaway sweep plan SWEEP.yaml --out DIR\n"
    "       seaway sweep run DIR [--engine local|slurm] [--jobs N] [--no-resume]\n"
    "                [--chunk K | --task-minutes M] [--max-parallel M] [--max-array N]\n"
    "                [--partition P]"
    " [--time LIMIT] [--mem MEM] [--account A] [--dry-run] [--wait]\n"
    "       seaway sweep run-task DIR --list FILE --index I --chunk K [--no-resume]\n"
    "       seaway sweep merge DIR\n"
    "       seaway sweep status DIR\n"
    "\n"
    "Runs a base case over a grid of case keys (and Monte Carlo seeds) and writes DIR/sweep.csv:\n"
    "one row per run with the swept values, the seed, the wave and encounter frequency of the\n"
    "dominant component, the metrics (default max_abs_roll_deg, rms_roll_deg, max_abs_pitch_deg)\n"
    "and the stop reason. A sweep file:\n"
    "  case: parametric_roll.yaml        # relative to the sweep file\n"
    "  set: {simulation.duration: 600 s} # overrides for every point\n"
    "  grid:                             # Cartesian product, last key fastest\n"
    "    waves.frequency: {from: 0.40 rad/s, to: 0.62 rad/s, count: 12}\n"
    "    ship.speed: [0 kn, 5 kn]\n"
    "  seeds: 10                         # optional: each point with waves.seed 1..10 (or a list)\n"
    "  stats_from: 100 s                 # skip the start-up transient\n"
    "  metrics: [max_abs_roll_deg, roll_deg.rms]\n"
    "  baseline: {ship.speed: 0 kn}      # optional: a point to compare with; each metric\n"
    "                                    # gets <metric>_reduction_pct, 100 (1 - m / m_base)\n"
    "                                    # against the point with the same other values\n"
    "\n"
    "plan expands the sweep into DIR/manifest.json: every case checked (keys, values, metrics)\n"
    "and named by a hash of its content. run computes the cases that have no result (all of\n"
    "them with --no-resume), each written atomically to DIR/results/HASH.json:\n"
    "  --engine local   threads of this process (--jobs N, default the number of cores)\n"
    "  --engine slurm   an sbatch job array, each task `seaway sweep run-task` over --chunk K\n"
    "                   cases (default: as many as fill --task-minutes, 10, by a probe of the\n"
    "                   first case); --max-parallel M caps running tasks (--array=0-N%M);\n"
    "                   --max-array N, the site's MaxArraySize - 1 (default 1000), raises\n"
    "                   the chunk so that the array fits;\n"
    "                   --partition, --time, --mem, --account pass to sbatch; --dry-run prints\n"
    "                   the script and submits nothing; --wait returns when the job is done.\n"
    "merge writes DIR/sweep.csv (and with seeds DIR/sweep_stats.csv: per point the mean,\n"
    "standard deviation, minimum and maximum of each metric over the seeds) from whatever is\n"
    "finished, the rest marked missing. status counts done, failed, running and missing cases.\n"
    "seaway sweep SWEEP.yaml is plan, run (local) and merge in one.\n";

int parseJobs(Args& args) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return args.integer("jobs", cores, 1, 256);
}

// The results of the manifest's entries, one line each to stderr (points that failed).
int reportFailures(const std::vector<analysis::SweepPoint>& points) {
  int bad = 0;
  for (const auto& p : points) {
    if (!p.error.empty()) {
      std::cerr << "seaway sweep: point failed: " << p.error << "\n";
      ++bad;
    }
  }
  return bad;
}

std::size_t merge(const fs::path& dir, const SweepManifest& m,
                  std::vector<analysis::SweepPoint>& points) {
  points = analysis::collectPoints(dir, m);
  {
    AtomicFile out(dir / "sweep.csv");
    analysis::writeSweepCsv(out.stream(), m.spec, points);
    out.commit();
  }
  if (!m.spec.seeds.empty()) {
    AtomicFile out(dir / "sweep_stats.csv");
    analysis::writeSeedStatsCsv(out.stream(), m.spec, points);
    out.commit();
  }
  return static_cast<std::size_t>(
      std::count_if(points.begin(), points.end(), [](const auto& p) { return p.missing; }));
}

void progressLine(std::size_t done, std::size_t total) {
  std::cerr << "seaway sweep: " << done << " / " << total << " cases\r" << std::flush;
}

// Plans the sweep into DIR (a manifest beside the sweep file's own outputs).
SweepManifest plan(const std::string& sweepPath, const fs::path& dir) {
  const analysis::SweepSpec spec = analysis::loadSweep(sweepPath);
  analysis::SweepSpec absolute = spec;
  absolute.path = fs::absolute(spec.path).lexically_normal().string();
  const SweepManifest m = analysis::planSweep(absolute);
  refuseOverwritingInput(dir / "manifest.json", {sweepPath, m.spec.casePath}, "--out");
  refuseOverwritingInput(dir / "sweep.csv", {sweepPath, m.spec.casePath}, "--out");
  analysis::writeManifest(dir, m);
  return m;
}

std::vector<std::size_t> toRun(const fs::path& dir, const SweepManifest& m, bool resume) {
  if (resume)
    return analysis::missingEntries(dir, m);
  std::vector<std::size_t> all(m.entries.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    all[i] = i;
  return all;
}

// The classic form: plan, run here, merge.
int runAll(Args& args) {
  const std::string path = args.positional(0, "sweep file");
  const auto outOpt = args.value("out");
  const int jobs = parseJobs(args);
  const bool resume = !args.flag("no-resume");
  args.finish();
  const fs::path dir = outOpt ? fs::path(*outOpt) : fs::path("out") / fs::path(path).stem();
  const SweepManifest m = plan(path, dir);
  const auto todo = toRun(dir, m, resume);
  if (todo.size() < m.entries.size()) {
    std::cerr << "seaway sweep: " << m.entries.size() - todo.size() << " of " << m.entries.size()
              << " cases already done in " << dir.string() << "\n";
  }
  analysis::runEntries(dir, m, todo, jobs, progressLine);
  if (!todo.empty())
    std::cerr << "\n";
  std::vector<analysis::SweepPoint> points;
  merge(dir, m, points);
  const int bad = reportFailures(points);
  std::cout << "seaway sweep: " << points.size() << " points -> " << (dir / "sweep.csv").string()
            << "\n";
  return bad ? 2 : 0;
}

int runPlan(Args& args) {
  const std::string path = args.positional(1, "sweep file");
  const std::string out = args.required("out");
  args.finish();
  const SweepManifest m = plan(path, out);
  const auto missing = analysis::missingEntries(out, m);
  std::cout << "seaway sweep plan: " << m.entries.size() << " cases -> "
            << (fs::path(out) / "manifest.json").string() << " ("
            << m.entries.size() - missing.size() << " already done)\n";
  return 0;
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

std::string selfPath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw Error("cannot find this program's path (/proc/self/exe)");
  return p.string();
}

// Seconds one case takes: the wall time of the finished ones if any (their median), else a
// probe: the first case to run, built and run for a tenth of its duration (at most 60 s of
// simulated time), its stepping scaled to the whole.
double caseSeconds(const fs::path& dir, const SweepManifest& m,
                   const std::vector<std::size_t>& todo) {
  std::vector<double> walls;
  for (const auto& e : m.entries) {
    if (walls.size() >= 50)
      break;
    if (const auto r = analysis::readResult(dir, e.hash))
      walls.push_back(r->wallTime);
  }
  if (!walls.empty()) {
    std::nth_element(walls.begin(), walls.begin() + static_cast<long>(walls.size() / 2),
                     walls.end());
    return walls[walls.size() / 2];
  }
  const auto& e = m.entries[todo.front()];
  const Case full = parseCase(m.caseText, m.spec.casePath, e.sets);
  const double probe = std::min(full.simulation.duration / 10.0, 60.0);
  analysis::ManifestEntry shortened = e;
  std::ostringstream set;
  set << std::setprecision(17) << "simulation.duration=" << probe << " s";
  shortened.sets.push_back(set.str());
  const auto r = analysis::runEntry(m, shortened);
  const double fraction = full.simulation.duration / std::max(probe, 1e-9);
  return r.wallTime * fraction;
}

int runSlurm(Args& args, const fs::path& dir, const SweepManifest& m,
             const std::vector<std::size_t>& todo, bool resume) {
  const int chunkArg = args.integer("chunk", 0, 1, 1000000);
  const auto minutes = args.number("task-minutes");
  const int maxParallel = args.integer("max-parallel", 0, 1, 100000);
  // SLURM's default MaxArraySize is 1001 (indices 0..1000); a site may set it higher.
  const int maxArray = args.integer("max-array", 1000, 1, 4000000);
  const auto partition = args.value("partition");
  const auto timeLimit = args.value("time");
  const auto mem = args.value("mem");
  const auto account = args.value("account");
  const bool dryRun = args.flag("dry-run");
  const bool wait = args.flag("wait");
  args.finish();
  if (chunkArg > 0 && minutes)
    throw InputError("give --chunk or --task-minutes, not both", "", 0, "--chunk");
  if (minutes && !(*minutes > 0.0 && *minutes <= 100000.0))
    throw InputError("must be a positive number of minutes", "", 0, "--task-minutes");
  for (const auto& [name, v] : {std::pair{"partition", partition}, std::pair{"time", timeLimit},
                                std::pair{"mem", mem}, std::pair{"account", account}}) {
    if (v && (v->empty() || v->find_first_of(" \t\n'\"\\$`;&|<>") != std::string::npos))
      throw InputError("'" + *v + "' is not a SLURM value (no spaces or shell characters)", "", 0,
                       std::string("--") + name);
  }
  if (todo.empty()) {
    std::cout << "seaway sweep run: all " << m.entries.size() << " cases are done\n";
    return 0;
  }
  int chunk = chunkArg;
  if (chunk == 0) {
    const double perCase = caseSeconds(dir, m, todo);
    const double target = 60.0 * minutes.value_or(10.0);
    chunk = static_cast<int>(std::clamp(std::floor(target / std::max(perCase, 1e-3)), 1.0,
                                        static_cast<double>(todo.size())));
    std::cerr << "seaway sweep run: about " << std::setprecision(3) << perCase
              << " s a case: " << chunk << " cases a task\n";
  }
  const auto fit = static_cast<int>((todo.size() + static_cast<std::size_t>(maxArray) - 1) /
                                    static_cast<std::size_t>(maxArray));
  if (chunk < fit) {
    std::cerr << "seaway sweep run: " << fit << " cases a task, not " << chunk << ", so that "
              << todo.size() << " cases fit an array of " << maxArray << " tasks (--max-array)\n";
    chunk = fit;
  }
  const std::size_t tasks =
      (todo.size() + static_cast<std::size_t>(chunk) - 1) / static_cast<std::size_t>(chunk);
  const fs::path adir = fs::absolute(dir).lexically_normal();
  const fs::path sdir = adir / "slurm";
  int n = 1;
  while (fs::exists(sdir / ("todo-" + std::to_string(n) + ".txt")))
    ++n;
  const fs::path list = sdir / ("todo-" + std::to_string(n) + ".txt");
  const fs::path script = sdir / ("sweep-" + std::to_string(n) + ".sbatch");
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "#SBATCH --job-name=seaway-sweep\n"
    << "#SBATCH --array=0-" << tasks - 1;
  if (maxParallel > 0)
    s << "%" << maxParallel;
  s << "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << (sdir / "task-%A_%a.out").string() << "\n";
  if (partition)
    s << "#SBATCH --partition=" << *partition << "\n";
  if (timeLimit)
    s << "#SBATCH --time=" << *timeLimit << "\n";
  if (mem)
    s << "#SBATCH --mem=" << *mem << "\n";
  if (account)
    s << "#SBATCH --account=" << *account << "\n";
  s << "# " << todo.size() << " cases of " << m.entries.size() << " in " << tasks << " tasks of "
    << chunk << "\n"
    << "exec " << shellQuote(selfPath()) << " sweep run-task " << shellQuote(adir.string())
    << " --list " << shellQuote(list.string()) << " --index \"$SLURM_ARRAY_TASK_ID\" --chunk "
    << chunk << (resume ? "" : " --no-resume") << "\n";
  if (dryRun) {
    std::cout << s.str();
    return 0;
  }
  fs::create_directories(sdir);
  {
    AtomicFile out(list);
    for (const std::size_t i : todo)
      out.stream() << i << "\n";
    out.commit();
  }
  {
    AtomicFile out(script);
    out.stream() << s.str();
    out.commit();
  }
  std::string command = "sbatch --parsable";
  if (wait)
    command += " --wait";
  command += " " + shellQuote(script.string());
  std::fflush(nullptr);
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe)
    throw Error("cannot start sbatch");
  std::string output;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe))
    output += buf;
  const int status = ::pclose(pipe);
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r'))
    output.pop_back();
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) == 127) {
    throw InputError("sbatch is not available here (is this a SLURM login node?)", "", 0,
                     "--engine");
  }
  if (WEXITSTATUS(status) != 0 && output.empty())
    throw Error("sbatch refused " + script.string() + " (exit status " +
                std::to_string(WEXITSTATUS(status)) + ")");
  const std::string job = output.substr(0, output.find(';'));
  std::cout << "seaway sweep run: job " << job << ": " << tasks << " array tasks of " << chunk
            << " cases (" << todo.size() << " cases) -> " << script.string() << "\n";
  if (wait) {
    const auto st = analysis::sweepStatus(dir, m);
    std::cout << "seaway sweep run: job " << job << " ended: " << st.done << " done, " << st.failed
              << " failed, " << st.missing + st.running << " missing\n";
    return WEXITSTATUS(status) == 0 && st.missing + st.running == 0 ? 0 : 1;
  }
  return 0;
}

int runRun(Args& args) {
  const fs::path dir = args.positional(1, "sweep folder");
  const std::string engine = args.valueOr("engine", "local");
  const bool resume = !args.flag("no-resume");
  if (engine != "local" && engine != "slurm")
    throw InputError("'" + engine + "' is not an engine (local, slurm)", "", 0, "--engine");
  const SweepManifest m = analysis::readManifest(dir);
  if (engine == "slurm") {
    const auto todo = toRun(dir, m, resume);
    return runSlurm(args, dir, m, todo, resume);
  }
  const int jobs = parseJobs(args);
  args.finish();
  const auto todo = toRun(dir, m, resume);
  const std::size_t ran = analysis::runEntries(dir, m, todo, jobs, progressLine);
  if (!todo.empty())
    std::cerr << "\n";
  std::cout << "seaway sweep run: " << ran << " cases run, " << m.entries.size() - todo.size()
            << " already done\n";
  return 0;
}

int runTask(Args& args) {
  const fs::path dir = args.positional(1, "sweep folder");
  const std::string listPath = args.required("list");
  const int index = args.integer("index", -1, 0, 100000000);
  const int chunk = args.integer("chunk", -1, 1, 1000000);
  const bool resume = !args.flag("no-resume");
  args.finish();
  if (index < 0)
    throw InputError("missing", "", 0, "--index");
  if (chunk < 0)
    throw InputError("missing", "", 0, "--chunk");
  const SweepManifest m = analysis::readManifest(dir);
  std::ifstream in(listPath);
  if (!in)
    throw InputError("cannot open the task list", listPath);
  std::vector<std::size_t> list;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::size_t v = 0;
    const auto [end, ec] = std::from_chars(line.data(), line.data() + line.size(), v);
    if (ec != std::errc() || end != line.data() + line.size() || v >= m.entries.size())
      throw InputError("'" + line + "' is not an entry of the manifest", listPath, lineNo);
    list.push_back(v);
  }
  const std::size_t first = static_cast<std::size_t>(index) * static_cast<std::size_t>(chunk);
  if (first >= list.size()) {
    throw InputError("task " + std::to_string(index) + " of " + std::to_string(chunk) +
                         " cases is beyond the list's " + std::to_string(list.size()),
                     listPath, 0, "--index");
  }
  const std::size_t last = std::min(list.size(), first + static_cast<std::size_t>(chunk));
  // Only what is still missing (another task, or an earlier run, may have done the rest).
  std::vector<std::size_t> mine;
  for (std::size_t k = first; k < last; ++k) {
    if (!resume || !analysis::readResult(dir, m.entries[list[k]].hash))
      mine.push_back(list[k]);
  }
  const std::size_t ran = analysis::runEntries(dir, m, mine, 1);
  std::cout << "seaway sweep run-task " << index << ": " << ran << " cases run, "
            << (last - first) - mine.size() << " already done\n";
  return 0;
}

int runMerge(Args& args) {
  const fs::path dir = args.positional(1, "sweep folder");
  args.finish();
  const SweepManifest m = analysis::readManifest(dir);
  std::vector<analysis::SweepPoint> points;
  const std::size_t missing = merge(dir, m, points);
  std::cout << "seaway sweep merge: " << points.size() - missing << " of " << points.size()
            << " cases -> " << (dir / "sweep.csv").string();
  if (missing) {
    std::cout << "; missing:";
    int shown = 0;
    for (const auto& p : points) {
      if (!p.missing)
        continue;
      if (++shown > 20) {
        std::cout << " ...";
        break;
      }
      const auto i = static_cast<std::size_t>(&p - points.data());
      std::cout << " " << i;
    }
  }
  std::cout << "\n";
  return 0;
}

int runStatus(Args& args) {
  const fs::path dir = args.positional(1, "sweep folder");
  args.finish();
  const SweepManifest m = analysis::readManifest(dir);
  const auto st = analysis::sweepStatus(dir, m);
  std::cout << "seaway sweep status: " << m.entries.size() << " cases: " << st.done << " done, "
            << st.failed << " failed, " << st.running << " running, " << st.missing << " missing";
  if (st.stale)
    std::cout << " (" << st.stale << " of them left by a process that is gone)";
  std::cout << "\n";
  for (const std::size_t i : st.failedEntries) {
    const auto r = analysis::readResult(dir, m.entries[i].hash);
    std::cout << "  failed " << i << " (exit status " << (r ? r->exitStatus : 0)
              << "): " << (r ? r->error : std::string()) << "\n";
  }
  return 0;
}

int runSweepCommand(Args& args) {
  const std::string verb = args.positional(0, "sweep file (or plan, run, run-task, merge, status)");
  if (verb == "plan")
    return runPlan(args);
  if (verb == "run")
    return runRun(args);
  if (verb == "run-task")
    return runTask(args);
  if (verb == "merge")
    return runMerge(args);
  if (verb == "status")
    return runStatus(args);
  return runAll(args);
}

}  // namespace

SEAWAY_COMMAND(Command{"sweep", "parameter sweeps over case keys, on local or SLURM engines", kHelp,
                       runSweepCommand});

}  // namespace seaway::cli
