#pragma once
// The one interface every force contributor, device and controller implements, so that a new
// actuator or control law is one class registered with the model, never a change to the
// integrator (the paper's "extensions").
//
// The equations of motion are assembled each integrator stage in augmented form:
//   M(q) vdot = f(t, q, v)
// with q = [eta (x y z phi theta psi in E), xi (device coordinates)] and
// v = [nu (u v w p q r in B), xi_dot]. Each model adds its generalized forces to f and any
// inertia it carries (added mass, device coupling) to M, so inertial coupling is solved
// implicitly at every stage, never lagged. A model may also own first-order states (servo
// angles, filter states, controller integrators) whose derivatives it returns.

#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "seaway/frames.h"
#include "seaway/scene/scene.h"
#include "seaway/system/run_state.h"
#include "seaway/system/signals.h"

namespace seaway::waves {
class WaveField;
}

namespace seaway::system {

struct Model;

// Where and what a model draws (ForceModel::draw): the ship's pose, the water's density, the
// recorded values of the frame shown, and the parts the viewer asked for.
struct DrawContext {
  Vec3 p_EB = Vec3::Zero();
  Mat3 R_EB = Mat3::Identity();
  double rho = kRhoSeaWater;
  // A recorded column of the frame shown ("fin_deg"); none where it is not recorded (and
  // where no function is set).
  std::function<std::optional<double>(const std::string&)> column;
  bool appendages = true;  // rudders, fins and keels (with their wakes)
  bool greenWater = true;  // water on deck
  bool devices = true;     // the devices' markers
  // The run state of the model drawn, at the frame shown (the caller sets it for each model;
  // null for one that keeps none).
  const ModelData* data = nullptr;
  std::optional<double> value(const std::string& name) const {
    return column ? column(name) : std::nullopt;
  }
  template <class T>
  const T* dataAs() const {
    return static_cast<const T*>(data);
  }
};

// The ship's kinematics at one integrator stage, shared by all models.
struct ShipKinematics {
  double t = 0.0;
  const Model* model = nullptr;
  const waves::WaveField* waves = nullptr;  // null in calm water
  // The run's signal bus (sensors filled, then commands written, before the models' evaluate);
  // null where no simulator runs the model (a test's own kinematics, a linearisation).
  system::SignalBus* bus = nullptr;
  Vec6 eta = Vec6::Zero();  // x y z in E, phi theta psi
  Vec6 nu = Vec6::Zero();   // u v w p q r in B
  Mat3 R_EB = Mat3::Identity();
  // Velocity of the steadily moving reference frame expressed in B (surge = forward speed).
  Vec6 nuSteady = Vec6::Zero();
  // Perturbation velocities relative to the steadily moving frame.
  Vec6 nuPerturbation() const { return nu - nuSteady; }
  // The body origin's acceleration in B at the end of the last step taken, held through the
  // next: linear parts the inertial acceleration v_dot + omega x v, angular parts omega_dot.
  // Zero before the first step ends, and where no model reads the acceleration signals (the
  // simulator evaluates them, one more evaluation of the models a step, only for a reader).
  Vec6 acceleration = Vec6::Zero();
};

// What a model sees at one stage: the ship, this model's own slices of the device
// coordinates, device velocities and first-order states, and its run state in the run's
// State (what ForceModel::makeData made; null for a model that keeps none).
struct StageContext {
  const ShipKinematics& ship;
  Eigen::Ref<const Eigen::VectorXd> xi;
  Eigen::Ref<const Eigen::VectorXd> xiDot;
  Eigen::Ref<const Eigen::VectorXd> z;
  ModelData* data = nullptr;
  // The run state as the model's own type (a logic_error where none was given).
  template <class T>
  T& dataAs() const {
    if (!data)
      throw std::logic_error("a model with run state was called without it");
    return static_cast<T&>(*data);
  }
};

// What a model contributes at one stage. f and M are the whole augmented system (ship DOF
// first, then all device DOF); a model writes its own device rows at deviceOffset.
struct StageOutput {
  Eigen::Ref<Eigen::VectorXd> f;     // generalized forces: tau_B (X Y Z K M N), then devices
  Eigen::Ref<Eigen::MatrixXd> M;     // augmented mass matrix
  Eigen::Ref<Eigen::VectorXd> zDot;  // derivative of this model's own states
  int deviceOffset = 0;              // index in f/M of this model's first device DOF
};

// Adds a generalized force given in the pose coordinates (eta: a force in earth axes at the
// body origin, and moments conjugate to the Euler angles, as the linear seakeeping forces of
// the body-linear level are defined) to the body-frame forces: tau_B = J(eta)^T Q, with
// J = diag(R_EB, T(phi, theta)) the kinematic transform (eta_dot = J nu). Applied in the body
// frame as they stand, the heave force of a rolling ship would push it sideways with a mean
// in the square of the wave amplitude (a beam-sea drift of kilometres, found so).
void addPoseForce(const ShipKinematics& ship, const Vec6& q, Eigen::Ref<Eigen::VectorXd> f);

// The frame the linear radiation forces act in: the body frame turned back by the roll angle
// about its x axis (heading and pitch kept, so that at forward speed the perturbation
// velocities keep the U theta and U psi of the speed theory). Q = diag(R_x(phi), R_x(phi))
// takes body components to it, nu_u = Q nu; a force F_u there acts on the body as Q^T F_u;
// an added mass A there adds Q^T A Q to the mass matrix and -Q^T A Q' nu to the forces
// (Q' = dQ/dphi phi'). In the body frame the radiation forces of heave would turn with the
// roll and push a rolling ship sideways, with a mean in the square of the wave amplitude.
struct RadiationFrame {
  Mat6 Q = Mat6::Identity();
  Vec6 qDotNu = Vec6::Zero();  // Q' nu
};
RadiationFrame radiationFrame(const ShipKinematics& ship);

// How the frequency domain (seaway rao, spectral, assess) takes a model:
//  kRepresented: its forces are in the linear seakeeping formulation already (hydrostatics,
//    Froude-Krylov and scattering excitation, radiation from the coefficients, the viscous roll
//    damping, constant added mass and damping, the steady speed), or it has none;
//  kLinearised: a passive device, linearised about the calm-water equilibrium with its device
//    coordinates at rest (build/linear_devices.h): its inertia, damping and stiffness join the
//    ship's in an augmented system;
//  kAbsent: it has no frequency-domain form (the default): the frequency domain refuses the
//    case, naming the model and frequencyDomainObstacle(), rather than leave it out.
enum class FrequencyDomainRole { kRepresented, kLinearised, kAbsent };

// Where along the ship a model's force on the hull acts, for the hull-girder loads
// (build/hull_girder_loads.h):
//  kNone: the model does not say (the default): the loads refuse a case with it, unless they
//    place it themselves (the hull's pressure, radiation, scattering and roll damping, gravity)
//    or it adds no force;
//  kStation: all of it at one section, ForceModel::loadStation(): the loads take its force as
//    what evaluate adds to the ship's rows less its mass rows times the accelerations (a
//    device's inertia on the hull included);
//  kParts: at several sections, ForceModel::placedForces().
enum class LoadPlacement { kNone, kStation, kParts };

// A part of a model's force: the x (B) of the section it acts on, and its force and moment
// about the body origin (B).
struct PlacedForce {
  double x = 0.0;
  Vec6 force = Vec6::Zero();
};

class ForceModel {
 public:
  virtual ~ForceModel() = default;
  ForceModel() = default;
  ForceModel(const ForceModel&) = delete;
  ForceModel& operator=(const ForceModel&) = delete;

  virtual std::string name() const = 0;
  // Device degrees of freedom this model adds (tank fluid angle, mass position).
  virtual int deviceDofCount() const { return 0; }
  // First-order states this model integrates (servo angle, controller integrator).
  virtual int stateCount() const { return 0; }
  // Initial values of the device coordinates, their rates and the own states.
  virtual void initialState(Eigen::Ref<Eigen::VectorXd> xi, Eigen::Ref<Eigen::VectorXd> xiDot,
                            Eigen::Ref<Eigen::VectorXd> z) const {
    xi.setZero();
    xiDot.setZero();
    z.setZero();
  }
  // Declares the channels this model measures or obeys on the signal bus, once after the whole
  // model is built (actuators keep their command channels' indices).
  virtual void declareSignals(system::SignalBus& /*bus*/) {}
  // Looks up the channels this model reads, after every model has declared its own (the
  // control system binds its laws' inputs and outputs). Throws InputError for a name the bus
  // does not have.
  virtual void bindSignals(const system::SignalBus& /*bus*/) {}
  // The run state this model keeps beyond the integrated state (histories, wakes, held
  // commands, learned weights), at the start of a run: it lives in the run's State, and the
  // calls below change it through StageContext::data; the model itself is const during a run.
  // Null: it keeps none. Its save/load are the model's part of a checkpoint.
  virtual std::unique_ptr<ModelData> makeData() const { return nullptr; }
  // Writes this model's sensor channels for a stage (device coordinates), before any control.
  virtual void publish(const StageContext& /*ctx*/) const {}
  // Writes command channels from the sensors (the control system), after every model has
  // published and before any model evaluates.
  virtual void control(const StageContext& /*ctx*/) const {}
  // Adds this model's contribution at one stage. Must not allocate.
  virtual void evaluate(const StageContext& ctx, StageOutput& out) const = 0;
  // Called once per accepted step with the state at its end (discrete updates: controller
  // sampling, learning, history for memory integrals).
  virtual void afterStep(const StageContext& /*ctx*/, double /*dt*/) const {}
  // Called once when a run ends, for whatever reason, with the final state (save what was
  // learned, close files).
  virtual void finish(const StageContext& /*ctx*/) const {}
  // Column names (with units, e.g. "rudder_deg") and values for the time series, evaluated
  // at a recorded instant.
  virtual std::vector<std::string> outputNames() const { return {}; }
  virtual void outputs(const StageContext& /*ctx*/, std::vector<double>& /*values*/) const {}
  // Energy stored in this model (kinetic + potential of device DOF), for conservation checks.
  virtual double energy(const StageContext& /*ctx*/) const { return 0.0; }
  // Checkpoints (seaway run --checkpoint-every, --resume): why the model's run state cannot be
  // saved (empty: it can; an FMU keeps its own inside its binary).
  virtual std::string checkpointObstacle() const { return {}; }
  // Whether the scene draws some of its run state (wakes, water on deck): a playback then
  // keeps it with each frame's state.
  virtual bool drawsRunState() const { return false; }
  virtual FrequencyDomainRole frequencyDomainRole() const { return FrequencyDomainRole::kAbsent; }
  // Why the frequency domain cannot take it (kAbsent), for the refusal.
  virtual std::string frequencyDomainObstacle() const {
    return "it has no frequency-domain form; run the case in the time domain";
  }
  // The hull-girder loads' placement of the model's force (LoadPlacement above).
  virtual LoadPlacement loadPlacement() const { return LoadPlacement::kNone; }
  // kStation: the x (B) of the section that carries the model's force.
  virtual double loadStation() const { return 0.0; }
  // kParts: the parts of the model's force on the ship at a stage, summing to what evaluate
  // adds to the ship's rows (a model with parts adds no inertia).
  virtual void placedForces(const StageContext& /*ctx*/, std::vector<PlacedForce>& /*out*/) const {}
  // The drawing hook: what the model shows of itself in the scene of a run (the rudders and
  // fins at their deflection with their vortex-lattice wakes, the water on deck, a device's
  // marker), in the earth frame, with its lines for the overlay (view/run_scene.h calls it for
  // every model, in the model's order).
  virtual void draw(const DrawContext& /*ctx*/, scene::Scene& /*scene*/) const {}
};

}  // namespace seaway::system
