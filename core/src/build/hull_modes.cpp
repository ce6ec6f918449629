#include "seaway/build/hull_modes.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "seaway/build/hull_girder_loads.h"
#include "seaway/error.h"
#include "seaway/hydro/bem.h"
#include "seaway/json.h"
#include "seaway/system/run_state.h"

namespace seaway::build {
namespace {

// The restoring of the vertical modes' deflection, -rho g int w_k w_l n_z dS over the wetted
// hull (panel axes; body x from r = R^T (p - ref)).
Eigen::MatrixXd waterplaneRestoring(const geometry::Mesh& wetted, const geometry::BeamModes& m,
                                    const Mat3& R, const Vec3& ref, double rhoG) {
  const int n = m.modes();
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd w(n);
  for (std::size_t f = 0; f < wetted.faceCount(); ++f) {
    const double a = wetted.faceArea(f);
    if (!(a > 0.0))
      continue;
    const Vec3 r = R.transpose() * (wetted.faceCentroid(f) - ref);
    for (int k = 0; k < n; ++k)
      w[k] = geometry::modeAt(m, k, r.x()).w;
    C -= rhoG * wetted.faceNormal(f).z() * a * (w * w.transpose());
  }
  return C;
}

}  // namespace

HullModes caseHullModes(const Case& c, const BuiltModel& built) {
  const LoadsSpec& loads = loadsSpec(c);
  const ElasticSpec& e = loads.elastic;
  if (!loads.enabled || !e.enabled)
    throw InputError("the case has no `loads: elastic:` section (the hull girder's stiffness)",
                     c.path, loads.line, "loads.elastic");
  const geometry::Mesh& hull = built.model->hull;
  const CaseMassDistribution dist = caseMassDistribution(c, hull);
  // The beam carries the mass distribution: it spans the items (the hull beyond them, a
  // stern or bow overhang, moves with the beam's end).
  double xAft = std::numeric_limits<double>::infinity(), xFore = -xAft;
  for (const geometry::MassItem& it : dist.items) {
    xAft = std::min(xAft, it.xAft);
    xFore = std::max(xFore, it.xFore);
  }
  std::vector<geometry::BeamStiffness> table;
  for (const ElasticSpec::Row& r : e.stiffness)
    table.push_back({r.x, r.eiVertical, r.gaVertical, r.eiHorizontal, r.gaHorizontal});
  HullModes out;
  out.damping = e.damping;
  out.elastic = e.modes;
  out.neutralAxis = dist.neutralAxis;
  const int basisElastic = std::min(e.modes + 3, e.elements / 2 - 2);
  for (int p = 0; p < 2; ++p) {
    const auto plane = p == 0 ? geometry::BeamPlane::kVertical : geometry::BeamPlane::kHorizontal;
    try {
      out.beam[p] =
          geometry::hullBeam(dist.items, table, plane, xAft, xFore, e.elements, e.rotaryRadius);
      out.dry[p] = geometry::freeFreeModes(out.beam[p], basisElastic);
    } catch (const InputError&) {
      throw;
    } catch (const Error& err) {
      throw InputError(err.what(), c.path, e.line, "loads.elastic");
    }
  }
  if (e.wet) {
    const CaseBemProblem problem = caseBemProblem(c, built);
    hydro::BemSolver solver(problem.wetted, problem.options);
    out.panels = solver.panels();
    const Mat3& R = problem.bodyAxes;
    const Vec3 ref = problem.options.referencePoint;
    const double zna = dist.neutralAxis;
    for (int p = 0; p < 2; ++p) {
      const geometry::BeamModes& basis = out.dry[p];
      auto displacement = [&](int k, const Vec3& x) {
        const Vec3 r = R.transpose() * (x - ref);
        const geometry::BeamModeAt a = geometry::modeAt(basis, k, r.x());
        const Vec3 u =
            p == 0 ? Vec3(-(r.z() - zna) * a.theta, 0.0, a.w) : Vec3(-r.y() * a.theta, a.w, 0.0);
        return Vec3(R * u);
      };
      const Eigen::MatrixXd A =
          solver.generalisedAddedMassInfinite(displacement, basis.modes(), p == 0);
      const Eigen::MatrixXd C = p == 0
                                    ? waterplaneRestoring(problem.wetted, basis, R, ref,
                                                          problem.options.rho * problem.options.g)
                                    : Eigen::MatrixXd::Zero(basis.modes(), basis.modes());
      out.wet[p] = geometry::ritzModes(out.beam[p], basis, A, C);
      out.addedMass[p] = A;
      out.restoring[p] = C;
    }
    out.wetModes = true;
  }
  // Keep the rigid modes and the elastic ones asked for.
  auto trim = [&](geometry::BeamModes& m) {
    const int n = 2 + e.modes;
    if (m.modes() <= n)
      return;
    m.omega.conservativeResize(n);
    m.shape.conservativeResize(Eigen::NoChange, n);
    m.mass.conservativeResize(n);
    m.stiffness.conservativeResize(n);
    m.kappa.conservativeResize(Eigen::NoChange, n);
    m.gamma.conservativeResize(Eigen::NoChange, n);
  };
  for (int p = 0; p < 2; ++p) {
    trim(out.dry[p]);
    if (out.wetModes)
      trim(out.wet[p]);
  }
  return out;
}

}  // namespace seaway::build

namespace seaway::build {

HullModes caseHullModes(const Case& c) {
  Case ship = c;
  LoadsSpec loads = loadsSpec(c);
  loads.timeSeries = false;
  setLoadsSpec(ship, loads);
  const BuiltModel built = buildModel(ship);
  return caseHullModes(ship, built);
}

namespace {

const char* planeName(int p) {
  return p == 0 ? "vertical" : "horizontal";
}

}  // namespace

std::string hullModesCsv(const HullModes& hm) {
  std::ostringstream o;
  o << std::setprecision(10) << "x_m";
  for (int p = 0; p < 2; ++p)
    for (int k = 0; k < hm.elastic; ++k)
      o << ',' << planeName(p) << '_' << k + 2 << "node_w_m," << planeName(p) << '_' << k + 2
        << "node_M_kNm";
  o << '\n';
  const geometry::BeamModes& v = hm.modes(0);
  for (std::size_t i = 0; i < v.x.size(); ++i) {
    const double x = v.x[i];
    o << x;
    for (int p = 0; p < 2; ++p) {
      const geometry::BeamModes& m = hm.modes(p);
      const geometry::BeamModel& b = hm.beam[p];
      // EI at the node: the element's aft of it (the first element's at the aft end).
      const int e = std::min<int>(static_cast<int>(i), b.elements() - 1);
      for (int k = 2; k < 2 + hm.elastic; ++k) {
        const geometry::BeamModeAt a = geometry::modeAt(m, k, x);
        o << ',' << a.w << ',' << b.ei[e] * a.kappa / 1e3;
      }
    }
    o << '\n';
  }
  return o.str();
}

std::string hullModesJson(const HullModes& hm) {
  const double twoPi = 2.0 * std::numbers::pi;
  const geometry::BeamModel& vb = hm.beam[0];
  double mass = 0.0;
  for (double m : vb.mass)
    mass += m;
  std::ostringstream o;
  o << "{\"beam\": {\"x_aft_m\": " << jsonNumber(vb.nodes.front())
    << ", \"x_fore_m\": " << jsonNumber(vb.nodes.back()) << ", \"elements\": " << vb.elements()
    << ", \"mass_t\": " << jsonNumber(mass / 1e3)
    << "}, \"wet\": " << (hm.wetModes ? "true" : "false") << ", \"panels\": " << hm.panels
    << ", \"modes\": [";
  bool first = true;
  for (int p = 0; p < 2; ++p)
    for (int k = 2; k < 2 + hm.elastic; ++k) {
      o << (first ? "" : ", ") << "{\"plane\": \"" << planeName(p) << "\", \"nodes\": " << k
        << ", \"dry_hz\": " << jsonNumber(hm.dry[p].omega[k] / twoPi)
        << ", \"dry_mass_t\": " << jsonNumber(hm.dry[p].mass[k] / 1e3);
      if (hm.wetModes)
        o << ", \"wet_hz\": " << jsonNumber(hm.wet[p].omega[k] / twoPi)
          << ", \"wet_mass_t\": " << jsonNumber(hm.wet[p].mass[k] / 1e3);
      o << "}";
      first = false;
    }
  o << "]}\n";
  return o.str();
}

void stepOscillator(double omega, double zeta, double h, double f0, double f1, double& x,
                    double& xDot) {
  // f = a + b tau; particular solution c0 + c1 tau, the rest a damped oscillation.
  const double a = f0, b = (f1 - f0) / h, w2 = omega * omega;
  const double c1 = b / w2, c0 = (a - 2.0 * zeta * omega * c1) / w2;
  const double wd = omega * std::sqrt(1.0 - zeta * zeta), s = zeta * omega;
  const double A = x - c0, B = (xDot - c1 + s * A) / wd;
  const double e = std::exp(-s * h), co = std::cos(wd * h), si = std::sin(wd * h);
  x = e * (A * co + B * si) + c0 + c1 * h;
  xDot = e * ((-s * A + wd * B) * co + (-s * B - wd * A) * si) + c1;
}

ModalResponse::ModalResponse(HullModes modes, std::vector<double> stations)
    : m_hull(std::move(modes)), m_stations(std::move(stations)) {
  m_order.resize(m_stations.size());
  for (std::size_t i = 0; i < m_order.size(); ++i)
    m_order[i] = static_cast<int>(i);
  std::sort(m_order.begin(), m_order.end(),
            [&](int a, int b) { return m_stations[a] < m_stations[b]; });
  const geometry::BeamModel& b0 = m_hull.beam[0];
  m_quadX.push_back(b0.nodes.front());
  for (int i : m_order)
    m_quadX.push_back(std::clamp(m_stations[i], b0.nodes.front(), b0.nodes.back()));
  m_quadX.push_back(b0.nodes.back());
  for (int p = 0; p < 2; ++p) {
    const geometry::BeamModes& bm = m_hull.modes(p);
    const geometry::BeamModel& beam = m_hull.beam[p];
    for (int k = 2; k < bm.modes(); ++k) {
      Mode md;
      md.plane = p;
      md.index = k;
      md.omega = bm.omega[k];
      md.mass = bm.mass[k];
      md.stiffness = bm.stiffness[k];
      for (double x : m_quadX) {
        const geometry::BeamModeAt a = geometry::modeAt(bm, k, x);
        md.kappaAt.push_back(a.kappa);
        md.gammaAt.push_back(a.gamma);
      }
      for (double x : m_stations) {
        const auto it = std::upper_bound(beam.nodes.begin(), beam.nodes.end(), x);
        const int e =
            std::clamp(static_cast<int>(it - beam.nodes.begin()) - 1, 0, beam.elements() - 1);
        md.momentAt.push_back(beam.ei[e] * geometry::modeAt(bm, k, x).kappa);
      }
      m_modes.push_back(std::move(md));
    }
  }
}

std::vector<std::string> ModalResponse::columns() const {
  std::vector<std::string> out;
  for (const std::string& at : modeNames()) {
    out.push_back(at + "_m");
    out.push_back(at + "_static_m");
  }
  for (double x : m_stations) {
    out.push_back(stationColumns(x) + "My_total_kNm");
    out.push_back(stationColumns(x) + "Mz_total_kNm");
  }
  return out;
}

double ModalResponse::shortestPeriod() const {
  double w = 0.0;
  for (const Mode& m : m_modes)
    w = std::max(w, m.omega);
  return w > 0.0 ? 2.0 * std::numbers::pi / w : std::numeric_limits<double>::infinity();
}

namespace {

// The work of the section loads (M, Q) in a mode's strains: trapezoidal over the beam's ends
// (no load) and the stations by x. Vertical: (M_y, Q_z); horizontal: (M_z, Q_y).
template <class V>
auto sectionWork(int plane, const std::vector<double>& quadX, const std::vector<int>& order,
                 const std::vector<double>& kappa, const std::vector<double>& gamma,
                 const std::vector<V>& loads) {
  using T = typename V::Scalar;
  const int iM = plane == 0 ? kPitch : kYaw, iQ = plane == 0 ? kHeave : kSway;
  const std::size_t n = quadX.size();
  std::vector<T> f(n, T(0.0));
  for (std::size_t j = 0; j < order.size(); ++j) {
    const V& l = loads[static_cast<std::size_t>(order[j])];
    f[j + 1] = l[iM] * kappa[j + 1] + l[iQ] * gamma[j + 1];
  }
  T F(0.0);
  for (std::size_t j = 0; j + 1 < n; ++j)
    F += 0.5 * (f[j] + f[j + 1]) * (quadX[j + 1] - quadX[j]);
  return F;
}

}  // namespace

std::vector<std::string> ModalResponse::modeNames() const {
  std::vector<std::string> out;
  for (const Mode& m : m_modes)
    out.push_back(std::string("elastic_") + (m.plane == 0 ? "vertical_" : "horizontal_") +
                  std::to_string(m.index) + "node");
  return out;
}

ModalResponse::Harmonic ModalResponse::harmonic(
    double omega, const std::vector<Eigen::Matrix<std::complex<double>, 6, 1>>& loads) const {
  using C = std::complex<double>;
  Harmonic h;
  std::vector<C> dynamic;
  for (const Mode& m : m_modes) {
    const C F = sectionWork(m.plane, m_quadX, m_order, m.kappaAt, m.gammaAt, loads);
    const C z(m.stiffness - omega * omega * m.mass,
              2.0 * m_hull.damping * m.omega * omega * m.mass);
    h.modes.push_back(F / z);
    dynamic.push_back(F / z - F / m.stiffness);
  }
  for (std::size_t s = 0; s < m_stations.size(); ++s) {
    C my = loads[s][kPitch], mz = loads[s][kYaw];
    for (std::size_t k = 0; k < m_modes.size(); ++k)
      (m_modes[k].plane == 0 ? my : mz) += dynamic[k] * m_modes[k].momentAt[s];
    h.myTotal.push_back(my);
    h.mzTotal.push_back(mz);
  }
  return h;
}

ModalResponse::State ModalResponse::start() const {
  State st;
  st.q.assign(m_modes.size(), 0.0);
  st.qDot = st.q;
  st.force = st.q;
  return st;
}

void ModalResponse::advance(State& st, double t, const std::vector<Vec6>& loads,
                            std::vector<double>& values) const {
  for (std::size_t k = 0; k < m_modes.size(); ++k) {
    const Mode& m = m_modes[k];
    const double F = sectionWork(m.plane, m_quadX, m_order, m.kappaAt, m.gammaAt, loads);
    if (!st.started) {
      st.q[k] = F / m.stiffness;
      st.qDot[k] = 0.0;
    } else if (t > st.t) {
      stepOscillator(m.omega, m_hull.damping, t - st.t, st.force[k] / m.mass, F / m.mass, st.q[k],
                     st.qDot[k]);
    }
    if (!st.started || t > st.t)
      st.force[k] = F;
  }
  if (!st.started || t > st.t)
    st.t = t;
  st.started = true;
  for (std::size_t k = 0; k < m_modes.size(); ++k) {
    values.push_back(st.q[k]);
    values.push_back(st.force[k] / m_modes[k].stiffness);
  }
  for (std::size_t s = 0; s < m_stations.size(); ++s) {
    double my = loads[s][kPitch], mz = loads[s][kYaw];
    for (std::size_t k = 0; k < m_modes.size(); ++k) {
      const Mode& m = m_modes[k];
      const double dynamic = (st.q[k] - st.force[k] / m.stiffness) * m.momentAt[s];
      (m.plane == 0 ? my : mz) += dynamic;
    }
    values.push_back(my / 1e3);
    values.push_back(mz / 1e3);
  }
}

void ModalResponse::State::save(std::vector<double>& out) const {
  out.push_back(started ? 1.0 : 0.0);
  out.push_back(t);
  for (std::size_t k = 0; k < q.size(); ++k) {
    out.push_back(q[k]);
    out.push_back(qDot[k]);
    out.push_back(force[k]);
  }
}

void ModalResponse::State::load(system::RunStateReader& in) {
  started = in.next() != 0.0;
  t = in.next();
  for (std::size_t k = 0; k < q.size(); ++k) {
    q[k] = in.next();
    qDot[k] = in.next();
    force[k] = in.next();
  }
}

}  // namespace seaway::build
