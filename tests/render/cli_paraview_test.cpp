// seaway render CASE.yaml --pvd DIR through the real executable: the ParaView series of a run
// (view/paraview.h) read back by VTK's own XML reader (vtkXMLUnstructuredGridReader, which
// shares nothing with our writer): every frame's hull with its pressure and wave surface with
// its elevation, the collection's entries, and the refusals.

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "seaway_test.h"

namespace seaway::test {
namespace {

namespace fs = std::filesystem;

const char* kCase = R"(name: pvd case
ship:
  hull: {generate: "box:60,12,3,7", panels: 300}
  kg: 4 m
  gyradius: [4 m, 15 m, 15 m]
waves: {type: regular, height: 1.5 m, period: 6 s, heading: 120 deg}
hydrodynamics:
  level: body-nonlinear-fk
  added_mass: {diagonal: [1e5, 5e5, 1e6, 2e6, 2e8, 2e8]}
  damping: {diagonal: [0, 1e5, 5e5, 0, 1e8, 1e8]}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: 20 s, dt: 0.05 s, dofs: [heave, roll, pitch]}
)";

struct DataSet {
  double t = 0.0;
  std::string group, file;
};

std::vector<DataSet> readCollection(const std::string& path) {
  std::vector<DataSet> out;
  std::ifstream in(path);
  const std::regex entry(
      R"re(<DataSet timestep="([^"]+)" group="([^"]*)" part="\d+" file="([^"]+)"/>)re");
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, entry))
      out.push_back({std::stod(m[1]), m[2], m[3]});
  }
  return out;
}

class CliParaview : public ScratchFolderTest {};

TEST_F(CliParaview, ASeriesThatVtkReads) {
  const std::string c = write("case.yaml", kCase);
  const RunResult r = runSeaway("render " + c + " --pvd " + path("series") +
                                " --from 10 --to 16 --every 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<DataSet> sets = readCollection(path("series/pvd_case.pvd"));
  std::vector<double> hullTimes;
  int waves = 0;
  for (const DataSet& d : sets) {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    const std::string file = path("series/" + d.file);
    ASSERT_TRUE(fs::exists(file)) << file;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    ASSERT_GT(grid->GetNumberOfPoints(), 0) << file;
    ASSERT_GT(grid->GetNumberOfCells(), 0) << file;
    if (d.group == "hull") {
      hullTimes.push_back(d.t);
      vtkDataArray* p = grid->GetPointData()->GetArray("pressure_kPa");
      ASSERT_NE(p, nullptr) << file;
      double range[2];
      p->GetRange(range);
      // Dry panels at zero; the keel 3 m down, below the wave and rolling, at most a hull's
      // depth (7 m) below the surface.
      EXPECT_GE(range[0], 0.0);
      EXPECT_GT(range[1], 1.025 * 9.81 * 2.0);
      EXPECT_LT(range[1], 1.025 * 9.81 * 7.0);
    } else if (d.group == "wave surface") {
      ++waves;
      vtkDataArray* e = grid->GetPointData()->GetArray("elevation_m");
      ASSERT_NE(e, nullptr) << file;
      double range[2];
      e->GetRange(range);
      EXPECT_NEAR(range[1], 0.75, 0.1);  // the regular wave's crest, after the ramp
      EXPECT_NEAR(range[0], -0.75, 0.1);
    }
  }
  EXPECT_EQ(hullTimes, (std::vector<double>{10, 12, 14, 16}));
  EXPECT_EQ(waves, 4);
  EXPECT_NE(r.output.find("4 frames"), std::string::npos) << r.output;
}

TEST_F(CliParaview, Refusals) {
  const std::string c = write("case.yaml", kCase);
  const std::string file = write("taken.txt", "a file");
  RunResult r = runSeaway("render " + c + " --pvd " + file + " --quiet");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--pvd"), std::string::npos) << r.output;
  EXPECT_EQ(fileText(file), "a file");
  r = runSeaway("render " + c + " --pvd " + c + " --quiet");
  EXPECT_EQ(r.status, 2) << r.output;
  r = runSeaway("render " + c + " --pvd " + path("s") + " --every 0 --quiet");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--every"), std::string::npos) << r.output;
  EXPECT_NE(fileText(c).find("pvd case"), std::string::npos);
}

}  // namespace
}  // namespace seaway::test
