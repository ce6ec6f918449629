#include "seaway/analysis/load_raos.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

#include "seaway/build/build.h"
#include "seaway/build/hull_modes.h"
#include "seaway/build/loads_section.h"
#include "seaway/error.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/rao.h"
#include "seaway/waves/dispersion.h"

namespace seaway::analysis {
namespace {

using Complex = std::complex<double>;

}  // namespace

CaseLoadRaos caseLoadRaos(const Case& c, const std::vector<double>& headingsIn,
                          std::optional<double> waveAmplitude) {
  const LoadsSpec& settings = build::loadsSpec(c);
  if (!settings.enabled)
    throw InputError("load RAOs need the case's `loads` section (stations and mass items)", c.path,
                     0, "loads");
  if (c.hydro.radiation.source != RadiationSource::kBem)
    throw InputError(
        "load RAOs need the panel method's pressures on the hull: hydrodynamics.radiation: bem",
        c.path, 0, "hydrodynamics.radiation");
  if (c.ship.speed != 0.0)
    throw InputError(
        "load RAOs are for zero speed (the panel method's pressures are the "
        "zero-speed ones): set ship.speed to 0",
        c.path, 0, "ship.speed");
  if (!c.hydro.addedMass.isZero() || !c.hydro.damping.isZero())
    throw InputError(
        "load RAOs cannot place a constant added mass or damping along the ship: "
        "leave hydrodynamics.added_mass and hydrodynamics.damping out",
        c.path, 0, "hydrodynamics");
  std::vector<double> headings = headingsIn;
  if (headings.empty())
    headings = {c.waves.type != waves::WaveType::kCalm ? c.waves.heading : kPi};
  const build::BuiltModel built = build::buildModel(c);
  const system::Model& model = *built.model;
  hydro::RaoSpec spec = caseRaoSpec(c, built);
  if (spec.deviceDofs > 0)
    throw InputError(
        "load RAOs do not take the passive devices' forces on the hull yet: "
        "leave the devices out",
        c.path, 0, "devices");
  spec.waveAmplitude =
      waveAmplitude.value_or(c.waves.type == waves::WaveType::kRegular ? c.waves.amplitude : 1.0);
  if (!(spec.waveAmplitude > 0.0) || !std::isfinite(spec.waveAmplitude))
    throw InputError("the wave amplitude must be positive", "", 0, "--wave-amplitude");
  const build::CaseMassDistribution dist = build::caseMassDistribution(c, model.hull);

  // The panel method on the case's wetted mesh with the panel potentials kept, at the exact
  // headings asked for.
  build::CaseBemProblem problem = build::caseBemProblem(c, built);
  problem.options.keepPanelPotentials = true;
  const auto start = std::chrono::steady_clock::now();
  hydro::BemResult bem;
  try {
    bem = hydro::solveBem(problem.wetted, problem.omegas, headings, problem.options);
  } catch (const InputError& e) {
    throw InputError(std::string("panel method: ") + e.what(), c.path, 0,
                     "hydrodynamics.radiation");
  }
  CaseLoadRaos out;
  out.solveSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.panels = static_cast<int>(problem.wetted.faceCount());
  const hydro::CoefficientDatabase db =
      hydro::makeDatabase(bem, Mat6::Zero(), model.rho, model.g, 1.0);
  out.motions.points = hydro::motionRaos(db, spec, headings);
  out.motions.source =
      built.coefficientsSource + "; loads from " + std::to_string(out.panels) + " wetted panels";
  out.motions.waveAmplitude = spec.waveAmplitude;
  for (const hydro::RaoPoint& p : out.motions.points)
    if (!p.converged)
      out.motions.unconverged++;
  const std::size_t nw = bem.frequencies.size();
  if (out.motions.points.size() != nw * headings.size())
    throw Error("load RAOs: a frequency of the panel method has no RAO point");

  // The cuts and the mass aft of each, in the panel method's axes.
  const Vec3 origin = problem.options.referencePoint;
  out.stations = settings.stations;
  out.neutralAxis = dist.neutralAxis;
  const hydro::SectionCuts cuts(problem.wetted, problem.bodyAxes, origin, out.stations,
                                dist.neutralAxis);
  std::vector<hydro::Moments> massAft(std::size_t(cuts.cuts()));
  for (std::size_t s = 0; s < massAft.size(); ++s) {
    const double x =
        s < out.stations.size() ? out.stations[s] : std::numeric_limits<double>::infinity();
    hydro::Moments m;
    for (const geometry::MassItem& item : dist.items)
      m += hydro::massAft(item, x);
    massAft[s] = m.rotated(problem.bodyAxes);
  }
  // The incident wave's pressure at the panel centroids, as the panel method takes it.
  const std::vector<Vec3> centroids = hydro::panelCentroids(problem.wetted);
  // The hull girder's modes driven by the loads, with loads.elastic.
  std::optional<build::ModalResponse> elastic;
  if (settings.elastic.enabled) {
    elastic.emplace(build::caseHullModes(c, built), out.stations);
    out.modeNames = elastic->modeNames();
  }
  const int nf = cuts.faces();
  const double rho = model.rho, g = model.g;
  Vec6 largest = Vec6::Zero(), residual = Vec6::Zero();
  for (std::size_t h = 0; h < headings.size(); ++h) {
    for (std::size_t i = 0; i < nw; ++i) {
      const hydro::BemFrequency& f = bem.frequencies[i];
      const hydro::RaoPoint& p = out.motions.points[h * nw + i];
      const double w = f.omega;
      hydro::LinearLoadInput in;
      in.omega = w;
      in.motion = p.motion;
      in.viscousRollDamping = p.rollDamping;
      in.rho = rho;
      in.g = g;
      in.facePressure = Eigen::VectorXcd::Zero(nf);
      const Complex iwr(0.0, -w * rho);
      for (int k = 0; k < nf; ++k) {
        Complex radiation = 0.0;
        for (int j = 0; j < 6; ++j)
          radiation += f.radiationPotential(k, j) * Complex(0.0, w) * p.motion[j];
        in.facePressure[k] = hydro::incidentPressure(centroids[std::size_t(k)], f.waveNumber, w,
                                                     rho, g, headings[h], problem.options.depth) +
                             iwr * (f.diffractionPotential(k, Eigen::Index(h)) + radiation);
      }
      const std::vector<Vec6c> loads = hydro::linearSectionLoads(cuts, massAft, in);
      LoadRaoPoint lp;
      lp.omega = w;
      lp.heading = headings[h];
      lp.stations.assign(loads.begin(), loads.end() - 1);
      lp.end = loads.back();
      if (elastic) {
        build::ModalResponse::Harmonic e = elastic->harmonic(w, lp.stations);
        lp.modes = std::move(e.modes);
        lp.myTotal = std::move(e.myTotal);
        lp.mzTotal = std::move(e.mzTotal);
      }
      for (const Vec6c& l : lp.stations)
        largest = largest.cwiseMax(l.cwiseAbs());
      residual = residual.cwiseMax(lp.end.cwiseAbs());
      out.points.push_back(std::move(lp));
    }
  }
  // A component that carries next to nothing (the horizontal loads of a symmetric ship in head
  // seas) is measured against a thousandth of the largest load of its kind, not its round-off.
  const double forces = largest.head<3>().maxCoeff(), moments = largest.tail<3>().maxCoeff();
  for (int d = 0; d < 6; ++d) {
    const double scale = std::max(largest[d], 1e-3 * (d < 3 ? forces : moments));
    out.closure[d] = scale > 0.0 ? residual[d] / scale : 0.0;
    if (c.simulation.freeDofs[std::size_t(d)])
      out.worstClosure = std::max(out.worstClosure, out.closure[d]);
  }
  out.radii = build::radiiOfGyration(dist.inertia, dist.mass);
  out.shipRadii = build::radiiOfGyration(model.body.inertiaCog, model.body.mass);
  return out;
}

std::string loadRaoCsv(const CaseLoadRaos& loads) {
  static const char* kNames[6] = {"axial_force_kN",       "horizontal_shear_kN",
                                  "vertical_shear_kN",    "torsion_kNm",
                                  "vertical_bending_kNm", "horizontal_bending_kNm"};
  std::string text = "omega_rad_s,heading_deg,x_m";
  for (const char* n : kNames)
    text += std::string(",") + n + "_per_m," + n + "_phase_deg";
  const bool elastic = !loads.modeNames.empty();
  if (elastic) {
    for (const char* n : {"vertical_bending_total_kNm", "horizontal_bending_total_kNm"})
      text += std::string(",") + n + "_per_m," + n + "_phase_deg";
    for (const std::string& n : loads.modeNames)
      text += "," + n + "_m_per_m," + n + "_phase_deg";
  }
  text += "\n";
  char buf[128];
  for (const LoadRaoPoint& p : loads.points) {
    for (std::size_t s = 0; s < p.stations.size(); ++s) {
      std::snprintf(buf, sizeof buf, "%.8g,%.6g,%.8g", p.omega, rad2deg(p.heading),
                    loads.stations[s]);
      text += buf;
      for (int d = 0; d < 6; ++d) {
        const Complex v = p.stations[s][d] / 1000.0;
        std::snprintf(buf, sizeof buf, ",%.8g,%.6g", std::abs(v), rad2deg(std::arg(v)));
        text += buf;
      }
      if (elastic) {
        std::vector<Complex> more = {p.myTotal[s] / 1000.0, p.mzTotal[s] / 1000.0};
        more.insert(more.end(), p.modes.begin(), p.modes.end());
        for (const Complex& v : more) {
          std::snprintf(buf, sizeof buf, ",%.8g,%.6g", std::abs(v), rad2deg(std::arg(v)));
          text += buf;
        }
      }
      text += "\n";
    }
  }
  return text;
}

}  // namespace seaway::analysis
