// seaway mesh generate | info | convert, run as the real program.

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "seaway_test.h"

namespace seaway::test {
namespace {

namespace fs = std::filesystem;

class CliMesh : public test::ScratchFolderTest {};

// The number after "key": in a JSON text.
double jsonNumber(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  EXPECT_NE(at, std::string::npos) << key;
  if (at == std::string::npos)
    return NAN;
  return std::stod(json.substr(at + key.size() + 3));
}

// Exit status 2 with a message that names `what`.
void expectBadInput(const RunResult& r, const std::string& what) {
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
}

TEST_F(CliMesh, GeneratesABoxAndReportsIt) {
  const std::string out = path("box.stl");
  RunResult r = runSeaway(
      "mesh generate box --length '100 m' --beam 20 --draft 5 --depth 8 --panels 1000 --out " +
      out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("below the waterline"), std::string::npos);
  EXPECT_TRUE(fs::exists(out));
  r = runSeaway("mesh info " + out + " --json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NEAR(jsonNumber(r.output, "signed_volume_m3"), 16000.0, 1e-2);
  EXPECT_NE(r.output.find("\"watertight\": true"), std::string::npos);
  EXPECT_EQ(jsonNumber(r.output, "open_edges"), 0.0);
  EXPECT_NEAR(jsonNumber(r.output, "faces_below_waterline"), 2 * 1000, 600);  // STL: triangles
  r = runSeaway("mesh info " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("watertight    yes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("normals outward"), std::string::npos) << r.output;
}

TEST_F(CliMesh, GeneratesEveryKind) {
  const std::string kinds[] = {
      "sphere --radius 1",
      "hemisphere --radius 1",
      "cylinder --radius 1 --draft 2 --freeboard 0.5",
      "hcylinder --radius 1 --length 10 --draft 1.5",
      "wigley --length 100 --beam 10 --draft 6.25 --coefficients 0.2,0,1",
      "s175",
  };
  int i = 0;
  for (const std::string& k : kinds) {
    const std::string out = path("m" + std::to_string(i++) + ".obj");
    const RunResult r = runSeaway("mesh generate " + k + " --panels 300 --out " + out);
    EXPECT_EQ(r.status, 0) << k << ": " << r.output;
    const RunResult info = runSeaway("mesh info " + out + " --json");
    EXPECT_EQ(info.status, 0) << info.output;
    const bool open = k.rfind("hemisphere", 0) == 0;
    EXPECT_NE(info.output.find(open ? "\"watertight\": false" : "\"watertight\": true"),
              std::string::npos)
        << k << info.output;
    EXPECT_GT(jsonNumber(info.output, "open_volume_m3"), 0.0) << k;
  }
}

TEST_F(CliMesh, InfoTakesHullSpecsAndScale) {
  RunResult r = runSeaway("mesh info s175@1000 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NEAR(jsonNumber(r.output, "faces_below_waterline"), 1000, 300);
  r = runSeaway("mesh info " + sourcePath("resources/hulls/kcs_model_mm.stl") + " --scale 0.03789");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("watertight    no"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("17200"), std::string::npos) << r.output;
  r = runSeaway("mesh info " + sourcePath("resources/hulls/kcs_model_mm.stl") +
                " --scale 0.03789 --json");
  EXPECT_NEAR(jsonNumber(r.output, "open_edges"), 1988, 0);
  EXPECT_NE(r.output.find("\"extent\": [244.0"), std::string::npos) << r.output;
}

TEST_F(CliMesh, ConvertsTheKcsModelToFullScale) {
  const std::string out = path("kcs.ply");
  RunResult r = runSeaway("mesh convert " + sourcePath("resources/hulls/kcs_model_mm.stl") + " " +
                          out + " --scale 0.03789 --origin '115 m,0,0' --repair");
  ASSERT_EQ(r.status, 0) << r.output;
  r = runSeaway("mesh info " + out + " --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto at = r.output.find("\"bounds_min\": [");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(r.output.substr(at + 15)), -123.05, 0.01);
  EXPECT_EQ(jsonNumber(r.output, "inconsistent_edges"), 0.0);
}

TEST_F(CliMesh, BadFilesExitWithStatusTwoNamingTheFile) {
  expectBadInput(runSeaway("mesh info " + write("empty.stl", "")),
                 path("empty.stl") + ": the mesh file is empty");
  // A binary STL header counting 100 triangles, followed by one.
  std::string stl(80, ' ');
  const std::uint32_t count = 100;
  stl.append(reinterpret_cast<const char*>(&count), 4);
  stl.append(50, '\0');
  expectBadInput(runSeaway("mesh info " + write("cut.stl", stl)),
                 path("cut.stl") + ": truncated binary STL");
  expectBadInput(
      runSeaway("mesh info " + write("nan.obj", "v 0 0 0\nv nan 1 0\nv 0 1 0\nf 1 2 3\n")),
      path("nan.obj") + ":2: coordinate 'nan' is not finite (NaN or Inf)");
  expectBadInput(runSeaway("mesh info " + write("m.xyz", "1 2 3\n")),
                 path("m.xyz") + ": unknown mesh format");
  expectBadInput(runSeaway("mesh info " + path("missing.stl")), path("missing.stl"));
  expectBadInput(runSeaway("mesh info " + write("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n")),
                 "no faces");
}

TEST_F(CliMesh, NonsenseParametersExitWithStatusTwoNamingTheOption) {
  const std::string out = " --out " + path("x.stl");
  expectBadInput(runSeaway("mesh generate sphere --radius -1" + out), "'--radius'");
  expectBadInput(runSeaway("mesh generate sphere --radius 1 --panels 3" + out), "'--panels'");
  expectBadInput(runSeaway("mesh generate sphere --radius 1 --panels 2.5" + out), "'--panels'");
  expectBadInput(runSeaway("mesh generate sphere --radius '1 s'" + out), "'--radius'");
  expectBadInput(runSeaway("mesh generate sphere" + out), "'--radius'");
  expectBadInput(runSeaway("mesh generate sphere --radius 1 --beam 2" + out), "'--beam'");
  expectBadInput(runSeaway("mesh generate box --length 10 --beam 4 --draft 5 --depth 3" + out),
                 "'--draft'");
  expectBadInput(runSeaway("mesh generate hcylinder --radius 1 --length 10 --draft 3" + out),
                 "'--draft'");
  expectBadInput(
      runSeaway("mesh generate wigley --length 100 --beam 10 --draft 6 --coefficients 1,2" + out),
      "'--coefficients'");
  expectBadInput(
      runSeaway("mesh generate wigley --length 100 --beam 10 --draft 6 --coefficients -3,0,0" +
                out),
      "'--coefficients'");
  expectBadInput(runSeaway("mesh generate torus --radius 1" + out), "unknown mesh kind");
  expectBadInput(runSeaway("mesh generate sphere --radius 1"), "'--out'");
  expectBadInput(runSeaway("mesh generate sphere --radius 1 --out " + path("x.xyz")),
                 path("x.xyz"));
  expectBadInput(runSeaway("mesh info box:10,-4,2"), "'beam'");
  expectBadInput(runSeaway("mesh info s175 --axes x,x,z"), "'--axes'");
  expectBadInput(runSeaway("mesh frobnicate"), "unknown verb");
  EXPECT_FALSE(fs::exists(path("x.stl")));
}

TEST_F(CliMesh, HelpDescribesEveryVerb) {
  const RunResult r = runSeaway("mesh --help");
  EXPECT_EQ(r.status, 0);
  for (const char* word : {"generate", "info", "convert", "wigley", "--panels", "--scale"}) {
    EXPECT_NE(r.output.find(word), std::string::npos) << word;
  }
}

}  // namespace
}  // namespace seaway::test
