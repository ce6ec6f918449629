#pragma once
// The incident wave field: one class for every wave model (regular Airy, irregular long- or
// short-crested, measured), each being a sum of linear (Airy) components.
//
// Conventions (earth frame E of frames.h: z up, origin in the mean free surface):
// - Component j has amplitude a_j, frequency omega_j, wave number k_j (from the dispersion
//   relation at the field's depth), propagation direction mu_j measured from the earth x axis
//   (counter-clockwise about z) and phase eps_j. Its phase at (t, x, y) is
//     theta_j = omega_j t - k_j (x cos mu_j + y sin mu_j) + eps_j,
//   and the elevation is eta = sum_j a_j cos(theta_j).
//   For a ship with yaw psi, beta = mu - psi is the wave direction of frames.h (180 deg head
//   seas); for a ship on its initial course (psi = 0) mu equals beta.
// - Linear theory (e.g. Faltinsen 1990, Sea Loads on Ships and Offshore Structures, table 2.1):
//     dynamic pressure  p_d = rho g sum a_j F_j(z) cos(theta_j),
//     velocity          u_h = sum a_j (g k_j / omega_j) F_j(z) cos(theta_j) (cos mu_j, sin mu_j),
//                       w   = -sum a_j (g k_j / omega_j) G_j(z) sin(theta_j),
//     acceleration      du_h/dt = -sum a_j g k_j F_j(z) sin(theta_j) (cos mu_j, sin mu_j),
//                       dw/dt   = -sum a_j g k_j G_j(z) cos(theta_j),
//   with F = cosh(k(z+h)) / cosh(kh), G = sinh(k(z+h)) / cosh(kh) at finite depth h, and
//   F = G = e^{kz} in deep water. Accelerations are the local (Eulerian) time derivatives.
//   The total pressure is p = -rho g z + p_d.
// - Wheeler stretching (Wheeler 1970, J. Petroleum Technology 22(3)), the default: F and G
//   are evaluated at the stretched coordinate
//     z_s = h (z - eta) / (h + eta)  (finite depth),   z_s = z - eta  (deep water),
//   which maps the instantaneous surface z = eta to z_s = 0, where F = 1. So p_d = rho g eta
//   at z = eta and the total pressure -rho g z + p_d vanishes on the instantaneous surface
//   (exactly, with eta the same sum). Above the surface (z > eta) z_s is clamped to 0: p_d =
//   rho g eta, the total pressure rho g (eta - z) is negative and linear in z (a continuous
//   continuation whose sign marks dry points), and the velocity is the surface velocity.
//   Below the sea bed z_s is clamped to -h. Stretching::kNone evaluates F and G at z itself
//   (exponential extrapolation above z = 0).
// - Components with omega = 0 (the mean level of a measured record kept with Detrend::kNone)
//   have k = 0: a uniform set-down or set-up with F = 1 and no velocity.

#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "seaway/frames.h"
#include "seaway/waves/dispersion.h"
#include "seaway/waves/wave_types.h"

namespace seaway::waves {

// One linear wave component. waveNumber is filled in by WaveField from the dispersion
// relation at the field's depth (a value passed in is replaced).
struct WaveComponent {
  double amplitude = 0.0;   // a_j (m)
  double omega = 0.0;       // omega_j (rad/s)
  double direction = 0.0;   // mu_j, propagation direction from the earth x axis (rad)
  double phase = 0.0;       // eps_j (rad)
  double waveNumber = 0.0;  // k_j (rad/m)
};

// Field-wide settings.
struct WaveFieldOptions {
  double depth = kInfiniteDepth;  // still-water depth h (m); infinite for deep water
  double gravity = kGravity;      // m/s2
  double density = kRhoSeaWater;  // kg/m3
  Stretching stretching = Stretching::kWheeler;
};

// Scratch memory for WaveField::evaluate, sized on first use and reused afterwards so that
// evaluation does not allocate in a time-stepping loop. One workspace per thread.
class WaveWorkspace {
 public:
  WaveWorkspace() = default;

 private:
  friend class WaveField;
  std::vector<double> m_phase;    // omega_j t + eps_j reduced to [-pi, pi], per component
  std::vector<double> m_scratch;  // cos(theta) per component for one block of points
};

class WaveField {
 public:
  // Calm sea (no components).
  WaveField() = default;
  // Throws InputError if the depth, gravity or density is not positive, or a component has a
  // negative or non-finite amplitude or frequency, or a non-finite direction or phase.
  explicit WaveField(std::vector<WaveComponent> components, WaveFieldOptions options = {});

  const std::vector<WaveComponent>& components() const { return m_components; }
  std::size_t componentCount() const { return m_components.size(); }
  const WaveFieldOptions& options() const { return m_options; }
  double depth() const { return m_options.depth; }
  // Elevation variance sum a_j^2 / 2 (m^2); 4 sqrt of it is the significant height Hm0.
  double variance() const;

  // Elevation eta (m) at horizontal position (x, y) in E.
  double elevation(double t, double x, double y) const;
  // Dynamic pressure p_d (Pa) at p_E (Wheeler-stretched by default, see above).
  double pressure(double t, const Vec3& p_E) const;
  // Orbital velocity (m/s) and local acceleration (m/s2) at p_E, in E.
  Vec3 velocity(double t, const Vec3& p_E) const;
  Vec3 acceleration(double t, const Vec3& p_E) const;

  // Batched evaluation at many points (columns of points_E, in E): eta(i) is the elevation
  // at (x_i, y_i) and, when pressureDyn is not empty, pressureDyn(i) is the dynamic pressure
  // at (x_i, y_i, z_i), both at time t. One cosine per component and point serves both.
  // Vectorised over blocks of points with a polynomial cosine and exponential (absolute
  // error about 1e-15 relative to the amplitude sum), compiled for AVX-512, AVX2 and baseline
  // x86-64 and chosen at run time. eta must have points_E.cols() entries; pressureDyn zero or
  // points_E.cols() (a size mismatch is a programming error and aborts).
  // This overload uses a thread_local workspace: no allocation after the first call on a
  // thread with a field of at least as many components.
  void evaluate(double t, const Eigen::Ref<const Eigen::Matrix3Xd>& points_E,
                Eigen::Ref<Eigen::VectorXd> eta, Eigen::Ref<Eigen::VectorXd> pressureDyn) const;
  // The same with caller-owned scratch memory.
  void evaluate(double t, const Eigen::Ref<const Eigen::Matrix3Xd>& points_E,
                Eigen::Ref<Eigen::VectorXd> eta, Eigen::Ref<Eigen::VectorXd> pressureDyn,
                WaveWorkspace& workspace) const;
  // Blocks of points above the wave: the pressure of a block of consecutive points is not
  // evaluated (left 0, and skipped[i] set to 1) when every point of it has
  // z_i - etaScale eta_i > 0; skipped[i] is 0 for the others. The elevation is evaluated at
  // every point. The body-nonlinear level skips its dry hull this way (its vertices sorted by
  // height keep such runs together) and then evaluates the few skipped points it needs.
  // With boundElevation, a block is also left before its elevation is complete when a bound
  // proves it above the wave: |eta - eta_K| <= sum_{j >= K} a_j for the partial sum eta_K of
  // the first K components (K = 0, then the first components holding 80 % of sum_j a_j), so
  // z_i - etaScale (eta_K,i + sum_{j >= K} a_j) > 0 at every point of the block means dry.
  // Those points get skipped[i] = 3, eta(i) NaN (not computed) and pressure 0; evaluating
  // them again without the skip gives the bits a full evaluation gives.
  struct PressureSkip {
    unsigned char* skipped = nullptr;  // one entry per point
    double etaScale = 1.0;
    bool boundElevation = false;
  };
  void evaluate(double t, const Eigen::Ref<const Eigen::Matrix3Xd>& points_E,
                Eigen::Ref<Eigen::VectorXd> eta, Eigen::Ref<Eigen::VectorXd> pressureDyn,
                WaveWorkspace& workspace, const PressureSkip& skip) const;

 private:
  // Stretched vertical coordinate z_s for a point at height z under elevation eta.
  double stretched(double z, double eta) const;
  // Depth factors F(z_s) and G(z_s) of component j.
  void depthFactors(std::size_t j, double zs, double& f, double& g) const;

  std::vector<WaveComponent> m_components;
  WaveFieldOptions m_options;
  // Structure-of-arrays copies for the batched kernel.
  std::vector<double> m_amplitude;
  std::vector<double> m_kx;
  std::vector<double> m_ky;
  std::vector<double> m_k;
  // Finite-depth data 1 / (1 + e^{-2kh}) and 2kh; m_finite[j] = 0 for components whose
  // depth factor equals e^{kz} to double precision (deep water, or kh > 36).
  std::vector<double> m_finiteScale;
  std::vector<double> m_twoKh;
  std::vector<unsigned char> m_finite;
  // sum_{j' >= j} a_j' for j = 0..n, and the count K of leading components whose remainder
  // m_amplitudeTail[K] bounds the rest of the elevation (PressureSkip); 0 where it does not
  // pay (K above half the components).
  std::vector<double> m_amplitudeTail;
  std::size_t m_boundCount = 0;
  double m_kMax = 0.0;      // the largest wave number
  double m_zsMin = -1e300;  // lower clamp of z_s (sea bed, or where e^{k z} underflows)
  double m_zsMax = 0.0;     // upper clamp of z_s
};

}  // namespace seaway::waves
