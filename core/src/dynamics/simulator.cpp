#include "seaway/dynamics/simulator.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "seaway/check.h"
#include "seaway/dynamics/control_system.h"
#include "seaway/error.h"

namespace seaway::dynamics {

using system::eulerRateMatrix;
using system::eulerRateMatrixDot;
namespace {
const char* kDofNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
}  // namespace

const char* stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::kCompleted:
      return "completed";
    case StopReason::kCapsized:
      return "capsized";
    case StopReason::kDiverged:
      return "diverged";
    case StopReason::kCancelled:
      return "cancelled";
    case StopReason::kFailed:
      return "failed";
  }
  return "?";
}

Simulator::Simulator(const Model& model, IntegratorKind kind)
    : m_model(model), m_kind(kind), m_nq(model.dofCount()) {
  m_massRigid = model.body.massMatrix();
  m_inertiaOrigin = model.body.inertiaOrigin();
  const int n = 2 * m_nq + model.ownStates;
  m_f.setZero(m_nq);
  m_zDot.setZero(model.ownStates);
  m_vdot.setZero(m_nq);
  m_M.setZero(m_nq, m_nq);
  m_lu = Eigen::PartialPivLU<Eigen::MatrixXd>(m_nq);
  for (int i = 0; i < 6; ++i)
    if (!model.freeDofs[static_cast<std::size_t>(i)])
      m_locked.push_back(i);
  const int nk = m_nq + static_cast<int>(m_locked.size());
  m_kkt.setZero(nk, nk);
  m_kktRhs.setZero(nk);
  m_kktSol.setZero(nk);
  m_kktLu = Eigen::PartialPivLU<Eigen::MatrixXd>(nk);
  for (Eigen::VectorXd* k : {&m_k1, &m_k2, &m_k3, &m_k4, &m_tmp, &m_saved, &m_kEnd})
    k->setZero(n);
  m_accelerationsRead = accelerationsRead(model.bus);
}

State Simulator::initialState(const Vec6& eta0, const Vec6& nuPerturbation0) const {
  State s;
  s.nq = m_nq;
  s.x.setZero(2 * m_nq + m_model.ownStates);
  s.x.head<6>() = eta0;
  Vec6 nu = nuPerturbation0;
  nu[kSurge] += m_model.speed;
  s.x.segment<6>(m_nq) = nu;
  for (const ModelSlot& slot : m_model.forces) {
    const ForceModel& m = *slot.model;
    const int nd = m.deviceDofCount();
    const int ns = m.stateCount();
    Eigen::VectorXd xi(nd), xiDot(nd), z(ns);
    m.initialState(xi, xiDot, z);
    s.x.segment(6 + slot.deviceOffset, nd) = xi;
    s.x.segment(m_nq + 6 + slot.deviceOffset, nd) = xiDot;
    s.x.segment(2 * m_nq + slot.stateOffset, ns) = z;
    s.data.add(m.makeData());
  }
  s.integrator.f.assign(4, Eigen::VectorXd::Zero(s.x.size()));
  s.bus = m_model.bus;
  return s;
}

ShipKinematics Simulator::kinematics(double t, const Eigen::VectorXd& x) const {
  ShipKinematics k;
  k.t = t;
  k.model = &m_model;
  k.waves = m_model.waves.get();
  k.eta = x.head<6>();
  k.nu = x.segment<6>(m_nq);
  k.R_EB = rotationEB(k.eta[kRoll], k.eta[kPitch], k.eta[kYaw]);
  k.nuSteady.setZero();
  k.nuSteady[kSurge] = m_model.speed;
  return k;
}

ShipKinematics Simulator::kinematics(State& s, double t, const Eigen::VectorXd& x) const {
  ShipKinematics k = kinematics(t, x);
  k.bus = &s.bus;
  k.acceleration = s.integrator.acceleration;
  return k;
}

ShipKinematics Simulator::kinematics(State& s) const {
  return kinematics(s, s.t, s.x);
}

Vec6 Simulator::rigidBodyCoriolis(const ShipKinematics& kin) const {
  // Fossen 2011, eqs. 3.44-3.47, about the body origin with the centre of gravity at r_g.
  const Vec3 v = kin.nu.head<3>();
  const Vec3 w = kin.nu.tail<3>();
  const Vec3& rg = m_model.body.cog;
  const double m = m_model.body.mass;
  Vec6 f;
  f.head<3>() = -m * (w.cross(v) + w.cross(w.cross(rg)));
  f.tail<3>() = -(w.cross(m_inertiaOrigin * w) + m * rg.cross(w.cross(v)));
  return f;
}

void Simulator::assemble(State& s, double t, const Eigen::VectorXd& x, Eigen::VectorXd* zDot) {
  const ShipKinematics kin = kinematics(s, t, x);
  // Rigid-body inertia and Coriolis-centripetal terms about the body origin.
  m_M.setZero();
  m_M.topLeftCorner<6, 6>() = m_massRigid;
  m_f.setZero();
  m_f.head<6>() = rigidBodyCoriolis(kin);
  // Every force model adds its forces, inertia and own-state derivatives.
  if (zDot)
    zDot->setZero();
  Eigen::VectorXd& zd = zDot ? *zDot : m_zDot;
  updateSignals(s, kin, x);
  forEachModel(kin, s, x, [&](const ModelSlot& slot, const ForceModel& m, const StageContext& ctx) {
    StageOutput out{m_f, m_M, zd.segment(slot.stateOffset, m.stateCount()), 6 + slot.deviceOffset};
    m.evaluate(ctx, out);
  });
}

void Simulator::derivative(State& s, Eigen::VectorXd& xDot) {
  derivative(s, s.t, s.x, xDot);
}

void Simulator::derivative(State& s, double t, const Eigen::VectorXd& x, Eigen::VectorXd& xDot) {
  m_zDot.setZero();
  assemble(s, t, x, &m_zDot);
  const Vec6 eta = x.head<6>();
  const Vec6 nu = x.segment<6>(m_nq);
  const Mat3 R = rotationEB(eta[kRoll], eta[kPitch], eta[kYaw]);
  if (m_locked.empty()) {
    m_lu.compute(m_M);
    m_vdot.noalias() = m_lu.solve(m_f);
  } else {
    // Locked DOF: the rates of the steady-course frame's x, y, z (R_c^T R nu, R_c the course)
    // and of the Euler angles (T omega) keep their start values; their time derivatives,
    // G nu_dot + G' nu = 0, join the equations with the carriage's forces as multipliers.
    const Mat3 T = eulerRateMatrix(eta[kRoll], eta[kPitch]);
    const Mat3 Rc = rotationEB(0.0, 0.0, m_model.course);
    const Mat3 Rl = Rc.transpose() * R;
    const Vec3 omega = nu.tail<3>();
    const Vec3 rates = T * omega;
    const Mat3 dT = eulerRateMatrixDot(eta[kRoll], eta[kPitch], rates[0], rates[1]);
    const Vec3 linDot = Rl * omega.cross(nu.head<3>());
    const Vec3 angDot = dT * omega;
    const int n = m_nq;
    m_kkt.topLeftCorner(n, n) = m_M;
    m_kktRhs.head(n) = m_f;
    for (std::size_t r = 0; r < m_locked.size(); ++r) {
      const int i = m_locked[r];
      const int row = n + static_cast<int>(r);
      m_kkt.row(row).setZero();
      m_kkt.col(row).setZero();
      if (i < 3) {
        m_kkt.block(row, 0, 1, 3) = Rl.row(i);
        m_kktRhs[row] = -linDot[i];
      } else {
        m_kkt.block(row, 3, 1, 3) = T.row(i - 3);
        m_kktRhs[row] = -angDot[i - 3];
      }
      m_kkt.col(row).head(6) = m_kkt.row(row).head(6).transpose();
    }
    m_kktLu.compute(m_kkt);
    m_kktSol.noalias() = m_kktLu.solve(m_kktRhs);
    m_vdot = m_kktSol.head(n);
  }
  // Kinematics: position rates in E from body velocities, Euler angle rates (Fossen eq. 2.40).
  xDot.head<3>() = R * nu.head<3>();
  xDot.segment<3>(3) = eulerRateMatrix(eta[kRoll], eta[kPitch]) * nu.tail<3>();
  xDot.segment(6, m_model.deviceDofs) = x.segment(m_nq + 6, m_model.deviceDofs);
  xDot.segment(m_nq, m_nq) = m_vdot;
  xDot.tail(m_model.ownStates) = m_zDot;
}

void Simulator::rk4(State& s, double t, Eigen::VectorXd& x, double dt) {
  derivative(s, t, x, m_k1);
  m_tmp = x + 0.5 * dt * m_k1;
  derivative(s, t + 0.5 * dt, m_tmp, m_k2);
  m_tmp = x + 0.5 * dt * m_k2;
  derivative(s, t + 0.5 * dt, m_tmp, m_k3);
  m_tmp = x + dt * m_k3;
  derivative(s, t + dt, m_tmp, m_k4);
  x += (dt / 6.0) * (m_k1 + 2.0 * m_k2 + 2.0 * m_k3 + m_k4);
}

StepStatus Simulator::checkState(const Eigen::VectorXd& x) const {
  StepStatus st;
  for (int i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      st.ok = false;
      st.reason = StopReason::kDiverged;
      const int dof = i < m_nq ? i : (i < 2 * m_nq ? i - m_nq : -1);
      st.dof = dof;
      st.message = "non-finite state";
      if (dof >= 0 && dof < 6)
        st.message += std::string(" in ") + kDofNames[dof];
      return st;
    }
  }
  const double phi = x[kRoll], theta = x[kPitch];
  if (std::abs(phi) > m_model.divergenceAngle) {
    st = {false, StopReason::kCapsized, "roll beyond the capsize limit", kRoll};
  } else if (std::abs(theta) > deg2rad(89.0)) {
    st = {false, StopReason::kDiverged, "pitch beyond 89 deg (Euler-angle singularity)", kPitch};
  } else if (x.segment(m_nq, 6).cwiseAbs().maxCoeff() > 1e3 ||
             x.segment<3>(0).cwiseAbs().maxCoeff() > 1e8) {
    int dof = 0;
    x.segment(m_nq, 6).cwiseAbs().maxCoeff(&dof);
    st = {false, StopReason::kDiverged, std::string("runaway velocity in ") + kDofNames[dof], dof};
  }
  return st;
}

StepStatus Simulator::step(State& s, double dt) {
  SEAWAY_CHECK(s.x.size() == m_k1.size(), "state size does not match the model");
  m_saved = s.x;  // sized once: no allocation in the step
  try {
    integrate(s, dt);
  } catch (const ModelFailure& e) {
    // A model cannot go on (an FMU's error): the state stays at the last good step.
    s.x = m_saved;
    return {false, StopReason::kFailed, e.what(), -1};
  }
  StepStatus st = checkState(s.x);
  if (!st.ok) {
    s.x = m_saved;
    return st;
  }
  s.t += dt;
  try {
    if (m_accelerationsRead) {
      // The accelerations reached at the step's end under the commands held over it, for the
      // sensors and laws that sample there (and hold them over the next step).
      derivative(s, s.t, s.x, m_kEnd);
      const Vec3 v = s.x.segment<3>(m_nq), w = s.x.segment<3>(m_nq + 3);
      s.integrator.acceleration.head<3>() = m_vdot.head<3>() + w.cross(v);
      s.integrator.acceleration.tail<3>() = m_vdot.segment<3>(3);
    }
    afterStep(s, dt);
  } catch (const ModelFailure& e) {
    return {false, StopReason::kFailed, e.what(), -1};
  }
  return st;
}

void Simulator::integrate(State& s, double dt) {
  if (m_kind == IntegratorKind::kRk4) {
    rk4(s, s.t, s.x, dt);
  } else {
    // Adams-Bashforth-Moulton, 4th order, PECE; restarted with RK4 when dt changes.
    system::IntegratorHistory& h = s.integrator;
    if (dt != h.lastDt)
      h.count = 0;
    h.lastDt = dt;
    std::rotate(h.f.rbegin(), h.f.rbegin() + 1, h.f.rend());
    derivative(s, s.t, s.x, h.f[0]);
    h.count = std::min(h.count + 1, 4);
    if (h.count < 4) {
      rk4(s, s.t, s.x, dt);
    } else {
      const auto& f = h.f;
      m_tmp = s.x + (dt / 24.0) * (55.0 * f[0] - 59.0 * f[1] + 37.0 * f[2] - 9.0 * f[3]);
      derivative(s, s.t + dt, m_tmp, m_k1);
      s.x += (dt / 24.0) * (9.0 * m_k1 + 19.0 * f[0] - 5.0 * f[1] + f[2]);
    }
  }
}

void Simulator::saveIntegrator(const State& s, std::vector<double>& out) const {
  const system::IntegratorHistory& h = s.integrator;
  out.push_back(static_cast<double>(h.count));
  out.push_back(h.lastDt);
  for (const Eigen::VectorXd& f : h.f)
    out.insert(out.end(), f.data(), f.data() + f.size());
  if (m_accelerationsRead)
    out.insert(out.end(), h.acceleration.data(), h.acceleration.data() + 6);
}

void Simulator::loadIntegrator(State& s, RunStateReader& in) const {
  system::IntegratorHistory& h = s.integrator;
  h.count = static_cast<int>(in.next());
  h.lastDt = in.next();
  for (Eigen::VectorXd& f : h.f)
    in.next(f.data(), static_cast<std::size_t>(f.size()));
  if (m_accelerationsRead)
    in.next(h.acceleration.data(), 6);
}

void Simulator::updateSignals(State& s, const ShipKinematics& kin, const Eigen::VectorXd& x) const {
  forEachModel(kin, s, x, [](const ModelSlot&, const ForceModel& m, const StageContext& ctx) {
    m.publish(ctx);
  });
  forEachModel(kin, s, x, [](const ModelSlot&, const ForceModel& m, const StageContext& ctx) {
    m.control(ctx);
  });
}

void Simulator::afterStep(State& s, double dt) {
  // The models see the signals of the step's end (a sampled law updates what it holds and
  // writes its commands again before the actuators that follow it advance).
  const ShipKinematics kin = kinematics(s);
  updateSignals(s, kin, s.x);
  forEachModel(kin, s, [&](const ModelSlot&, const ForceModel& m, const StageContext& ctx) {
    m.afterStep(ctx, dt);
  });
}

void Simulator::finish(State& s) {
  forEachModel(
      kinematics(s), s,
      [&](const ModelSlot&, const ForceModel& m, const StageContext& ctx) { m.finish(ctx); });
}

Vec6 Simulator::modelForces(State& s) {
  assemble(s, s.t, s.x, nullptr);
  // Remove the rigid-body Coriolis terms that assemble() put in first.
  Vec6 f = m_f.head<6>();
  f -= rigidBodyCoriolis(kinematics(s.t, s.x));
  return f;
}

double Simulator::kineticEnergy(State& s) {
  assemble(s, s.t, s.x, nullptr);
  const Eigen::VectorXd v = s.x.segment(m_nq, m_nq);
  return 0.5 * v.dot(m_M * v);
}

double Simulator::totalEnergy(State& s) {
  double e = kineticEnergy(s);
  forEachModel(
      kinematics(s), s,
      [&](const ModelSlot&, const ForceModel& m, const StageContext& ctx) { e += m.energy(ctx); });
  return e;
}

}  // namespace seaway::dynamics
