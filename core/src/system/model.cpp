#include "seaway/system/model.h"

#include <cmath>

namespace seaway::system {

Mat3 RigidBody::inertiaOrigin() const {
  // Parallel axes: I_o = I_g - m S(r_g)^2 (Fossen 2011, eq. 3.37).
  const Mat3 s = skew(cog);
  return inertiaCog - mass * s * s;
}

Mat6 RigidBody::massMatrix() const {
  // M_RB = [m I, -m S(r_g); m S(r_g), I_o] (Fossen 2011, eq. 3.44).
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -mass * skew(cog);
  m.bottomLeftCorner<3, 3>() = mass * skew(cog);
  m.bottomRightCorner<3, 3>() = inertiaOrigin();
  return m;
}

ForceModel& Model::add(std::unique_ptr<ForceModel> m) {
  ModelSlot slot;
  slot.deviceOffset = deviceDofs;
  slot.stateOffset = ownStates;
  deviceDofs += m->deviceDofCount();
  ownStates += m->stateCount();
  slot.model = std::move(m);
  forces.push_back(std::move(slot));
  return *forces.back().model;
}

Mat3 eulerRateMatrix(double phi, double theta) {
  // Fossen 2011, eq. 2.29: Theta_dot = T(Theta) omega for z-y-x Euler angles.
  const double sphi = std::sin(phi), cphi = std::cos(phi);
  const double cth = std::cos(theta), tth = std::tan(theta);
  Mat3 t;
  t << 1.0, sphi * tth, cphi * tth, 0.0, cphi, -sphi, 0.0, sphi / cth, cphi / cth;
  return t;
}

void addPoseForce(const ShipKinematics& ship, const Vec6& q, Eigen::Ref<Eigen::VectorXd> f) {
  f.head<3>() += ship.R_EB.transpose() * q.head<3>();
  f.segment<3>(3) += eulerRateMatrix(ship.eta[kRoll], ship.eta[kPitch]).transpose() * q.tail<3>();
}

RadiationFrame radiationFrame(const ShipKinematics& ship) {
  const double phi = ship.eta[kRoll], theta = ship.eta[kPitch];
  const double c = std::cos(phi), s = std::sin(phi);
  // R_x(phi) takes body components to the unrolled frame (its rows are the unrolled axes).
  Mat3 r;
  r << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  Mat3 dr;
  dr << 0.0, 0.0, 0.0, 0.0, -s, -c, 0.0, c, -s;
  const Vec6& nu = ship.nu;
  const double phiDot = eulerRateMatrix(phi, theta).row(0).dot(nu.tail<3>());
  RadiationFrame f;
  f.Q.topLeftCorner<3, 3>() = r;
  f.Q.bottomRightCorner<3, 3>() = r;
  f.qDotNu.head<3>() = phiDot * (dr * nu.head<3>());
  f.qDotNu.tail<3>() = phiDot * (dr * nu.tail<3>());
  return f;
}

Mat3 eulerRateMatrixDot(double phi, double theta, double phiDot, double thetaDot) {
  // T = [1, s t, c t; 0, c, -s; 0, s / C, c / C] with s, c of phi, t = tan theta, C = cos theta.
  const double s = std::sin(phi), c = std::cos(phi), t = std::tan(theta), ct = std::cos(theta);
  const double sec2 = 1.0 / (ct * ct);
  Mat3 dPhi, dTheta;
  dPhi << 0.0, c * t, -s * t, 0.0, -s, -c, 0.0, c / ct, -s / ct;
  dTheta << 0.0, s * sec2, c * sec2, 0.0, 0.0, 0.0, 0.0, s * t / ct, c * t / ct;
  return phiDot * dPhi + thetaDot * dTheta;
}

}  // namespace seaway::system
