#pragma once
// The two-dimensional shallow-water equations on a rectangular grid of cells in a plane (the
// deck of a ship, in the ship's moving frame), for green water on deck (PHYSICS.md, green
// water):
//   h_t + (h u)_x + (h v)_y = 0
//   (h u)_t + (h u^2 + g_n h^2 / 2)_x + (h u v)_y = -g_n h b_x + h a_x
//   (h v)_t + (h u v)_x + (h v^2 + g_n h^2 / 2)_y = -g_n h b_y + h a_y
// with h the depth normal to the plane, (u, v) the velocity in it, b(x, y) the bed (deck
// camber) above the plane, g_n the component of the effective gravity (gravity less the
// plane's own acceleration) normal to it and (a_x, a_y) its tangential components.
//
// Scheme: finite volumes, second order: MUSCL reconstruction with the minmod limiter of the
// depth, the surface level, and the velocities, the hydrostatic reconstruction of Audusse,
// Bouchut, Bristeau, Klein & Perthame (2004, SIAM J. Sci. Comput. 25(6) 2050-2065) at each
// face with its centred source term, the HLL flux (Harten, Lax & van Leer 1983; the wave speed
// estimates with dry states of Toro 2001, "Shock-capturing methods for free-surface shallow
// flows", ch. 10), and Heun's (SSP-RK2) time stepping. The uniform part of the tangential
// gravity enters as a bed slope, b_eff = b - a0.(r - r_c) / g_n, so a lake at rest on a heeled
// or accelerating deck (h + b_eff constant where wet) is kept at rest to round-off, dry cells
// included (well balanced), and the depth stays non-negative under the CFL condition of
// maxStableStep (positivity). Walls (the grid's edge, closed cells, set faces) reflect.
//
// What the grid does not take: the variation of g_n over the plane (the solver uses one
// value; the forces on the ship use each cell's own acceleration), dispersion (long waves
// only), and bottom friction.

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "seaway/frames.h"

namespace seaway::forces {

struct ShallowWaterGrid {
  int nx = 1, ny = 1;  // cells along x and y
  double dx = 1.0;     // m
  double dy = 1.0;     // m
  double x0 = 0.0;     // x of the grid's lower edge (cell (0, j) spans x0 .. x0 + dx)
  double y0 = 0.0;     // y of the grid's lower edge
  double cellX(int i) const { return x0 + (i + 0.5) * dx; }
  double cellY(int j) const { return y0 + (j + 0.5) * dy; }
  int index(int i, int j) const { return j * nx + i; }
  int cells() const { return nx * ny; }
};

// The effective gravity on the plane at one time.
struct ShallowWaterForcing {
  double gn = kGravity;                          // normal component, > 0, m/s2
  Eigen::Vector2d a0 = Eigen::Vector2d::Zero();  // tangential part at the centre, m/s2
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  // Tangential acceleration changing over the plane (angular acceleration and centripetal
  // terms): a(r) = a0 + gradient (r - centre). Not balanced; a pointwise source.
  Eigen::Matrix2d gradient = Eigen::Matrix2d::Zero();
  double omegaNormal = 0.0;  // rad/s, the plane's rotation about its normal (Coriolis)
};

class ShallowWater {
 public:
  // open: one entry per cell, nonzero where water may be (others are solid); bed: one entry
  // per cell (m, empty for a flat plane). Throws std::invalid_argument on sizes or spacing.
  ShallowWater(const ShallowWaterGrid& grid, std::vector<std::uint8_t> open,
               std::vector<double> bed = {});

  const ShallowWaterGrid& grid() const { return m_grid; }
  bool open(int k) const { return m_open[static_cast<std::size_t>(k)] != 0; }
  // A wall on the face between cells (i - 1, j) and (i, j) (an x face, 1 <= i < nx) or
  // between (i, j - 1) and (i, j) (a y face): a breakwater, a coaming.
  void setWallX(int i, int j);
  void setWallY(int i, int j);
  bool wallX(int i, int j) const;  // i in 0..nx (0 and nx: the grid's edge)
  bool wallY(int i, int j) const;

  // Conserved variables per cell: depth (m) and the two discharges (m2/s).
  std::vector<double>& h() { return m_h; }
  std::vector<double>& hu() { return m_hu; }
  std::vector<double>& hv() { return m_hv; }
  const std::vector<double>& h() const { return m_h; }
  const std::vector<double>& hu() const { return m_hu; }
  const std::vector<double>& hv() const { return m_hv; }
  const std::vector<double>& bed() const { return m_bed; }
  // Depth below which a cell counts as dry (its velocity is zero), m.
  static constexpr double kDryDepth = 1e-9;

  // Largest stable time step at the current state for a Courant number cfl (<= 0.5).
  double maxStableStep(double gn, double cfl = 0.45) const;
  // One Heun step of dt (the caller keeps dt within maxStableStep).
  void step(double dt, const ShallowWaterForcing& f);
  // Advances by dt in equal substeps within maxStableStep(cfl); returns the count.
  int advance(double dt, const ShallowWaterForcing& f, double cfl = 0.45);

  double volume() const;  // m3 (per unit length in y for ny = 1: times dy)
  double maxSpeed() const;

 private:
  void residual(const std::vector<double>& h, const std::vector<double>& hu,
                const std::vector<double>& hv, const ShallowWaterForcing& f);
  void updateClosedFaces();
  void sweep(bool alongX, const std::vector<double>& h, double gn);

  ShallowWaterGrid m_grid;
  std::vector<std::uint8_t> m_open;
  std::vector<double> m_bed;
  std::vector<std::uint8_t> m_wallX;  // (nx + 1) x ny
  std::vector<std::uint8_t> m_wallY;  // nx x (ny + 1)
  // Faces closed by a set wall, a closed cell or the grid's edge.
  std::vector<std::uint8_t> m_closedX, m_closedY;
  std::vector<double> m_h, m_hu, m_hv;
  // Workspace.
  std::vector<double> m_beff;
  std::vector<double> m_rh, m_rhu, m_rhv;  // residuals
  std::vector<double> m_h1, m_hu1, m_hv1;
  std::vector<double> m_u, m_v;  // velocities of the state a residual is taken of
};

}  // namespace seaway::forces
