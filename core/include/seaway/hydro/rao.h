#pragma once
// Motion response amplitude operators from frequency-domain coefficients: for a wave of unit
// amplitude and frequency omega from heading beta (relative to the ship's x axis), the complex
// motion xi (e^{+i omega_e t}) solves
//   [ -omega_e^2 (M + A(omega_e)) + i omega_e (B(omega_e) + B_extra) + C ] xi = X(omega, beta),
// with omega_e = omega - k U cos(beta) the encounter frequency. At forward speed U the
// zero-speed A and B take the speed terms of Salvesen, Tuck & Faltinsen (1970, "Ship motions
// and sea loads", Table 1, without transom terms), written with the kinematic matrix E of the
// body-frame velocities (E(heave, pitch) = 1: w = dz/dt + U theta; E(sway, yaw) = -1:
// v = dy/dt - U psi) and w the encounter frequency:
//   A = A' - U/w^2 (B' E - E^T B') + U^2/w^2 E^T A' E,
//   B = B' + U (A' E - E^T A') + U^2/w^2 E^T B' E.
// For symmetric A', B' this is STF's table term by term:
//   A35 = A35' - U/w^2 B33', B35 = B35' + U A33', A53 = A53' + U/w^2 B33', B53 = B53' - U A33',
//   A55 = A55' + U^2/w^2 A33', B55 = B55' + U^2/w^2 B33',
//   A26 = A26' + U/w^2 B22', B26 = B26' - U A22', A62 = A62' - U/w^2 B22', B62 = B62' + U A22',
//   A66 = A66' + U^2/w^2 A22', B66 = B66' + U^2/w^2 B22',
//   A46 = A46' + U/w^2 B24', B46 = B46' - U A24', A64 = A64' - U/w^2 B24', B64 = B64' + U A24',
// plus the same pattern for the couplings STF's strip theory leaves out (surge-pitch through
// A13', B13'). It is also what the time domain's radiation memory gives at forward speed
// (RadiationMemoryForce), so the two agree. The Froude-Krylov part of the excitation is the
// zero-speed one at the wave frequency w0 (the incident pressure does not depend on the
// frame). The scattering (diffraction) part comes from the zero-speed scattering potential
// phi_D solved at w0, whose force in the database is X_D' = i w0 rho int phi_D n dS; at speed
// its pressure in the ship's frame is -rho (i w_e - U d/dx) phi_D, which with Tuck's theorem
// for the U term (as STF) gives
//   X_D = (w_e / w0) X_D' - U / (i w0) E^T X_D'   (F5 gains -U/(i w0) X3_D', F6 +U/(i w0) X2_D')
// (doc/theory/panel-method.md). Unlike STF's -U/(i w_e) X3_D' this keeps the exact long-wave
// limit at speed (the ship follows the wave slope: the speed terms of the motion and of the
// excitation cancel), and it has no 1/w_e singularity. The database holds the scattering apart
// for the panel method and, through the model builder's X - X_FK, for WAMIT files.
// Locked degrees of freedom are removed from the system (their motion is zero).

#include <array>
#include <functional>
#include <vector>

#include "seaway/frames.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/wamit.h"
#include "seaway/waves/dispersion.h"

namespace seaway::hydro {

// E: the body-frame perturbation velocities' dependence on the attitude at forward speed U,
// nu = d(eta)/dt + U E eta (linearised).
Mat6 speedKinematics();

// The scattering force of a wave of frequency omega met at omegaE by a ship at speed U, from
// the zero-speed one at omega (the diffraction term above); unchanged at zero speed.
Vec6c scatteringAtSpeed(const Vec6c& scattering, double omega, double omegaE, double speed);

// The speed-corrected pair (A, B) at encounter frequency omegaE for forward speed U.
void applySpeedCorrections(Mat6& addedMass, Mat6& damping, double omegaE, double speed);

// The complex motions for one frequency from the assembled matrices.
Vec6c solveMotions(const Mat6& mass, const Mat6& addedMass, const Mat6& damping,
                   const Mat6& restoring, const Vec6c& excitation, double omegaE,
                   const std::array<bool, 6>& freeDofs);

// The interpolation of interpolateExcitation as weights: the table's value at (omega, heading)
// is sum_k weight_k T[omega_k][heading_k], the sway, roll and yaw of an entry turned over where
// mirrored (a heading taken from its mirror image -heading). Throws InputError as it does.
struct TableWeight {
  std::size_t omega = 0;
  std::size_t heading = 0;
  bool mirrored = false;
  double weight = 0.0;
};
std::vector<TableWeight> excitationWeights(const std::vector<double>& omegas,
                                           const std::vector<double>& headings, double omega,
                                           double heading);

// A, B and X of a database at any omega inside its band (linear interpolation) and heading
// (linear, periodic in 2 pi; a body symmetric about y = 0 whose database holds only headings
// in [0, pi] is reflected: sway, roll and yaw change sign).
Mat6 interpolateAddedMass(const CoefficientDatabase& db, double omega);
Mat6 interpolateDamping(const CoefficientDatabase& db, double omega);
Vec6c interpolateExcitation(const CoefficientDatabase& db, double omega, double heading,
                            bool scatteringOnly = false);
// The excitation of a wave of frequency omega from `heading` met at omegaE by a ship at speed
// U: the database's total with the scattering part at speed (scatteringAtSpeed), the zero-speed
// total where the database holds no scattering apart.
Vec6c excitationAtSpeed(const CoefficientDatabase& db, double omega, double heading, double omegaE,
                        double speed);

struct RaoSpec {
  Mat6 mass = Mat6::Zero();          // rigid-body mass matrix about the reference point
  Mat6 restoring = Mat6::Zero();     // hydrostatic (and mooring) restoring
  Mat6 extraDamping = Mat6::Zero();  // viscous roll damping and the like
  double speed = 0.0;                // m/s
  // Water depth (m) for the wave number of the encounter frequency.
  double depth = waves::kInfiniteDepth;
  std::array<bool, 6> freeDofs{true, true, true, true, true, true};
  // Viscous roll damping that depends on the roll amplitude (N m s / rad at encounter frequency
  // omega_e and roll amplitude phi_a, rad): added to extraDamping's roll term by equivalent
  // linearisation at the response, iterated per frequency until phi_a = |xi_4| waveAmplitude.
  // Empty: extraDamping alone, and the RAOs do not depend on the wave amplitude.
  std::function<double(double omegaE, double rollAmplitude)> rollDamping;
  double waveAmplitude = 1.0;  // m
  // Wave frequencies (rad/s) to solve at, the coefficients interpolated between the
  // database's; empty: the database's own.
  std::vector<double> frequencies;
  // Device degrees of freedom coupled to the ship (a tank's fluid, a moving mass, a gyro's
  // gimbal), linearised about equilibrium (build/linear_devices.h): their inertia, damping and
  // stiffness in the augmented (6 + deviceDofs) system, ship pose coordinates first, added to
  // the ship's; the devices take no wave excitation of their own.
  int deviceDofs = 0;
  Eigen::MatrixXd deviceMass, deviceDamping, deviceStiffness;
  // The devices' damping at rate amplitudes (rad/s or m/s, one per device DOF) where their
  // losses depend on the rate: iterated per frequency with the roll damping until the
  // amplitudes are the response's (|omega_e xi_j| waveAmplitude). Empty: deviceDamping.
  std::function<Eigen::MatrixXd(const Eigen::VectorXd& rateAmplitudes)> deviceDampingAt;
  // The same by statistical linearisation at the rates' standard deviations, for an irregular
  // sea (analysis/spectral_response; motionRaos itself does not call it).
  std::function<Eigen::MatrixXd(const Eigen::VectorXd& rateDeviations)> deviceDampingGaussian;
  // Per device DOF: the name of its time-series column and the scale to its unit (deg/rad).
  std::vector<std::string> deviceColumns;
  std::vector<double> deviceScales;
};

struct RaoPoint {
  double omega = 0.0;   // wave frequency
  double omegaE = 0.0;  // encounter frequency
  double heading = 0.0;
  Vec6c motion = Vec6c::Zero();  // per metre of wave amplitude (m/m, rad/m)
  Eigen::VectorXcd devices;      // the device coordinates per metre (RaoSpec::deviceDofs)
  double rollDamping = 0.0;      // spec.rollDamping at the converged amplitude (N m s / rad)
  int iterations = 0;            // of the equivalent linearisation (0 without it)
  bool converged = true;
};

// RAOs at every database frequency (or spec.frequencies) whose encounter frequency lies inside
// the band, for the
// given headings (rad). With spec.rollDamping, each point iterates phi_a -> B44(omega_e,
// phi_a) -> xi_4 with the geometric mean of the old and new amplitude (the response goes as
// the inverse of the damping near resonance, where a plain fixed point oscillates), to a
// relative change of 1e-6 or 200 iterations (then converged is false).
std::vector<RaoPoint> motionRaos(const CoefficientDatabase& db, const RaoSpec& spec,
                                 const std::vector<double>& headings);

}  // namespace seaway::hydro
