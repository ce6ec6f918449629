// seaway render CASE.yaml --pvd DIR through the real executable: the ParaView series of a run
// (view/paraview.h) read back by VTK's own XML reader (vtkXMLUnstructuredGridReader, which
// shares nothing with our writer): every frame's hull with its pressure and wave surface with
// its elevation, the collection's entries, and the refusals.

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// The hull's pressure by part (--pressure): at every vertex of a frame the hydrostatic and
// Froude-Krylov parts add up to the total, the hydrostatic one is -rho g z of the vertex's
// earth height where the hull is wet, and both are zero where it is dry; radiation and
// diffraction are refused (not built yet).
TEST_F(CliParaview, ThePressureByPart) {
  const std::string c = write("case.yaml", kCase);
  std::vector<std::vector<double>> values(3);
  std::vector<double> z;
  const char* parts[3] = {"total", "hydrostatic", "fk"};
  const char* arrays[3] = {"pressure_kPa", "hydrostatic_pressure_kPa",
                           "Froude-Krylov_pressure_kPa"};
  for (int k = 0; k < 3; ++k) {
    const std::string dir = path(std::string("series_") + parts[k]);
    const RunResult r =
        runSeaway("render " + c + " --pvd " + dir + " --from 12 --to 12.5 --every 1 --pressure " +
                  parts[k] + " --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::vector<DataSet> sets = readCollection(dir + "/pvd_case.pvd");
    for (const DataSet& d : sets) {
      if (d.group != "hull")
        continue;
      vtkNew<vtkXMLUnstructuredGridReader> reader;
      const std::string file = dir + "/" + d.file;
      reader->SetFileName(file.c_str());
      reader->Update();
      vtkUnstructuredGrid* grid = reader->GetOutput();
      vtkDataArray* p = grid->GetPointData()->GetArray(arrays[k]);
      ASSERT_NE(p, nullptr) << file << " " << arrays[k];
      for (vtkIdType i = 0; i < p->GetNumberOfTuples(); ++i)
        values[k].push_back(p->GetTuple1(i));
      if (k == 0)
        for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
          z.push_back(grid->GetPoint(i)[2]);
    }
  }
  ASSERT_FALSE(values[0].empty());
  ASSERT_EQ(values[1].size(), values[0].size());
  ASSERT_EQ(values[2].size(), values[0].size());
  int wet = 0, crest = 0;
  double fkLargest = 0.0;
  for (std::size_t i = 0; i < values[0].size(); ++i) {
    EXPECT_NEAR(values[1][i] + values[2][i], values[0][i], 1e-9 * (1.0 + std::abs(values[0][i])));
    if (values[0][i] > 0.0) {
      ++wet;
      EXPECT_NEAR(values[1][i], -1.025 * 9.81 * z[i], 1e-9 * (1.0 + std::abs(values[1][i])));
      if (z[i] > 0.0)
        ++crest;  // wet above the mean level: the hydrostatic part negative there
      fkLargest = std::max(fkLargest, std::abs(values[2][i]));
    } else {
      EXPECT_EQ(values[1][i], 0.0);
      EXPECT_EQ(values[2][i], 0.0);
    }
  }
  EXPECT_GT(wet, 0);
  // The regular wave's dynamic pressure at most rho g a (0.75 m) near the surface.
  EXPECT_GT(fkLargest, 0.5);
  EXPECT_LT(fkLargest, 1.025 * 9.81 * 0.75 * 1.2);
  std::printf("%d wet vertices, %d of them above the mean level; largest Froude-Krylov %.3f kPa\n",
              wet, crest, fkLargest);
  // Constant added mass and damping: no panels' radiation pressure to draw.
  const RunResult no = runSeaway("render " + c + " --pvd " + path("s") + " --pressure radiation");
  EXPECT_EQ(no.status, 2) << no.output;
  EXPECT_NE(no.output.find("hydrodynamics.radiation"), std::string::npos) << no.output;
  const RunResult bad = runSeaway("render " + c + " --pvd " + path("s") + " --pressure total2");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--pressure"), std::string::npos) << bad.output;
}

// With the panel method's radiation: the total is the hydrostatic, Froude-Krylov, radiation and
// diffraction parts at every vertex; the two linear parts (on the mean wetted hull) are of the
// wave's order.
TEST_F(CliParaview, TheRadiationAndDiffractionParts) {
  const std::string c = write("case.yaml", R"(name: pvd case
ship:
  hull: {generate: "box:60,12,3,7", panels: 300}
  kg: 4 m
  gyradius: [4 m, 15 m, 15 m]
waves: {type: regular, height: 1.5 m, period: 6 s, heading: 120 deg}
hydrodynamics:
  level: body-nonlinear-fk
  radiation: {bem: {omegas: [0.4, 0.7, 1.0, 1.3, 1.6], heading_step: 30 deg}}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: 20 s, dt: 0.05 s}
)");
  setenv("SEAWAY_CACHE_DIR", path("cache").c_str(), 1);
  const char* parts[5] = {"total", "hydrostatic", "fk", "radiation", "diffraction"};
  const char* arrays[5] = {"pressure_kPa", "hydrostatic_pressure_kPa", "Froude-Krylov_pressure_kPa",
                           "radiation_pressure_kPa", "diffraction_pressure_kPa"};
  std::vector<std::vector<double>> values(5);
  for (int k = 0; k < 5; ++k) {
    const std::string dir = path(std::string("series_") + parts[k]);
    const RunResult r =
        runSeaway("render " + c + " --pvd " + dir + " --from 12 --to 12.5 --every 1 --pressure " +
                  parts[k] + " --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    for (const DataSet& d : readCollection(dir + "/pvd_case.pvd")) {
      if (d.group != "hull")
        continue;
      vtkNew<vtkXMLUnstructuredGridReader> reader;
      const std::string file = dir + "/" + d.file;
      reader->SetFileName(file.c_str());
      reader->Update();
      vtkDataArray* p = reader->GetOutput()->GetPointData()->GetArray(arrays[k]);
      ASSERT_NE(p, nullptr) << file << " " << arrays[k];
      for (vtkIdType i = 0; i < p->GetNumberOfTuples(); ++i)
        values[k].push_back(p->GetTuple1(i));
    }
  }
  ASSERT_FALSE(values[0].empty());
  double radLargest = 0.0, difLargest = 0.0;
  for (std::size_t i = 0; i < values[0].size(); ++i) {
    const double sum = values[1][i] + values[2][i] + values[3][i] + values[4][i];
    EXPECT_NEAR(sum, values[0][i], 1e-9 * (1.0 + std::abs(values[0][i])));
    radLargest = std::max(radLargest, std::abs(values[3][i]));
    difLargest = std::max(difLargest, std::abs(values[4][i]));
  }
  // rho g a = 7.5 kPa: the scattered and radiated waves' pressure is of that order.
  std::printf("largest radiation %.3f kPa, diffraction %.3f kPa\n", radLargest, difLargest);
  EXPECT_GT(radLargest, 0.1);
  EXPECT_LT(radLargest, 15.0);
  EXPECT_GT(difLargest, 0.5);
  EXPECT_LT(difLargest, 15.0);
  // No scattering to draw.
  const RunResult none = runSeaway("render " + c + " --pvd " + path("none") +
                                   " --pressure diffraction --set hydrodynamics.diffraction=false");
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_NE(none.output.find("hydrodynamics.diffraction"), std::string::npos) << none.output;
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
