// Hostile inputs through the real executable: each of these crashed, aborted or was accepted
// silently before, and must now be refused with exit status 2 and a message naming the file
// and the key (or, for a sweep, recorded per point while the sweep goes on).

#include <cstdint>
#include <cstdio>
#include <string>

#include "seaway_test.h"

namespace seaway::test {
namespace {

const char* kCase = R"(name: hostile
ship:
  hull: {generate: "box:60,12,4,8", panels: 200}
  kg: 4 m
  gyradius: [4 m, 17 m, 17 m]
waves: {type: regular, height: 1 m, period: 8 s, heading: 90 deg}
simulation: {duration: 2 s}
)";

class Hostile : public ScratchFolderTest {};

TEST_F(Hostile, AnOverrideThroughAValueNamesTheKey) {
  const std::string c = write("c.yaml", kCase);
  const RunResult r = runSeaway("run " + c + " --quiet --out " + path("o") + " --set ship.kg.x=5");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'ship.kg.x'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'ship.kg' is a value"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("yaml-cpp"), std::string::npos) << r.output;
}

// A grid key through a scalar aborted the sweep's worker threads (SIGABRT with --jobs 2): now
// every point records the error, the table is written, the exit status is 2.
// A grid key through a value (ship.kg is a number, not a section) is not in the case schema:
// refused before anything runs, naming the key. A value refused at one point only is that
// point's bad input; the other points run.
TEST_F(Hostile, ASweepThroughAValueIsRefusedAndABadValueRecordedPerPoint) {
  write("c.yaml", kCase);
  const std::string s =
      write("s.yaml", "case: c.yaml\ngrid:\n  ship.kg.x: [1, 2]\nmetrics: [max_abs_roll_deg]\n");
  const RunResult r = runSeaway("sweep " + s + " --jobs 2 --out " + path("sw"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'ship.kg.x'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not a section"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(path("sw/sweep.csv")));
  const std::string v =
      write("v.yaml",
            "case: c.yaml\ngrid:\n  simulation.dt: [0.05 s, -1 s]\nmetrics: [max_abs_roll_deg]\n");
  const RunResult point = runSeaway("sweep " + v + " --jobs 2 --out " + path("sv"));
  EXPECT_EQ(point.status, 2) << point.output;
  EXPECT_NE(point.output.find("point failed"), std::string::npos) << point.output;
  const std::string table = fileText(path("sv/sweep.csv"));
  EXPECT_NE(table.find(",completed\n"), std::string::npos) << table;
  EXPECT_NE(table.find(",bad-input\n"), std::string::npos) << table;
}

TEST_F(Hostile, ASweepMetricThatDoesNotExistIsRefusedBeforeRunning) {
  write("c.yaml", kCase);
  const std::string s =
      write("s.yaml", "case: c.yaml\ngrid:\n  ship.speed: [0 kn, 1 kn]\nmetrics: [rol_deg.rms]\n");
  const RunResult r = runSeaway("sweep " + s + " --jobs 2 --out " + path("sw"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'metrics'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no channel 'rol_deg'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(path("sw/sweep.csv")));
}

TEST_F(Hostile, CommandLineNumbersAndArgumentsAreReadWhole) {
  write("c.yaml", kCase);
  const std::string s =
      write("s.yaml", "case: c.yaml\ngrid:\n  ship.speed: [0 kn]\nmetrics: [max_abs_roll_deg]\n");
  RunResult r = runSeaway("sweep " + s + " --jobs 2x --out " + path("sw"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'--jobs'"), std::string::npos) << r.output;
  r = runSeaway("run " + path("c.yaml") + " " + path("other.yaml") + " --quiet");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("unexpected argument"), std::string::npos) << r.output;
}

// A PLY face naming a vertex the file does not have crashed assimp in every command that reads
// a hull (SIGSEGV).
TEST_F(Hostile, AMeshWithABadFaceIndexIsRefused) {
  const std::string ply =
      write("bad.ply",
            "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 -1\n1 0 -1\n0 1 -1\n1 1 0\n3 0 1 2\n3 100000 2 3\n");
  for (const std::string& cmd : {"mesh info " + ply, "hydrostatics --hull " + ply}) {
    const RunResult r = runSeaway(cmd);
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.output;
    EXPECT_NE(r.output.find("bad.ply"), std::string::npos) << r.output;
  }
  std::string text = kCase;
  text.replace(text.find("{generate: \"box:60,12,4,8\", panels: 200}"), 39, "{file: bad.ply}");
  const RunResult r = runSeaway("run " + write("c2.yaml", text) + " --quiet --out " + path("o"));
  EXPECT_EQ(r.status, 2) << r.output;
}

// Inputs that were accepted silently: each is refused with exit status 2 naming the key.
TEST_F(Hostile, NonsenseCasesAreRefusedNamingTheKey) {
  const std::string c = write("c.yaml", kCase);
  const std::vector<std::pair<std::string, std::string>> sets = {
      {"simulation.dt=1e-300 s", "'simulation.dt'"},
      {"simulation.duration=1e30 s", "'simulation.duration'"},
      {"simulation.dt=8 s", "'simulation.dt'"},  // beyond RK4's stability for the heave period
      {"ship.mass=1e308 t", "'ship.mass'"},
      {"ship.draft=9 m", "'ship.draft'"},    // deeper than the 8 m hull
      {"waves.depth=3 m", "'waves.depth'"},  // the 4 m draft reaches through the bottom
      {"name=../../x", "'name'"},
      {"name=/tmp/x", "'name'"}};
  for (const auto& [set, key] : sets) {
    const RunResult r =
        runSeaway("run " + c + " --quiet --out " + path("o") + " --set '" + set + "'");
    EXPECT_EQ(r.status, 2) << set << ": " << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << set << ": " << r.output;
  }
  // A key given twice: both lines named.
  std::string twice = kCase;
  twice.insert(twice.find("  gyradius"), "  kg: 5 m\n");
  RunResult r = runSeaway("run " + write("twice.yaml", twice) + " --quiet --out " + path("o"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'ship.kg': given twice, at lines 4 and 5"), std::string::npos)
      << r.output;
  // A 5 MB case file is refused at once (yaml-cpp took 53 s and 3.5 GB for a 52 MB list).
  std::string big = kCase;
  big += "output: {every: 0.1 s}\n#" + std::string(5 << 20, 'x') + "\n";
  r = runSeaway("run " + write("big.yaml", big) + " --quiet --out " + path("o"));
  EXPECT_EQ(r.status, 2) << r.output.substr(0, 300);
  EXPECT_NE(r.output.find("4 MB"), std::string::npos) << r.output.substr(0, 300);
  // A non-UTF-8 name would make summary.json invalid JSON.
  std::string bad = kCase;
  bad.replace(0, std::string("name: hostile").size(), "name: \"caf\xe9\"");
  r = runSeaway("run " + write("bad.yaml", bad) + " --quiet --out " + path("o"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("UTF-8"), std::string::npos) << r.output;
}

// A command does not write its results over the file it reads.
TEST_F(Hostile, AnOutputThatIsAnInputIsRefused) {
  const std::string c = write("c.yaml", kCase);
  const std::string before = fileText(c);
  RunResult r = runSeaway("roll-decay simulate " + c + " --out " + c);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("refusing to write over it"), std::string::npos) << r.output;
  EXPECT_EQ(fileText(c), before);
  r = runSeaway("mesh generate box --length 10 --beam 2 --draft 1 --depth 2 --panels 100 --out " +
                path("m.stl"));
  ASSERT_EQ(r.status, 0) << r.output;
  r = runSeaway("mesh convert " + path("m.stl") + " " + path("m.stl"));
  EXPECT_EQ(r.status, 2) << r.output;
}

// A write that fails (here the file-size limit of the shell, as a full disk would) reports the
// system's reason, exits 1, leaves the existing file as it was and no .partial behind. Before,
// mesh generate --out truncated the existing file and bem exited 0 with truncated files.
TEST_F(Hostile, AFailedWriteKeepsTheOldFileAndSaysWhy) {
  RunResult r = runSeaway(
      "mesh generate box --length 10 --beam 2 --draft 1 --depth 2 --panels 50 "
      "--out " +
      path("m.stl"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string before = fileText(path("m.stl"));
  r = runCommand("bash -c \"trap '' XFSZ; ulimit -f 64; " + std::string(SEAWAY_CLI) +
                 " mesh generate sphere --radius 1 --panels 40000 --out " + path("m.stl") + "\"");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  EXPECT_EQ(fileText(path("m.stl")), before);
  EXPECT_FALSE(std::filesystem::exists(path("m.stl.partial")));
}

// A run's two files form one set: summary.json, written last, names the size and hash of the
// timeseries.csv beside it, so a CSV from one run beside the summary of another (a kill between
// the two renames) is told apart.
TEST_F(Hostile, TheSummaryNamesItsTimeseries) {
  const std::string c = write("c.yaml", kCase);
  RunResult r = runSeaway("run " + c + " --quiet --out " + path("o"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string json = fileText(path("o/summary.json"));
  const std::string csv = fileText(path("o/timeseries.csv"));
  std::uint64_t h = 1469598103934665603ull;
  for (const char ch : csv) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;
  }
  char hex[32];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  EXPECT_NE(json.find("\"bytes\": " + std::to_string(csv.size())), std::string::npos) << json;
  EXPECT_NE(json.find(std::string("\"fnv1a64\": \"") + hex + "\""), std::string::npos) << json;
  // Another run's CSV does not match this summary.
  r = runSeaway("run " + c + " --quiet --out " + path("p") + " --set simulation.duration=3s");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(fileText(path("p/timeseries.csv")), csv);
}

// Errors of the hull and of the output folder name the case file and the key: a generator's
// bad parameter named only 'draft', a folder given as the mesh said "no such mesh file", and an
// --out under a plain file was exit 1 with a raw "filesystem error".
TEST_F(Hostile, HullAndOutputFolderErrorsNameTheFileAndKey) {
  std::string text = kCase;
  const std::string hull = "{generate: \"box:60,12,4,8\", panels: 200}";
  text.replace(text.find(hull), hull.size(), "{generate: \"box:100,20,abc,12\"}");
  RunResult r = runSeaway("run " + write("spec.yaml", text) + " --quiet --out " + path("o"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("spec.yaml: 'ship.hull.generate': 'draft'"), std::string::npos)
      << r.output;
  std::filesystem::create_directories(path("folder.stl"));
  text = kCase;
  text.replace(text.find(hull), hull.size(), "{file: folder.stl}");
  r = runSeaway("run " + write("dir.yaml", text) + " --quiet --out " + path("o"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'ship.hull.file'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is a folder"), std::string::npos) << r.output;
  write("plain", "x");
  r = runSeaway("run " + write("c.yaml", kCase) + " --quiet --out " + path("plain/sub"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'--out'"), std::string::npos) << r.output;
  // A folder where a file is to be written: bad input, said before writing, nothing left.
  std::filesystem::create_directories(path("docs.md"));
  r = runSeaway("devices --markdown --out " + path("docs.md"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("is a folder"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(path("docs.md.partial")));
}

// A hull turned inside out is said to be one (it was "not immersed at draft 1 m").
TEST_F(Hostile, AnInvertedHullIsDiagnosed) {
  std::string obj =
      "v -5 -1 -1\nv 5 -1 -1\nv 5 1 -1\nv -5 1 -1\nv -5 -1 1\nv 5 -1 1\nv 5 1 1\n"
      "v -5 1 1\n";
  // The faces of a closed box, each listed the wrong way round (normals inward).
  for (const char* f :
       {"f 1 2 3 4", "f 5 8 7 6", "f 1 5 6 2", "f 2 6 7 3", "f 3 7 8 4", "f 4 8 5 1"})
    obj += std::string(f) + "\n";
  const RunResult r = runSeaway("hydrostatics --hull " + write("inv.obj", obj));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("negative volume"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace seaway::test
