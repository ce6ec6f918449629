#include "seaway/forces/shallow_water.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace seaway::forces {
namespace {

double minmod(double a, double b) {
  if (a * b <= 0.0)
    return 0.0;
  return std::abs(a) < std::abs(b) ? a : b;
}

// A state at a face, in the face's normal and tangential components.
struct FaceState {
  double h = 0.0;
  double un = 0.0;
  double ut = 0.0;
  double bed = 0.0;
};

struct Flux {
  double h = 0.0, n = 0.0, t = 0.0;
};

// HLL flux between two states with depth already reconstructed (Toro 2001, ch. 10, with the
// dry-bed wave speeds un -+ 2c).
Flux hll(double hL, double unL, double utL, double hR, double unR, double utR, double g) {
  const bool dryL = hL <= ShallowWater::kDryDepth;
  const bool dryR = hR <= ShallowWater::kDryDepth;
  if (dryL && dryR)
    return {};
  const double cL = std::sqrt(g * std::max(hL, 0.0));
  const double cR = std::sqrt(g * std::max(hR, 0.0));
  double sL, sR;
  if (dryL) {
    sL = unR - 2.0 * cR;
    sR = unR + cR;
  } else if (dryR) {
    sL = unL - cL;
    sR = unL + 2.0 * cL;
  } else {
    sL = std::min(unL - cL, unR - cR);
    sR = std::max(unL + cL, unR + cR);
  }
  const Flux fL{hL * unL, hL * unL * unL + 0.5 * g * hL * hL, hL * unL * utL};
  const Flux fR{hR * unR, hR * unR * unR + 0.5 * g * hR * hR, hR * unR * utR};
  if (sL >= 0.0)
    return fL;
  if (sR <= 0.0)
    return fR;
  const double inv = 1.0 / (sR - sL);
  return {(sR * fL.h - sL * fR.h + sL * sR * (hR - hL)) * inv,
          (sR * fL.n - sL * fR.n + sL * sR * (hR * unR - hL * unL)) * inv,
          (sR * fL.t - sL * fR.t + sL * sR * (hR * utR - hL * utL)) * inv};
}

}  // namespace

ShallowWater::ShallowWater(const ShallowWaterGrid& grid, std::vector<std::uint8_t> open,
                           std::vector<double> bed)
    : m_grid(grid), m_open(std::move(open)), m_bed(std::move(bed)) {
  if (grid.nx < 1 || grid.ny < 1)
    throw std::invalid_argument("shallow water: the grid needs at least one cell each way");
  if (!(grid.dx > 0.0) || !(grid.dy > 0.0) || !std::isfinite(grid.dx) || !std::isfinite(grid.dy))
    throw std::invalid_argument("shallow water: cell sizes must be positive");
  const auto n = static_cast<std::size_t>(grid.cells());
  if (m_open.size() != n)
    throw std::invalid_argument("shallow water: one open flag per cell");
  if (m_bed.empty())
    m_bed.assign(n, 0.0);
  if (m_bed.size() != n)
    throw std::invalid_argument("shallow water: one bed height per cell");
  m_wallX.assign(static_cast<std::size_t>((grid.nx + 1) * grid.ny), 0);
  m_wallY.assign(static_cast<std::size_t>(grid.nx * (grid.ny + 1)), 0);
  for (auto* v :
       {&m_h, &m_hu, &m_hv, &m_beff, &m_rh, &m_rhu, &m_rhv, &m_h1, &m_hu1, &m_hv1, &m_u, &m_v})
    v->assign(n, 0.0);
  updateClosedFaces();
}

void ShallowWater::setWallX(int i, int j) {
  if (i < 0 || i > m_grid.nx || j < 0 || j >= m_grid.ny)
    throw std::invalid_argument("shallow water: x face out of the grid");
  m_wallX[static_cast<std::size_t>(j * (m_grid.nx + 1) + i)] = 1;
  updateClosedFaces();
}

void ShallowWater::setWallY(int i, int j) {
  if (i < 0 || i >= m_grid.nx || j < 0 || j > m_grid.ny)
    throw std::invalid_argument("shallow water: y face out of the grid");
  m_wallY[static_cast<std::size_t>(j * m_grid.nx + i)] = 1;
  updateClosedFaces();
}

bool ShallowWater::wallX(int i, int j) const {
  return m_closedX[static_cast<std::size_t>(j * (m_grid.nx + 1) + i)] != 0;
}

bool ShallowWater::wallY(int i, int j) const {
  return m_closedY[static_cast<std::size_t>(j * m_grid.nx + i)] != 0;
}

void ShallowWater::updateClosedFaces() {
  const int nx = m_grid.nx, ny = m_grid.ny;
  m_closedX.assign(m_wallX.size(), 1);
  m_closedY.assign(m_wallY.size(), 1);
  for (int j = 0; j < ny; ++j)
    for (int i = 1; i < nx; ++i)
      m_closedX[static_cast<std::size_t>(j * (nx + 1) + i)] =
          m_wallX[static_cast<std::size_t>(j * (nx + 1) + i)] != 0 ||
          !open(m_grid.index(i - 1, j)) || !open(m_grid.index(i, j));
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m_closedY[static_cast<std::size_t>(j * nx + i)] =
          m_wallY[static_cast<std::size_t>(j * nx + i)] != 0 || !open(m_grid.index(i, j - 1)) ||
          !open(m_grid.index(i, j));
}

double ShallowWater::volume() const {
  double v = 0.0;
  for (std::size_t k = 0; k < m_h.size(); ++k)
    v += m_h[k];
  return v * m_grid.dx * m_grid.dy;
}

double ShallowWater::maxSpeed() const {
  double s = 0.0;
  for (std::size_t k = 0; k < m_h.size(); ++k) {
    if (m_h[k] <= kDryDepth)
      continue;
    s = std::max(s, std::hypot(m_hu[k], m_hv[k]) / m_h[k]);
  }
  return s;
}

double ShallowWater::maxStableStep(double gn, double cfl) const {
  double rate = 0.0;
  for (std::size_t k = 0; k < m_h.size(); ++k) {
    const double h = m_h[k];
    if (h <= kDryDepth)
      continue;
    const double c = std::sqrt(gn * h);
    rate = std::max(
        rate, (std::abs(m_hu[k] / h) + c) / m_grid.dx + (std::abs(m_hv[k] / h) + c) / m_grid.dy);
  }
  return rate > 0.0 ? cfl / rate : std::numeric_limits<double>::infinity();
}

// Fluxes of one direction into the residuals (the velocities m_u, m_v of the residual's state).
// Along x the normal discharge is hu; along y hv.
void ShallowWater::sweep(bool alongX, const std::vector<double>& h, double gn) {
  const ShallowWaterGrid& gr = m_grid;
  const int lines = alongX ? gr.ny : gr.nx;
  const int n = alongX ? gr.nx : gr.ny;
  const double d = alongX ? gr.dx : gr.dy;
  const std::vector<double>& vn = alongX ? m_u : m_v;  // velocities of this residual
  const std::vector<double>& vt = alongX ? m_v : m_u;
  std::vector<double>& rn = alongX ? m_rhu : m_rhv;
  std::vector<double>& rt = alongX ? m_rhv : m_rhu;
  auto cellOf = [&](int line, int s) { return alongX ? gr.index(s, line) : gr.index(line, s); };
  auto wallAt = [&](int line, int s) { return alongX ? wallX(s, line) : wallY(line, s); };
  auto add = [&](int k, double sign, const Flux& f, double pressure) {
    const auto kk = static_cast<std::size_t>(k);
    m_rh[kk] += sign * f.h / d;
    rn[kk] += sign * (f.n + pressure) / d;
    rt[kk] += sign * f.t / d;
  };
  // The fluxes through one face into the cells below (kl) and above (kr) it, -1 where the
  // face is the grid's edge or a closed cell's: the reflected state stands in for it.
  auto face = [&](FaceState L, FaceState R, bool wall, int kl, int kr) {
    if (wall && kl >= 0 && kr >= 0) {
      // A wall between two open cells: each side sees its own mirror.
      add(kl, -1.0, hll(L.h, L.un, L.ut, L.h, -L.un, L.ut, gn), 0.0);
      add(kr, 1.0, hll(R.h, -R.un, R.ut, R.h, R.un, R.ut, gn), 0.0);
      return;
    }
    if (kr < 0)
      R = {L.h, -L.un, L.ut, L.bed};
    else if (kl < 0)
      L = {R.h, -R.un, R.ut, R.bed};
    const double b = std::max(L.bed, R.bed);
    const double hl = std::max(0.0, L.h + L.bed - b);
    const double hr = std::max(0.0, R.h + R.bed - b);
    const Flux f = hll(hl, L.un, L.ut, hr, R.un, R.ut, gn);
    if (kl >= 0)
      add(kl, -1.0, f, 0.5 * gn * (L.h * L.h - hl * hl));
    if (kr >= 0)
      add(kr, 1.0, f, 0.5 * gn * (R.h * R.h - hr * hr));
  };

  for (int line = 0; line < lines; ++line) {
    FaceState east{};  // the east (upper) face state of the previous cell
    bool prevOpen = false;
    for (int s = 0; s <= n; ++s) {
      const bool wall = wallAt(line, s);  // the face below cell s
      FaceState west{}, eastNext{};
      bool here = false;
      int k = -1;
      if (s < n) {
        k = cellOf(line, s);
        here = open(k);
      }
      if (here) {
        const auto kk = static_cast<std::size_t>(k);
        const double hk = h[kk];
        const bool wet = hk > kDryDepth;
        const double un = vn[kk];
        const double ut = vt[kk];
        const double eta = hk + m_beff[kk];
        double sh = 0.0, se = 0.0, su = 0.0, sv = 0.0;
        const bool lowOpen = !wall;
        const bool highOpen = !wallAt(line, s + 1);
        if (wet && lowOpen && highOpen) {
          const auto km = static_cast<std::size_t>(cellOf(line, s - 1));
          const auto kp = static_cast<std::size_t>(cellOf(line, s + 1));
          if (h[km] > kDryDepth && h[kp] > kDryDepth) {
            sh = minmod(hk - h[km], h[kp] - hk);
            se = minmod(eta - (h[km] + m_beff[km]), h[kp] + m_beff[kp] - eta);
            su = minmod(un - vn[km], vn[kp] - un);
            sv = minmod(ut - vt[km], vt[kp] - ut);
          }
        }
        west = {hk - 0.5 * sh, un - 0.5 * su, ut - 0.5 * sv, (eta - 0.5 * se) - (hk - 0.5 * sh)};
        eastNext = {hk + 0.5 * sh, un + 0.5 * su, ut + 0.5 * sv,
                    (eta + 0.5 * se) - (hk + 0.5 * sh)};
        // Centred source of the second-order hydrostatic reconstruction.
        rn[kk] += -gn * 0.5 * (west.h + eastNext.h) * (eastNext.bed - west.bed) / d;
      }
      // The face below cell s, between the previous cell's east state and this west state.
      // Between two dry states nothing flows and no pressure acts: skipped (exactly).
      const bool bothDry = (!prevOpen || east.h <= kDryDepth) && (!here || west.h <= kDryDepth);
      if (!bothDry)
        face(east, west, wall, prevOpen ? cellOf(line, s - 1) : -1, here ? k : -1);
      east = eastNext;
      prevOpen = here;
    }
  }
}

void ShallowWater::residual(const std::vector<double>& h, const std::vector<double>& hu,
                            const std::vector<double>& hv, const ShallowWaterForcing& f) {
  for (std::size_t k = 0; k < h.size(); ++k) {
    const bool wet = h[k] > kDryDepth;
    m_u[k] = wet ? hu[k] / h[k] : 0.0;
    m_v[k] = wet ? hv[k] / h[k] : 0.0;
  }
  std::fill(m_rh.begin(), m_rh.end(), 0.0);
  std::fill(m_rhu.begin(), m_rhu.end(), 0.0);
  std::fill(m_rhv.begin(), m_rhv.end(), 0.0);
  sweep(true, h, f.gn);
  if (m_grid.ny > 1)
    sweep(false, h, f.gn);
  const bool pointwise = f.gradient.squaredNorm() > 0.0 || f.omegaNormal != 0.0;
  if (!pointwise)
    return;
  for (int j = 0; j < m_grid.ny; ++j)
    for (int i = 0; i < m_grid.nx; ++i) {
      const auto k = static_cast<std::size_t>(m_grid.index(i, j));
      if (!open(static_cast<int>(k)) || h[k] <= kDryDepth)
        continue;
      const Eigen::Vector2d a =
          f.gradient * (Eigen::Vector2d(m_grid.cellX(i), m_grid.cellY(j)) - f.centre);
      m_rhu[k] += h[k] * a.x() + 2.0 * f.omegaNormal * hv[k];
      m_rhv[k] += h[k] * a.y() - 2.0 * f.omegaNormal * hu[k];
    }
}

void ShallowWater::step(double dt, const ShallowWaterForcing& f) {
  if (!(f.gn > 0.0))
    throw std::invalid_argument("shallow water: the normal gravity must be positive");
  const std::size_t n = m_h.size();
  for (int j = 0; j < m_grid.ny; ++j)
    for (int i = 0; i < m_grid.nx; ++i) {
      const auto k = static_cast<std::size_t>(m_grid.index(i, j));
      const Eigen::Vector2d r(m_grid.cellX(i), m_grid.cellY(j));
      m_beff[k] = m_bed[k] - f.a0.dot(r - f.centre) / f.gn;
    }
  auto clean = [&](std::vector<double>& h, std::vector<double>& hu, std::vector<double>& hv) {
    for (std::size_t k = 0; k < n; ++k) {
      if (h[k] < 0.0)
        h[k] = 0.0;  // round-off only under the step limit
      if (h[k] <= kDryDepth) {
        hu[k] = 0.0;
        hv[k] = 0.0;
      }
    }
  };
  residual(m_h, m_hu, m_hv, f);
  for (std::size_t k = 0; k < n; ++k) {
    m_h1[k] = m_h[k] + dt * m_rh[k];
    m_hu1[k] = m_hu[k] + dt * m_rhu[k];
    m_hv1[k] = m_hv[k] + dt * m_rhv[k];
  }
  clean(m_h1, m_hu1, m_hv1);
  residual(m_h1, m_hu1, m_hv1, f);
  for (std::size_t k = 0; k < n; ++k) {
    m_h[k] = 0.5 * (m_h[k] + m_h1[k] + dt * m_rh[k]);
    m_hu[k] = 0.5 * (m_hu[k] + m_hu1[k] + dt * m_rhu[k]);
    m_hv[k] = 0.5 * (m_hv[k] + m_hv1[k] + dt * m_rhv[k]);
  }
  clean(m_h, m_hu, m_hv);
}

int ShallowWater::advance(double dt, const ShallowWaterForcing& f, double cfl) {
  // A dry plane stays dry (exactly: no state changes).
  if (std::all_of(m_h.begin(), m_h.end(), [](double h) { return h <= 0.0; }))
    return 0;
  int count = 0;
  double left = dt;
  while (left > 0.0) {
    const double stable = maxStableStep(f.gn, cfl);
    // Equal substeps over what is left, so the last is not a sliver.
    const int parts = std::isfinite(stable) ? static_cast<int>(std::ceil(left / stable)) : 1;
    const double d = left / std::max(parts, 1);
    step(d, f);
    left -= d;
    ++count;
    if (parts <= 1)
      break;
  }
  return count;
}

}  // namespace seaway::forces
