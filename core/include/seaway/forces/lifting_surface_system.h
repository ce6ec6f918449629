#pragma once
// The appendages of a ship as one force model: lifting surfaces with their servos, as the
// actuators of the control laws (dynamics/control_system.h): every rudder or fin entry obeys
// the command channel `<name>.angle` (rad, its servo's limit; the autopilot, rudder roll
// stabilisation and the fin laws of the paper's sections 3.3 to 3.5 write it), a fin of lift
// model ideal_force the channel `<name>.force` (N, the paper's force-specified fin: a roll
// moment only). Own states: one servo angle per rudder or fin entry.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seaway/control/servo.h"
#include "seaway/forces/appendages_spec.h"
#include "seaway/forces/fin_lattice.h"
#include "seaway/forces/lifting_surface.h"
#include "seaway/system/force_model.h"

namespace seaway::forces {

// The colour that tells the appendages of a role apart in the scene (rudders, fins, keels; each
// device draws itself in its own).
scene::Colour appendageColour(SurfaceRole role);

class AppendageSystem : public system::ForceModel {
 public:
  // Throws InputError for bad geometry or servo limits.
  AppendageSystem(const AppendagesSpec& spec, double rho);

  std::string name() const override { return "appendages"; }
  std::string frequencyDomainObstacle() const override {
    return "fins and rudders are not in the frequency domain yet; run the case in the time domain";
  }
  int stateCount() const override { return m_stateCount; }
  void initialState(Eigen::Ref<Eigen::VectorXd> xi, Eigen::Ref<Eigen::VectorXd> xiDot,
                    Eigen::Ref<Eigen::VectorXd> z) const override;
  // Its run state: the vortex-lattice surfaces' lattices with their wakes and held loads (the
  // quasi-steady ones keep nothing between steps); none without such a surface.
  std::unique_ptr<system::ModelData> makeData() const override;
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;
  std::vector<std::string> outputNames() const override;
  void outputs(const system::StageContext& ctx, std::vector<double>& values) const override;
  // The command channels of the rudders and fins.
  void declareSignals(system::SignalBus& bus) override;
  // Vortex-lattice surfaces advance with the accepted step.
  void afterStep(const system::StageContext& ctx, double dt) const override;
  bool drawsRunState() const override;
  // The surfaces at their recorded deflection and the wakes of its vortex-lattice surfaces
  // (with appendages shown).
  void draw(const system::DrawContext& ctx, scene::Scene& scene) const override;

  // Wakes of the vortex-lattice surfaces of a run state (this model's makeData) for the ship at
  // (p_EB, R_EB), as render-neutral meshes in E with their circulation (none before the first
  // accepted step, or without a run state).
  std::vector<scene::SceneMesh> wakeMeshes(const system::ModelData* data, const Vec3& p_EB,
                                           const Mat3& R_EB) const;

  // Each surface's lift and drag at its centre's x, an ideal fin's roll moment at its own.
  system::LoadPlacement loadPlacement() const override { return system::LoadPlacement::kParts; }
  void placedForces(const system::StageContext& ctx,
                    std::vector<system::PlacedForce>& out) const override;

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
    int channel = -1;  // its command channel on the bus
  };
  // A surface with lift model vortex-lattice: its planform and lattice settings, and where its
  // frame F sits in B. Its lattice and load are the run's (Lattice below).
  struct LatticeSurface {
    Planform planform;
    LatticeOptions options;
    FinMount mount;
    double referenceSpeed = 0.0;  // m/s; 0: the steady speed at the surface at the first step
    double zeroLiftDrag = 0.0;
    bool rootWall = true;
  };
  // A vortex-lattice surface in a run: its frozen-wake lattice (built at the first accepted
  // step, which gives the time step, and advanced in afterStep) and its load, held from the
  // last accepted step for the stages of the next one (a one-step lag).
  struct Lattice {
    const LatticeSurface* surface = nullptr;  // the model's
    std::optional<FinLattice> fin;
    SurfaceLoad load;
  };
  // The run state: one Lattice per surface (unused for the quasi-steady ones).
  struct Wakes : system::ModelDataOf<Wakes> {
    std::vector<Lattice> surfaces;
    void save(std::vector<double>& out) const override;
    void load(system::RunStateReader& in) override;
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
    std::string entry;   // the appendage entry (both sides of a mirrored pair obey it)
    double lever = 0.0;  // m: roll moment per newton of fin force
    int channel = -1;
    double x = 0.0;  // of its centre, B
  };
  // The force an ideal fin is commanded (N).
  double idealForce(const IdealFin& f, const system::StageContext& ctx) const;
  double command(const Entry& e, const system::StageContext& ctx) const;
  double deflection(const Entry& e, const system::StageContext& ctx) const;
  SurfaceLoad load(std::size_t i, const system::StageContext& ctx) const;
  // Velocity of the surface centre through space and the wave orbital velocity there, in B.
  void inflow(const Surface& s, const system::StageContext& ctx, Vec3& vSurface,
              Vec3& vWater) const;
  void advanceLattice(const Surface& s, Lattice& lat, const system::StageContext& ctx,
                      double dt) const;

  AppendagesSpec m_spec;
  double m_rho;
  std::vector<Entry> m_entries;
  std::vector<Surface> m_surfaces;
  std::vector<IdealFin> m_idealFins;
  int m_stateCount = 0;
};

}  // namespace seaway::forces
