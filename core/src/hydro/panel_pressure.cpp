#include "seaway/hydro/panel_pressure.h"

#include <cmath>
#include <complex>
#include <string>

#include "seaway/error.h"
#include "seaway/hydro/green.h"
#include "seaway/hydro/radiation_forces.h"
#include "seaway/hydro/rao.h"
#include "seaway/waves/dispersion.h"
#include "seaway/waves/wave_field.h"

namespace seaway::hydro {

namespace {

// The panel method's panel of each face: its generalised area normal about ref (zero without
// area), centroid and area.
void panelGeometry(const geometry::Mesh& mesh, const Vec3& ref, Normals& normals,
                   std::vector<Vec3>* centroids, std::vector<double>* areas) {
  normals = Normals::Zero(6, Eigen::Index(mesh.faceCount()));
  Eigen::Index i = 0;
  for (const geometry::Face& f : mesh.faces()) {
    Vec3 v[4];
    for (int k = 0; k < f.size(); ++k)
      v[k] = mesh.vertices()[std::size_t(f.v[std::size_t(k)])];
    const Panel p = makePanel(v, f.size());
    if (p.area > 0.0) {
      normals.col(i).head<3>() = p.normal * p.area;
      normals.col(i).tail<3>() = (p.centroid - ref).cross(p.normal) * p.area;
    }
    if (centroids)
      centroids->push_back(p.centroid);
    if (areas)
      areas->push_back(p.area > 0.0 ? p.area : 0.0);
    ++i;
  }
}

}  // namespace

Normals panelNormals(const geometry::Mesh& mesh, const Vec3& ref) {
  Normals n;
  panelGeometry(mesh, ref, n, nullptr, nullptr);
  return n;
}

PanelPressureTable panelPressureTable(const geometry::Mesh& wetted, const BemResult& result,
                                      const BemOptions& options) {
  PanelPressureTable t;
  t.headings = result.headings;
  t.rho = options.rho;
  t.g = options.g;
  t.depth = options.depth;
  panelGeometry(wetted, options.referencePoint, t.normals, &t.centroids, &t.areas);
  const Eigen::Index nf = t.faces();
  for (const BemFrequency& f : result.frequencies) {
    if (f.radiationPotential.rows() != nf || f.diffractionPotential.rows() != nf)
      throw Error("panelPressureTable: the panel method kept no panel potentials on this mesh");
    const std::complex<double> iwr(0.0, -f.omega * options.rho);
    t.omegas.push_back(f.omega);
    t.radiation.push_back(iwr * f.radiationPotential);
    t.scattering.push_back(iwr * f.diffractionPotential);
  }
  return t;
}

namespace {

// Rows of w (samples at l dt, l = 0..n-1) at time t as ImpulseResponse::at takes the kernel:
// linear between samples, the last sample exactly at its time, zero beyond.
Eigen::RowVectorXd sampleAt(const Eigen::MatrixXd& w, double dt, double t) {
  const auto n = static_cast<std::size_t>(w.rows());
  const double x = t / dt;
  const auto j = static_cast<std::size_t>(x);
  if (j + 1 >= n) {
    if (j + 1 == n && x == double(j))
      return w.row(Eigen::Index(j));
    return Eigen::RowVectorXd::Zero(w.cols());
  }
  const double s = x - double(j);
  return (1.0 - s) * w.row(Eigen::Index(j)) + s * w.row(Eigen::Index(j + 1));
}

}  // namespace

RadiationPanelPressure::RadiationPanelPressure(const PanelPressureTable& table,
                                               const ImpulseResponse& whole, double dt)
    : m_dt(dt) {
  const std::size_t nw = table.omegas.size();
  if (nw < 3 || std::abs(table.omegas.front() - whole.omegaMin) > 1e-9 * whole.omegaMax ||
      std::abs(table.omegas.back() - whole.omegaMax) > 1e-9 * whole.omegaMax)
    throw InputError("the panel pressures and the radiation memory come from other frequencies");
  if (!(whole.addedMassInfinite - whole.addedMassInfiniteOgilvie).isZero(0.0))
    throw InputError(
        "the pressure per panel takes Ogilvie's A(inf), the radiation memory has another");
  if (!(dt > 0.0))
    throw InputError("the pressure per panel needs a positive time step");
  m_steps = static_cast<std::size_t>(std::ceil(whole.duration() / dt));
  const Eigen::Index nf = table.faces();
  const std::size_t ni = whole.kernel.size();
  std::vector<double> irfTimes(ni);
  for (std::size_t l = 0; l < ni; ++l)
    irfTimes[l] = double(l) * whole.dt;
  // Ogilvie's estimate per frequency, linear in the sampled kernel: its sine weights.
  std::vector<Eigen::VectorXd> sine(nw);
  for (std::size_t n = 0; n < nw; ++n)
    sine[n] = kernelSineWeights(ni, whole.dt, table.omegas[n]);
  m_ainf = Eigen::MatrixXd::Zero(nf, 6);
  m_damping = Eigen::MatrixXd::Zero(nf, 6 * Eigen::Index(nw));
  m_weight.resize(m_steps + 1);
  for (std::size_t m = 0; m <= m_steps; ++m)
    m_weight[m] = (m == 0 || m == m_steps) ? 0.5 * dt : dt;
  for (int j = 0; j < 6; ++j) {
    const double power = whole.tailPowers(j, j);
    for (int k = 0; k < 6; ++k)
      if (whole.tailPowers(k, j) != power)
        throw InputError(
            "the pressure per panel needs one tail power per mode (hydro::impulseResponse's)");
    // b_fj and a_fj at the frequencies, faces x frequencies.
    Eigen::MatrixXd a(nf, Eigen::Index(nw));
    auto b = m_damping.middleCols(j * Eigen::Index(nw), Eigen::Index(nw));
    for (std::size_t n = 0; n < nw; ++n) {
      b.col(Eigen::Index(n)) = table.radiation[n].col(j).real();
      a.col(Eigen::Index(n)) = table.radiation[n].col(j).imag() / table.omegas[n];
    }
    const Eigen::MatrixXd w = retardationWeights(table.omegas, irfTimes, power);
    // A_inf: the mean over the frequencies of a + (1 / omega) int k sin(omega t).
    Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(Eigen::Index(nw));
    for (std::size_t n = 0; n < nw; ++n)
      g += sine[n].transpose() * w / table.omegas[n];
    g /= double(nw);
    m_ainf.col(j) = a.rowwise().mean() + b * g.transpose();
    // The kernel's weights at the run's steps, as the memory samples the body's kernel, with
    // the trapezoidal weights of its convolution at an accepted step.
    Eigen::MatrixXd ws(Eigen::Index(m_steps + 1), Eigen::Index(nw));
    for (std::size_t m = 0; m <= m_steps; ++m)
      ws.row(Eigen::Index(m)) = m_weight[m] * sampleAt(w, whole.dt, 0.5 * dt * double(2 * m));
    m_steps6.push_back(std::move(ws));
  }
}

Eigen::Matrix<double, 1, 6> RadiationPanelPressure::kernel(Eigen::Index face, std::size_t m) const {
  Eigen::Matrix<double, 1, 6> k;
  const Eigen::Index nw = m_damping.cols() / 6;
  for (int j = 0; j < 6; ++j)
    k[j] =
        m_damping.row(face).segment(j * nw, nw).dot(m_steps6[std::size_t(j)].row(Eigen::Index(m))) /
        m_weight[m];
  return k;
}

Eigen::VectorXd RadiationPanelPressure::inertiaPressure(const Vec6& uDot) const {
  return m_ainf * uDot;
}

Eigen::VectorXd RadiationPanelPressure::memoryPressure(
    const RadiationMemoryForce& memory, const RadiationMemoryForce::History& history) const {
  if (memory.step() != m_dt || memory.historySteps() != m_steps)
    throw Error("RadiationPanelPressure: another memory than the one it was built for");
  if (m_steps == 0)
    return Eigen::VectorXd::Zero(m_ainf.rows());
  const Eigen::Index nw = m_damping.cols() / 6;
  Eigen::MatrixXd u(Eigen::Index(m_steps + 1), 6);
  for (std::size_t m = 0; m <= m_steps; ++m)
    u.row(Eigen::Index(m)) = history.at(m).transpose();
  Eigen::VectorXd c(6 * nw);
  for (int j = 0; j < 6; ++j)
    c.segment(j * nw, nw) = m_steps6[std::size_t(j)].transpose() * u.col(j);
  return m_damping * c;
}

Eigen::VectorXd RadiationPanelPressure::pressure(const RadiationMemoryForce& memory,
                                                 const RadiationMemoryForce::History& history,
                                                 const Vec6& uDot) const {
  return inertiaPressure(uDot) + memoryPressure(memory, history);
}

ScatteringPanelPressure::ScatteringPanelPressure(const PanelPressureTable& table,
                                                 const waves::WaveField& waves, double course,
                                                 std::vector<ScatteringGroup> groups)
    : m_groups(std::move(groups)) {
  const Eigen::Index nf = table.faces();
  if (m_groups.empty())
    m_groups.push_back({0.0, table.normals});
  for (const ScatteringGroup& gr : m_groups)
    if (gr.normals.cols() != nf)
      throw Error("ScatteringPanelPressure: a group's normals are not per face of the table");
  const double depth = waves.depth(), g = waves.options().gravity;
  std::vector<double> k(table.omegas.size());
  for (std::size_t i = 0; i < k.size(); ++i)
    k[i] = waves::waveNumber(table.omegas[i], depth, g);
  std::vector<const waves::WaveComponent*> comps;
  for (const waves::WaveComponent& wc : waves.components())
    if (!(wc.omega < table.omegas.front() || wc.omega > table.omegas.back()))
      comps.push_back(&wc);
  const auto nc = Eigen::Index(comps.size());
  m_omega.resize(nc);
  for (const ScatteringGroup& gr : m_groups) {
    std::vector<Eigen::Index> faces;
    for (Eigen::Index f = 0; f < nf; ++f)
      if (!gr.normals.col(f).isZero(0.0))
        faces.push_back(f);
    Eigen::MatrixXcd amp = Eigen::MatrixXcd::Zero(Eigen::Index(faces.size()), nc);
    for (Eigen::Index c = 0; c < nc; ++c) {
      const waves::WaveComponent& wc = *comps[std::size_t(c)];
      m_omega[c] = wc.omega;
      const double beta = wc.direction - course;
      const std::complex<double> a = wc.amplitude *
                                     std::complex<double>(std::cos(wc.phase), std::sin(wc.phase)) *
                                     std::polar(1.0, -wc.waveNumber * gr.x * std::cos(beta));
      for (const TableWeight& tw :
           excitationWeights(table.omegas, table.headings, wc.omega, beta)) {
        if (tw.weight == 0.0)
          continue;
        if (tw.mirrored)
          throw InputError(
              "the diffraction pressure per panel needs the panel method's headings all round "
              "(a wave component's heading is held only as its mirror image)");
        const std::complex<double> ref =
            std::polar(1.0, k[tw.omega] * gr.x * std::cos(table.headings[tw.heading]));
        const auto column = table.scattering[tw.omega].col(Eigen::Index(tw.heading));
        for (std::size_t i = 0; i < faces.size(); ++i)
          amp(Eigen::Index(i), c) += (a * tw.weight * ref) * column[faces[i]];
      }
    }
    m_faces.push_back(std::move(faces));
    m_amplitude.push_back(std::move(amp));
  }
  m_area = Eigen::VectorXd::Zero(nf);
  for (const ScatteringGroup& gr : m_groups)
    m_area += gr.normals.topRows<3>().colwise().norm().transpose();
}

std::vector<Eigen::VectorXd> ScatteringPanelPressure::groupPressure(double t) const {
  Eigen::VectorXcd e(m_omega.size());
  for (Eigen::Index c = 0; c < m_omega.size(); ++c)
    e[c] = std::complex<double>(std::cos(m_omega[c] * t), std::sin(m_omega[c] * t));
  std::vector<Eigen::VectorXd> out;
  for (std::size_t k = 0; k < m_groups.size(); ++k) {
    const Eigen::VectorXd held = (m_amplitude[k] * e).real();
    Eigen::VectorXd p = Eigen::VectorXd::Zero(m_area.size());
    for (std::size_t i = 0; i < m_faces[k].size(); ++i)
      p[m_faces[k][i]] = held[Eigen::Index(i)];
    out.push_back(std::move(p));
  }
  return out;
}

ScatteringPanelPressure::Evaluation ScatteringPanelPressure::at(double t) const {
  const std::vector<Eigen::VectorXd> gp = groupPressure(t);
  Evaluation out;
  out.pressure = Eigen::VectorXd::Zero(m_area.size());
  for (std::size_t k = 0; k < m_groups.size(); ++k)
    for (Eigen::Index f : m_faces[k]) {
      out.pressure[f] += m_groups[k].normals.col(f).head<3>().norm() * gp[k][f];
      out.force -= m_groups[k].normals.col(f) * gp[k][f];
    }
  for (Eigen::Index f = 0; f < out.pressure.size(); ++f)
    out.pressure[f] = m_area[f] > 0.0 ? out.pressure[f] / m_area[f] : 0.0;
  return out;
}

}  // namespace seaway::hydro
