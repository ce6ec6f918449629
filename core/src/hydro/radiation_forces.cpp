#include "seaway/hydro/radiation_forces.h"

#include <algorithm>
#include <cmath>

#include "seaway/error.h"
#include "seaway/hydro/rao.h"
#include "seaway/system/model.h"
#include "seaway/waves/dispersion.h"
#include "seaway/waves/wave_field.h"

namespace seaway::hydro {

RadiationMemoryForce::RadiationMemoryForce(const ImpulseResponse& irf, double dt, double speed)
    : m_Ainf(irf.addedMassInfinite), m_dt(dt), m_speed(speed) {
  if (!(dt > 0.0))
    throw InputError("the radiation memory needs a positive time step");
  m_steps = static_cast<std::size_t>(std::ceil(irf.duration() / dt));
  m_kHalf.resize(2 * m_steps + 3);
  std::vector<double> times(m_kHalf.size());
  for (std::size_t j = 0; j < m_kHalf.size(); ++j) {
    times[j] = 0.5 * dt * double(j);
    m_kHalf[j] = irf.at(times[j]);
  }
  if (m_speed != 0.0) {
    // The speed terms need the heave and sway rows of L(tau) = -int_tau^Tc K.
    const std::vector<Mat6> tail = kernelTailIntegrals(irf, times);
    m_lHalf.resize(tail.size());
    for (std::size_t j = 0; j < tail.size(); ++j) {
      m_lHalf[j].row(0) = -tail[j].row(kHeave);
      m_lHalf[j].row(1) = -tail[j].row(kSway);
    }
  }
  m_ringSize = m_steps + 2;
}

std::unique_ptr<system::ModelData> RadiationMemoryForce::makeData() const {
  auto h = std::make_unique<History>();
  h->ring.assign(m_ringSize, Vec6::Zero());
  return h;
}

namespace {

// int_0^Tc k(tau) nu(t - tau) dtau on the step grid (trapezoidal; the stretch from the newest
// stored sample to t is the first piece), k given at half steps.
template <class Kernel>
auto convolution(const std::vector<Kernel>& kHalf, std::size_t steps, double dt, double c,
                 const Vec6& nu, const auto& hist) {
  using Result = Eigen::Matrix<double, Kernel::RowsAtCompileTime, 1>;
  Result sum = Result::Zero();
  const double h2 = 2.0 * c;
  const auto i0 = static_cast<std::size_t>(std::floor(h2));
  const double frac = h2 - double(i0);
  // k at tau = c dt + j dt, interpolated on the half-step grid.
  auto kAt = [&](std::size_t j) -> Kernel {
    const std::size_t a = i0 + 2 * j;
    if (a + 1 >= kHalf.size())
      return Kernel::Zero();
    if (frac == 0.0)
      return kHalf[a];
    return (1.0 - frac) * kHalf[a] + frac * kHalf[a + 1];
  };
  if (c > 0.0)
    sum += 0.5 * c * dt * (kHalf[0] * nu + kAt(0) * hist(0));
  Kernel kPrev = kAt(0);
  for (std::size_t j = 0; j + 1 <= steps; ++j) {
    const Kernel kNext = kAt(j + 1);
    sum += 0.5 * dt * (kPrev * hist(j) + kNext * hist(j + 1));
    kPrev = kNext;
  }
  return sum;
}

}  // namespace

Vec6 RadiationMemoryForce::History::at(std::size_t j) const {
  if (j >= count)
    return Vec6::Zero();
  return ring[(head + ring.size() - j) % ring.size()];
}

Vec6 RadiationMemoryForce::memoryForce(const History& h, double t, const Vec6& nu) const {
  if (m_steps == 0)
    return Vec6::Zero();
  // Stage offset from the newest stored sample, in steps (RK4: 0, 1/2, 1).
  const double c = std::clamp((t - h.tLast) / m_dt, 0.0, 1.0);
  auto hist = [&](std::size_t j) -> const Vec6& {
    static const Vec6 zero = Vec6::Zero();
    if (j >= h.count)
      return zero;
    return h.ring[(h.head + h.ring.size() - j) % h.ring.size()];
  };
  Vec6 f = -convolution(m_kHalf, m_steps, m_dt, c, nu, hist);
  if (m_speed != 0.0) {
    // Forward speed: U E^T [A_inf nu + int L nu], E^T taking heave to pitch and -sway to yaw.
    const Eigen::Vector2d rows = convolution(m_lHalf, m_steps, m_dt, c, nu, hist);
    f[kPitch] += m_speed * (m_Ainf.row(kHeave).dot(nu) + rows[0]);
    f[kYaw] -= m_speed * (m_Ainf.row(kSway).dot(nu) + rows[1]);
  }
  return f;
}

void RadiationMemoryForce::evaluate(const system::StageContext& ctx,
                                    system::StageOutput& out) const {
  // In the radiation frame (system::radiationFrame): the memory acts on the perturbation
  // velocities there, A_inf on their rate.
  const system::RadiationFrame rf = system::radiationFrame(ctx.ship);
  out.M.topLeftCorner<6, 6>() += rf.Q.transpose() * m_Ainf * rf.Q;
  out.f.head<6>() += rf.Q.transpose() * (memoryForce(ctx.dataAs<History>(), ctx.ship.t,
                                                     rf.Q * ctx.ship.nuPerturbation()) -
                                         m_Ainf * rf.qDotNu);
}

void RadiationMemoryForce::afterStep(const system::StageContext& ctx, double /*dt*/) const {
  History& h = ctx.dataAs<History>();
  h.head = (h.head + 1) % h.ring.size();
  h.ring[h.head] = system::radiationFrame(ctx.ship).Q * ctx.ship.nuPerturbation();
  h.count = std::min(h.count + 1, h.ring.size());
  h.tLast = ctx.ship.t;
}

void RadiationMemoryForce::History::save(std::vector<double>& out) const {
  // The velocity history ring, where it stands and how full it is, and the last time.
  out.push_back(static_cast<double>(ring.size()));
  out.push_back(static_cast<double>(head));
  out.push_back(static_cast<double>(count));
  out.push_back(tLast);
  for (const Vec6& v : ring)
    out.insert(out.end(), v.data(), v.data() + 6);
}

void RadiationMemoryForce::History::load(system::RunStateReader& in) {
  if (static_cast<std::size_t>(in.next()) != ring.size())
    throw InputError("the checkpoint's radiation memory has another length (another case?)");
  head = static_cast<std::size_t>(in.next());
  count = static_cast<std::size_t>(in.next());
  tLast = in.next();
  for (Vec6& v : ring)
    in.next(v.data(), 6);
}

std::vector<std::string> RadiationMemoryForce::outputNames() const {
  return {"memory_heave_n", "memory_roll_nm", "memory_pitch_nm"};
}

void RadiationMemoryForce::outputs(const system::StageContext& ctx,
                                   std::vector<double>& values) const {
  const Vec6 f = memoryForce(ctx.dataAs<History>(), ctx.ship.t, ctx.ship.nuPerturbation());
  values.push_back(f[kHeave]);
  values.push_back(f[kRoll]);
  values.push_back(f[kPitch]);
}

LinearScatteringForce::LinearScatteringForce(const CoefficientDatabase& db,
                                             const waves::WaveField& waves, double speed,
                                             double course) {
  for (const waves::WaveComponent& wc : waves.components()) {
    if (wc.omega < db.omegas.front() || wc.omega > db.omegas.back())
      continue;  // outside the solved band: scattering neglected there
    const double beta = wc.direction - course;
    HarmonicComponent c;
    c.omegaE = waves::encounterFrequency(wc.omega, wc.waveNumber, speed, beta);
    c.x = wc.amplitude * std::complex<double>(std::cos(wc.phase), std::sin(wc.phase)) *
          scatteringAtSpeed(interpolateExcitation(db, wc.omega, beta, true), wc.omega, c.omegaE,
                            speed);
    m_components.push_back(c);
  }
}

LinearScatteringForce::LinearScatteringForce(const std::vector<ScatteringPiece>& pieces,
                                             const waves::WaveField& waves, double course) {
  const double depth = waves.depth(), g = waves.options().gravity;
  // Each piece's table with the incident wave's phase at its x taken out.
  std::vector<CoefficientDatabase> referenced;
  for (const ScatteringPiece& p : pieces) {
    if (!p.db || p.db->scattering.size() != p.db->omegas.size())
      throw InputError("the coefficient database has no scattering forces");
    CoefficientDatabase r;
    r.omegas = p.db->omegas;
    r.headings = p.db->headings;
    r.scattering = p.db->scattering;
    for (std::size_t i = 0; i < r.omegas.size(); ++i) {
      const double k = waves::waveNumber(r.omegas[i], depth, g);
      for (std::size_t h = 0; h < r.headings.size(); ++h)
        r.scattering[i][h] *= std::polar(1.0, k * p.x * std::cos(r.headings[h]));
    }
    referenced.push_back(std::move(r));
  }
  for (const waves::WaveComponent& wc : waves.components()) {
    if (pieces.empty() || wc.omega < pieces.front().db->omegas.front() ||
        wc.omega > pieces.front().db->omegas.back())
      continue;  // outside the solved band: scattering neglected there
    const double beta = wc.direction - course;
    HarmonicComponent c;
    c.omegaE = wc.omega;
    Vec6c x = Vec6c::Zero();
    for (std::size_t k = 0; k < pieces.size(); ++k)
      x += interpolateExcitation(referenced[k], wc.omega, beta, true) *
           std::polar(1.0, -wc.waveNumber * pieces[k].x * std::cos(beta));
    c.x = wc.amplitude * std::complex<double>(std::cos(wc.phase), std::sin(wc.phase)) * x;
    m_components.push_back(c);
  }
}

Vec6 LinearScatteringForce::force(double t) const {
  return harmonicSum(m_components, t);
}

void LinearScatteringForce::evaluate(const system::StageContext& ctx,
                                     system::StageOutput& out) const {
  system::addPoseForce(ctx.ship, ctx.ship.model->rampFactor(ctx.ship.t) * force(ctx.ship.t), out.f);
}

}  // namespace seaway::hydro
