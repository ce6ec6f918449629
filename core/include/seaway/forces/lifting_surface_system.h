#pragma once
// The appendages of a ship as one force model: lifting surfaces with their servos, the PID
// course-keeping autopilot on the rudders, and the roll stabilisers of the paper's sections
// 3.3 (force- or deflection-specified fins) and 3.4 (rudder roll stabilisation). Own states:
// one servo angle per rudder or fin entry, then the autopilot's heading-error integral.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seaway/case/appendages_spec.h"
#include "seaway/control/autopilot.h"
#include "seaway/control/neural_controller.h"
#include "seaway/control/servo.h"
#include "seaway/dynamics/force_model.h"
#include "seaway/forces/fin_lattice.h"
#include "seaway/forces/lifting_surface.h"

namespace seaway::forces {

class AppendageSystem : public dynamics::ForceModel {
 public:
  // heading: the autopilot's default set course (rad). Fins are left out in the no-fins and
  // rudder modes; in the force-specified mode they act only as lever arms of the ideal force.
  // Throws InputError for bad geometry or servo limits.
  AppendageSystem(const AppendagesSpec& spec, double heading, double rho);

  std::string name() const override { return "appendages"; }
  int stateCount() const override { return m_stateCount; }
  void initialState(Eigen::Ref<Eigen::VectorXd> xi, Eigen::Ref<Eigen::VectorXd> xiDot,
                    Eigen::Ref<Eigen::VectorXd> z) const override;
  void evaluate(const dynamics::StageContext& ctx, dynamics::StageOutput& out) override;
  std::vector<std::string> outputNames() const override;
  void outputs(const dynamics::StageContext& ctx, std::vector<double>& values) const override;
  // The learning fin controller samples the roll state, learns and sets its command once per
  // accepted step (sample-and-hold over the next step); it saves its weights at the end.
  void afterStep(const dynamics::StageContext& ctx, double dt) override;
  void finish(const dynamics::StageContext& ctx) override;

  // Wakes of the vortex-lattice surfaces for the ship at (p_EB, R_EB), as render-neutral
  // meshes in E with their circulation (none before the first accepted step).
  std::vector<scene::SceneMesh> wakeMeshes(const Vec3& p_EB, const Mat3& R_EB) const;

  // Number of lifting surfaces in the force sum (mirrored pairs count twice).
  int surfaceCount() const { return static_cast<int>(m_surfaces.size()); }

 private:
  // One appendage entry: its servo (rudders and fins) and its surfaces.
  struct Entry {
    std::string name;
    SurfaceRole role = SurfaceRole::kFin;
    std::optional<control::Servo> servo;
    int state = -1;  // index of the servo state in z
    double fixedAngle = 0.0;
  };
  // A surface with lift model vortex-lattice: its frozen-wake lattice (built at the first
  // accepted step, which gives the time step, and advanced in afterStep), where its frame F
  // sits in B, and its load, held from the last accepted step for the stages of the next one
  // (a one-step lag).
  struct LatticeSurface {
    Planform planform;
    LatticeOptions options;
    FinMount mount;
    double referenceSpeed = 0.0;  // m/s; 0: the steady speed at the surface at the first step
    double zeroLiftDrag = 0.0;
    bool rootWall = true;
    std::optional<FinLattice> fin;
    SurfaceLoad load;
  };
  struct Surface {
    std::string name;
    int entry = 0;
    SurfaceGeometry geometry;
    LiftCurve curve;
    std::optional<LatticeSurface> lattice;
  };
  // Ideal force-specified fin: force -gain p along the lift normal, roll moment only.
  struct IdealFin {
    std::string name;
    double lever = 0.0;  // m: roll moment per newton of fin force
  };
  double command(const Entry& e, const dynamics::StageContext& ctx) const;
  double deflection(const Entry& e, const dynamics::StageContext& ctx) const;
  SurfaceLoad load(const Surface& s, const dynamics::StageContext& ctx) const;
  // Velocity of the surface centre through space and the wave orbital velocity there, in B.
  void inflow(const Surface& s, const dynamics::StageContext& ctx, Vec3& vSurface,
              Vec3& vWater) const;
  void advanceLattice(Surface& s, const dynamics::StageContext& ctx, double dt);

  AppendagesSpec m_spec;
  double m_rho;
  std::vector<Entry> m_entries;
  std::vector<Surface> m_surfaces;
  std::vector<IdealFin> m_idealFins;
  std::optional<control::PidAutopilot> m_autopilot;
  std::optional<control::NeuralController> m_learner;
  double m_learnedCommand = 0.0;
  int m_integralState = -1;
  int m_stateCount = 0;
};

}  // namespace seaway::forces
