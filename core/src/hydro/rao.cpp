#include "seaway/hydro/rao.h"

#include <algorithm>
#include <cmath>

#include "seaway/error.h"
#include "seaway/waves/dispersion.h"

namespace seaway::hydro {
namespace {

using cd = std::complex<double>;

// Index i and weight s with omega between omegas[i] and omegas[i + 1].
std::pair<std::size_t, double> bracket(const std::vector<double>& x, double v) {
  if (x.empty())
    throw InputError("coefficient database without frequencies");
  if (x.size() == 1 || v <= x.front())
    return {0, 0.0};
  if (v >= x.back())
    return {x.size() - 2, 1.0};
  const auto it = std::upper_bound(x.begin(), x.end(), v);
  const auto i = static_cast<std::size_t>(it - x.begin()) - 1;
  return {i, (v - x[i]) / (x[i + 1] - x[i])};
}

template <class T>
T lerp(const std::vector<T>& y, std::pair<std::size_t, double> b) {
  if (y.size() == 1)
    return y[0];
  return (1.0 - b.second) * y[b.first] + b.second * y[b.first + 1];
}

double wrap(double a) {
  a = std::fmod(a, 2.0 * kPi);
  return a < 0.0 ? a + 2.0 * kPi : a;
}

struct HeadingEntry {
  double heading;
  std::size_t index;
  bool mirrored;
};

std::vector<HeadingEntry> headingTable(const std::vector<double>& headings) {
  std::vector<HeadingEntry> t;
  for (std::size_t j = 0; j < headings.size(); ++j)
    t.push_back({wrap(headings[j]), j, false});
  auto present = [&](double h) {
    for (const auto& e : t) {
      const double d = std::abs(e.heading - h);
      if (std::min(d, 2.0 * kPi - d) < 1e-6)
        return true;
    }
    return false;
  };
  const std::size_t n = t.size();
  for (std::size_t j = 0; j < n; ++j) {
    const double h = wrap(-t[j].heading);
    if (!present(h))
      t.push_back({h, t[j].index, true});
  }
  std::sort(t.begin(), t.end(),
            [](const HeadingEntry& a, const HeadingEntry& b) { return a.heading < b.heading; });
  return t;
}

Vec6c mirror(const Vec6c& x) {
  Vec6c y = x;
  y[kSway] = -y[kSway];
  y[kRoll] = -y[kRoll];
  y[kYaw] = -y[kYaw];
  return y;
}

}  // namespace

Mat6 speedKinematics() {
  Mat6 e = Mat6::Zero();
  e(kHeave, kPitch) = 1.0;  // w = dz/dt + U theta
  e(kSway, kYaw) = -1.0;    // v = dy/dt - U psi
  return e;
}

void applySpeedCorrections(Mat6& A, Mat6& B, double w, double U) {
  if (U == 0.0)
    return;
  const Mat6 E = speedKinematics();
  const Mat6 A0 = A, B0 = B;
  const double w2 = w * w;
  A = A0 - U / w2 * (B0 * E - E.transpose() * B0) + U * U / w2 * E.transpose() * A0 * E;
  B = B0 + U * (A0 * E - E.transpose() * A0) + U * U / w2 * E.transpose() * B0 * E;
}

Vec6c scatteringAtSpeed(const Vec6c& xs, double w, double we, double U) {
  if (U == 0.0)
    return xs;
  const Vec6c speedTerm = -(U / std::complex<double>(0.0, w)) *
                          (speedKinematics().transpose().cast<std::complex<double>>() * xs);
  return (we / w) * xs + speedTerm;
}

namespace {

// The augmented system of ship and devices (spec.deviceDofs of them, none for the ship alone):
// the free ship DOF and every device DOF.
Eigen::VectorXcd solveAugmented(const Mat6& mass, const Mat6& A, const Mat6& B, const Mat6& C,
                                const Vec6c& X, double w, const RaoSpec& spec,
                                const Eigen::MatrixXd& deviceDamping) {
  const int n = 6 + spec.deviceDofs;
  std::vector<int> idx;
  for (int i = 0; i < n; ++i) {
    if (i >= 6 || spec.freeDofs[static_cast<std::size_t>(i)])
      idx.push_back(i);
  }
  const auto m = static_cast<Eigen::Index>(idx.size());
  Eigen::MatrixXcd S(m, m);
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(m);
  for (Eigen::Index r = 0; r < m; ++r) {
    const int i = idx[static_cast<std::size_t>(r)];
    if (i < 6)
      rhs[r] = X[i];
    for (Eigen::Index c = 0; c < m; ++c) {
      const int j = idx[static_cast<std::size_t>(c)];
      double mij = 0.0, bij = 0.0, cij = 0.0;
      if (i < 6 && j < 6) {
        mij = mass(i, j) + A(i, j);
        bij = B(i, j);
        cij = C(i, j);
      }
      if (spec.deviceDofs > 0) {
        mij += spec.deviceMass(i, j);
        bij += deviceDamping(i, j);
        cij += spec.deviceStiffness(i, j);
      }
      S(r, c) = cd(-w * w * mij + cij, w * bij);
    }
  }
  const Eigen::VectorXcd x = S.fullPivLu().solve(rhs);
  Eigen::VectorXcd out = Eigen::VectorXcd::Zero(n);
  for (Eigen::Index r = 0; r < m; ++r)
    out[idx[static_cast<std::size_t>(r)]] = x[r];
  return out;
}

// One RAO point: the ship (and its devices) with the roll damping and the devices' damping
// linearised at the response's amplitudes, iterated together by geometric means (the response
// goes as the inverse of the damping near resonance, where a plain fixed point oscillates).
void solvePoint(RaoPoint& p, const RaoSpec& spec, const Mat6& A, const Mat6& B0, const Vec6c& x) {
  const int nd = spec.deviceDofs;
  const double we = p.omegaE;
  auto solve = [&](double rollDamping, const Eigen::MatrixXd& dd) {
    Mat6 Bv = B0;
    Bv(kRoll, kRoll) += rollDamping;
    const Eigen::VectorXcd all = solveAugmented(spec.mass, A, Bv, spec.restoring, x, we, spec, dd);
    p.motion = all.head<6>();
    p.devices = all.tail(nd);
  };
  const bool rollIterates = spec.rollDamping && spec.freeDofs[kRoll];
  const bool devicesIterate = nd > 0 && static_cast<bool>(spec.deviceDampingAt);
  Eigen::VectorXd rates;
  if (!rollIterates || devicesIterate) {
    solve(0.0, spec.deviceDamping);
    if (!rollIterates && !devicesIterate)
      return;
    // The devices' rate amplitudes start from the response with their damping at rest.
    rates = (std::abs(we) * p.devices.cwiseAbs() * spec.waveAmplitude).eval();
  }
  double roll = deg2rad(1.0);
  p.converged = false;
  for (p.iterations = 1; p.iterations <= 200; ++p.iterations) {
    p.rollDamping = rollIterates ? spec.rollDamping(std::abs(we), roll) : 0.0;
    solve(p.rollDamping, devicesIterate ? spec.deviceDampingAt(rates) : spec.deviceDamping);
    double change = 0.0;
    if (rollIterates) {
      const double next = std::max(std::abs(p.motion[kRoll]) * spec.waveAmplitude, 1e-9);
      change = std::abs(next - roll) / roll;
      roll = std::sqrt(roll * next);
    }
    if (devicesIterate) {
      for (int j = 0; j < nd; ++j) {
        const double next = std::max(std::abs(we * p.devices[j]) * spec.waveAmplitude, 1e-12);
        const double old = std::max(rates[j], 1e-12);
        change = std::max(change, std::abs(next - old) / old);
        rates[j] = std::sqrt(old * next);
      }
    }
    if (change < 1e-6) {
      p.converged = true;
      break;
    }
  }
}

}  // namespace

Vec6c solveMotions(const Mat6& mass, const Mat6& A, const Mat6& B, const Mat6& C, const Vec6c& X,
                   double w, const std::array<bool, 6>& freeDofs) {
  RaoSpec ship;
  ship.freeDofs = freeDofs;
  return solveAugmented(mass, A, B, C, X, w, ship, Eigen::MatrixXd()).head<6>();
}

Mat6 interpolateAddedMass(const CoefficientDatabase& db, double omega) {
  return lerp(db.addedMass, bracket(db.omegas, omega));
}

Mat6 interpolateDamping(const CoefficientDatabase& db, double omega) {
  return lerp(db.damping, bracket(db.omegas, omega));
}

Vec6c interpolateExcitation(const CoefficientDatabase& db, double omega, double heading,
                            bool scatteringOnly) {
  const auto& table = scatteringOnly ? db.scattering : db.excitation;
  if (table.size() != db.omegas.size() || db.headings.empty())
    throw InputError(scatteringOnly ? "the coefficient database has no scattering forces"
                                    : "the coefficient database has no excitation forces");
  Vec6c x = Vec6c::Zero();
  for (const TableWeight& w : excitationWeights(db.omegas, db.headings, omega, heading)) {
    if (w.weight == 0.0)
      continue;
    const Vec6c& v = table[w.omega].at(w.heading);
    x += w.weight * (w.mirrored ? mirror(v) : v);
  }
  return x;
}

std::vector<TableWeight> excitationWeights(const std::vector<double>& omegas,
                                           const std::vector<double>& headings, double omega,
                                           double heading) {
  if (headings.empty())
    throw InputError("the coefficient database has no headings");
  const auto b = bracket(omegas, omega);
  const std::vector<HeadingEntry> t = headingTable(headings);
  const double h = wrap(heading);
  std::size_t hi = 0;
  while (hi < t.size() && t[hi].heading < h)
    ++hi;
  const HeadingEntry& e1 = t[hi % t.size()];
  const HeadingEntry& e0 = t[(hi + t.size() - 1) % t.size()];
  double gap = e1.heading - e0.heading;
  if (gap <= 0.0)
    gap += 2.0 * kPi;
  double s = 0.0;
  if (t.size() > 1) {
    double d = h - e0.heading;
    if (d < 0.0)
      d += 2.0 * kPi;
    s = gap > 0.0 ? d / gap : 0.0;
    if (gap > deg2rad(45.0) + 1e-9 && s > 1e-9 && s < 1.0 - 1e-9) {
      throw InputError("the coefficient database has no headings within 45 deg around " +
                       std::to_string(rad2deg(heading)) + " deg");
    }
  }
  std::vector<TableWeight> out;
  const bool one = omegas.size() == 1;
  for (const auto& [e, we] : {std::pair{e0, 1.0 - s}, std::pair{e1, s}}) {
    out.push_back({b.first, e.index, e.mirrored, we * (one ? 1.0 : 1.0 - b.second)});
    if (!one)
      out.push_back({b.first + 1, e.index, e.mirrored, we * b.second});
  }
  return out;
}

Vec6c excitationAtSpeed(const CoefficientDatabase& db, double omega, double heading, double omegaE,
                        double speed) {
  Vec6c x = interpolateExcitation(db, omega, heading);
  if (speed != 0.0 && !db.scattering.empty()) {
    const Vec6c xs = interpolateExcitation(db, omega, heading, true);
    x += scatteringAtSpeed(xs, omega, omegaE, speed) - xs;
  }
  return x;
}

std::vector<RaoPoint> motionRaos(const CoefficientDatabase& db, const RaoSpec& spec,
                                 const std::vector<double>& headings) {
  std::vector<RaoPoint> out;
  const std::vector<double>& omegas = spec.frequencies.empty() ? db.omegas : spec.frequencies;
  for (double beta : headings) {
    for (double w : omegas) {
      const double k = waves::waveNumber(w, spec.depth, db.g);
      const double we = waves::encounterFrequency(w, k, spec.speed, beta);
      if (we < db.omegas.front() - 1e-12 || we > db.omegas.back() + 1e-12)
        continue;
      Mat6 A = interpolateAddedMass(db, we);
      Mat6 B = interpolateDamping(db, we);
      applySpeedCorrections(A, B, we, spec.speed);
      RaoPoint p;
      p.omega = w;
      p.omegaE = we;
      p.heading = beta;
      const Vec6c x = excitationAtSpeed(db, w, beta, we, spec.speed);
      solvePoint(p, spec, A, B + spec.extraDamping, x);
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace seaway::hydro
