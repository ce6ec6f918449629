#include "seaway/geometry/hull_beam.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include <Eigen/Eigenvalues>

#include "seaway/error.h"

namespace seaway::geometry {
namespace {

// The table's stiffness at x (linear between rows, constant beyond them).
BeamStiffness stiffnessAt(const std::vector<BeamStiffness>& t, double x) {
  if (t.size() == 1 || x <= t.front().x)
    return t.front();
  if (x >= t.back().x)
    return t.back();
  const auto hi = std::upper_bound(t.begin(), t.end(), x,
                                   [](double v, const BeamStiffness& r) { return v < r.x; });
  const BeamStiffness& b = *hi;
  const BeamStiffness& a = *(hi - 1);
  const double s = (x - a.x) / (b.x - a.x);
  BeamStiffness r;
  r.x = x;
  r.eiVertical = a.eiVertical + s * (b.eiVertical - a.eiVertical);
  r.gaVertical = a.gaVertical + s * (b.gaVertical - a.gaVertical);
  r.eiHorizontal = a.eiHorizontal + s * (b.eiHorizontal - a.eiHorizontal);
  r.gaHorizontal = a.gaHorizontal + s * (b.gaHorizontal - a.gaHorizontal);
  return r;
}

double curvatureSign(BeamPlane p) {
  return p == BeamPlane::kVertical ? -1.0 : 1.0;
}

// Scales the columns of `shape` (from column `from`) to max |w| = 1 with w > 0 at the aft end
// (or at its largest where the aft end does not move).
void normalise(Eigen::MatrixXd& shape, Eigen::VectorXd* c, int from) {
  const int nodes = static_cast<int>(shape.rows()) / 2;
  for (int j = from; j < shape.cols(); ++j) {
    int big = 0;
    for (int i = 1; i < nodes; ++i)
      if (std::abs(shape(2 * i, j)) > std::abs(shape(2 * big, j)))
        big = i;
    const double wMax = std::abs(shape(2 * big, j));
    if (!(wMax > 0.0))
      continue;
    const double aft = shape(0, j);
    double s = 1.0 / wMax;
    if (std::abs(aft) > 1e-6 * wMax ? aft < 0.0 : shape(2 * big, j) < 0.0)
      s = -s;
    shape.col(j) *= s;
    if (c)
      c[j] *= s;
  }
}

void strains(const BeamModel& beam, BeamModes& m) {
  const int ne = beam.elements(), nm = m.modes();
  const double sk = curvatureSign(beam.plane);
  m.kappa.resize(ne, nm);
  m.gamma.resize(ne, nm);
  for (int e = 0; e < ne; ++e) {
    const double h = beam.nodes[e + 1] - beam.nodes[e];
    for (int j = 0; j < nm; ++j) {
      const double w1 = m.shape(2 * e, j), t1 = m.shape(2 * e + 1, j);
      const double w2 = m.shape(2 * e + 2, j), t2 = m.shape(2 * e + 3, j);
      m.kappa(e, j) = sk * (t2 - t1) / h;
      m.gamma(e, j) = (w2 - w1) / h - 0.5 * (t1 + t2);
    }
  }
}

}  // namespace

BeamModel hullBeam(const std::vector<MassItem>& items, const std::vector<BeamStiffness>& table,
                   BeamPlane plane, double xAft, double xFore, int elements, double rotaryRadius) {
  if (!(xFore > xAft) || elements < 2)
    throw Error("hull beam: the beam needs a length and at least two elements");
  if (table.empty())
    throw Error("hull beam: no stiffness");
  for (std::size_t i = 0; i < table.size(); ++i) {
    const BeamStiffness& r = table[i];
    const double ei = plane == BeamPlane::kVertical ? r.eiVertical : r.eiHorizontal;
    const double ga = plane == BeamPlane::kVertical ? r.gaVertical : r.gaHorizontal;
    if (!(ei > 0.0) || !(ga > 0.0) || !std::isfinite(ei) || !std::isfinite(ga))
      throw Error("hull beam: the bending and shear stiffness must be positive (row " +
                  std::to_string(i + 1) + ")");
    if (i > 0 && !(r.x > table[i - 1].x))
      throw Error("hull beam: the stiffness rows must go forward along the ship");
  }
  BeamModel b;
  b.plane = plane;
  b.nodes.resize(static_cast<std::size_t>(elements) + 1);
  for (int i = 0; i <= elements; ++i)
    b.nodes[i] = xAft + (xFore - xAft) * double(i) / double(elements);
  b.nodes.back() = xFore;
  double total = 0.0, moment = 0.0, inside = 0.0;
  for (const MassItem& it : items) {
    total += it.mass;
    moment += it.mass * it.centreX();
  }
  for (int e = 0; e < elements; ++e) {
    double m = 0.0;
    for (const MassItem& it : items) {
      double m1 = 0.0, s1 = 0.0, m2 = 0.0, s2 = 0.0;
      // The element takes what lies in (x_e, x_e+1]; the first also what sits at its aft end.
      it.aftOf(e == 0 ? std::nextafter(b.nodes[0], -1e300) : b.nodes[e], m1, s1);
      it.aftOf(b.nodes[e + 1], m2, s2);
      m += m2 - m1;
    }
    const BeamStiffness s = stiffnessAt(table, 0.5 * (b.nodes[e] + b.nodes[e + 1]));
    b.mass.push_back(m);
    b.rotary.push_back(m * rotaryRadius * rotaryRadius);
    b.ei.push_back(plane == BeamPlane::kVertical ? s.eiVertical : s.eiHorizontal);
    b.ga.push_back(plane == BeamPlane::kVertical ? s.gaVertical : s.gaHorizontal);
    inside += m;
  }
  if (!(total > 0.0))
    throw Error("hull beam: the mass distribution has no mass");
  if (std::abs(inside - total) > 1e-9 * total)
    throw Error("hull beam: mass items lie outside the beam (x " + std::to_string(xAft) + " .. " +
                std::to_string(xFore) + " m)");
  b.referenceX = moment / total;
  return b;
}

void beamMatrices(const BeamModel& beam, Eigen::MatrixXd& K, Eigen::MatrixXd& M) {
  const int ne = beam.elements(), n = 2 * (ne + 1);
  K = Eigen::MatrixXd::Zero(n, n);
  M = Eigen::MatrixXd::Zero(n, n);
  for (int e = 0; e < ne; ++e) {
    const double h = beam.nodes[e + 1] - beam.nodes[e];
    const Eigen::Vector4d kappa(0.0, -1.0 / h, 0.0, 1.0 / h);  // the sign squares away
    const Eigen::Vector4d gamma(-1.0 / h, -0.5, 1.0 / h, -0.5);
    const Eigen::Matrix4d ke =
        beam.ei[e] * h * kappa * kappa.transpose() + beam.ga[e] * h * gamma * gamma.transpose();
    Eigen::Matrix4d me = Eigen::Matrix4d::Zero();
    const double m = beam.mass[e] / 6.0, j = beam.rotary[e] / 6.0;
    me(0, 0) = me(2, 2) = 2.0 * m;
    me(0, 2) = me(2, 0) = m;
    me(1, 1) = me(3, 3) = 2.0 * j;
    me(1, 3) = me(3, 1) = j;
    K.block<4, 4>(2 * e, 2 * e) += ke;
    M.block<4, 4>(2 * e, 2 * e) += me;
  }
}

BeamModes freeFreeModes(const BeamModel& beam, int elastic) {
  const int ne = beam.elements(), n = 2 * (ne + 1);
  if (elastic < 0 || elastic + 2 > n / 2)
    throw Error("hull beam: " + std::to_string(elastic) + " elastic modes asked of a beam of " +
                std::to_string(ne) + " elements");
  Eigen::MatrixXd K, M;
  beamMatrices(beam, K, M);
  for (int e = 0; e < ne; ++e)
    if (!(beam.mass[e] > 0.0))
      throw Error("hull beam: no mass between x = " + std::to_string(beam.nodes[e]) + " and " +
                  std::to_string(beam.nodes[e + 1]) +
                  " m (the mass distribution must cover the hull)");
  Eigen::MatrixXd Mr = M;
  // A beam without rotary inertia has a singular mass matrix in the rotations: those take a
  // mass a million times smaller than the translations' (the frequencies of the modes below
  // the element scale unchanged to far below the solver's accuracy).
  const double tiny = 1e-6 * M.diagonal().maxCoeff();
  for (int i = 1; i < n; i += 2)
    Mr(i, i) = std::max(Mr(i, i), tiny);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, Mr);
  if (es.info() != Eigen::Success)
    throw Error("hull beam: the eigenproblem did not converge");
  BeamModes out;
  out.x = beam.nodes;
  out.omega = Eigen::VectorXd::Zero(2 + elastic);
  out.shape = Eigen::MatrixXd::Zero(n, 2 + elastic);
  for (int i = 0; i <= ne; ++i) {
    out.shape(2 * i, 0) = 1.0;
    out.shape(2 * i, 1) = beam.nodes[i] - beam.referenceX;
    out.shape(2 * i + 1, 1) = 1.0;
  }
  for (int j = 0; j < elastic; ++j) {
    out.omega[2 + j] = std::sqrt(std::max(0.0, es.eigenvalues()[2 + j]));
    out.shape.col(2 + j) = es.eigenvectors().col(2 + j);
  }
  // The solver's elastic modes are orthogonal to the rigid ones in the beam's mass to the
  // conditioning of K and M (about 1e-4 for a stiff shear); made so to rounding, as the loads'
  // generalised forces take them (a rigid body's loads do no work in an elastic mode).
  const Eigen::MatrixXd rigid = out.shape.leftCols(2);
  const Eigen::Matrix2d rr = rigid.transpose() * M * rigid;
  for (int j = 2; j < 2 + elastic; ++j)
    out.shape.col(j) -= rigid * rr.ldlt().solve(rigid.transpose() * (M * out.shape.col(j)));
  normalise(out.shape, nullptr, 2);
  out.mass = (out.shape.transpose() * M * out.shape).diagonal();
  out.stiffness = (out.shape.transpose() * K * out.shape).diagonal();
  strains(beam, out);
  return out;
}

BeamModes ritzModes(const BeamModel& beam, const BeamModes& basis, const Eigen::MatrixXd& A,
                    const Eigen::MatrixXd& C) {
  const int nb = basis.modes();
  if (A.rows() != nb || A.cols() != nb || C.rows() != nb || C.cols() != nb)
    throw Error("hull beam: the extra mass and stiffness must be square in the basis");
  Eigen::MatrixXd K, M;
  beamMatrices(beam, K, M);
  const Eigen::MatrixXd& phi = basis.shape;
  const Eigen::MatrixXd kBeam = phi.transpose() * K * phi;
  Eigen::MatrixXd kb = kBeam + C, mb = phi.transpose() * M * phi + A;
  kb = 0.5 * (kb + kb.transpose()).eval();
  mb = 0.5 * (mb + mb.transpose()).eval();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(kb, mb);
  if (es.info() != Eigen::Success)
    throw Error("hull beam: the wet eigenproblem did not converge");
  const Eigen::MatrixXd& c = es.eigenvectors();
  // A mode without stiffness of its own (a rigid one where C has none) counts as none of the
  // beam's: its eigenvalue is rounding.
  std::vector<double> share(static_cast<std::size_t>(nb));
  const double top = es.eigenvalues().maxCoeff();
  for (int j = 0; j < nb; ++j) {
    const double all = c.col(j).dot(kb * c.col(j));
    const double beamPart = c.col(j).dot(kBeam * c.col(j));
    share[j] = es.eigenvalues()[j] > 1e-10 * top && all > 0.0 ? beamPart / all : 0.0;
  }
  std::vector<int> order(static_cast<std::size_t>(nb));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return share[a] < share[b]; });
  std::vector<int> rigid(order.begin(), order.begin() + std::min(2, nb));
  std::sort(rigid.begin(), rigid.end());
  std::vector<int> take = rigid;
  for (int j = 0; j < nb; ++j)
    if (std::find(rigid.begin(), rigid.end(), j) == rigid.end())
      take.push_back(j);  // the eigenvalues come in increasing order
  BeamModes out;
  out.x = basis.x;
  out.omega.resize(nb);
  Eigen::MatrixXd cs(nb, nb);
  for (int k = 0; k < nb; ++k) {
    out.omega[k] = std::sqrt(std::max(0.0, es.eigenvalues()[take[k]]));
    cs.col(k) = c.col(take[k]);
  }
  out.shape = phi * cs;
  std::vector<Eigen::VectorXd> cols(static_cast<std::size_t>(nb));
  for (int k = 0; k < nb; ++k)
    cols[k] = cs.col(k);
  normalise(out.shape, cols.data(), 0);
  for (int k = 0; k < nb; ++k)
    cs.col(k) = cols[k];
  out.mass = (cs.transpose() * mb * cs).diagonal();
  out.stiffness = (cs.transpose() * kb * cs).diagonal();
  strains(beam, out);
  return out;
}

BeamModeAt modeAt(const BeamModes& m, int mode, double x) {
  const std::vector<double>& nodes = m.x;
  const int nn = static_cast<int>(nodes.size()), ne = nn - 1;
  BeamModeAt r;
  x = std::clamp(x, nodes.front(), nodes.back());
  int e = static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), x) - nodes.begin()) - 1;
  e = std::clamp(e, 0, ne - 1);
  const double s = (x - nodes[e]) / (nodes[e + 1] - nodes[e]);
  r.w = (1.0 - s) * m.shape(2 * e, mode) + s * m.shape(2 * e + 2, mode);
  r.theta = (1.0 - s) * m.shape(2 * e + 1, mode) + s * m.shape(2 * e + 3, mode);
  // Between element middles.
  int a = e, b = e;
  const double mid = 0.5 * (nodes[e] + nodes[e + 1]);
  if (x < mid && e > 0)
    a = e - 1;
  else if (x > mid && e < ne - 1)
    b = e + 1;
  const double xa = 0.5 * (nodes[a] + nodes[a + 1]), xb = 0.5 * (nodes[b] + nodes[b + 1]);
  const double t = b > a ? std::clamp((x - xa) / (xb - xa), 0.0, 1.0) : 0.0;
  r.kappa = (1.0 - t) * m.kappa(a, mode) + t * m.kappa(b, mode);
  r.gamma = (1.0 - t) * m.gamma(a, mode) + t * m.gamma(b, mode);
  return r;
}

}  // namespace seaway::geometry
