#pragma once
// Green water on deck (PHYSICS.md, green water; the seed's discussion of LAMP's three steps):
// inflow over the deck edge where the relative wave elevation exceeds it, the flow on deck by
// the shallow-water equations in the ship's moving frame (forces/shallow_water.h), and exit
// over the edge and through freeing ports; the water's weight and inertia on the ship.
//
// Inflow and exit over the edge (or the bulwark top) per unit length, with the heads H_out of
// the sea and H_in of the water on deck above the crest:
//   inflow   q = c_in sqrt(g) H_out^1.5 S,  c_in = 8/27: the discharge at the dam of Ritter's
//            dam break, the analogy of Zhou, De Kat & Buchner (1999, "Experimental and
//            numerical study of green water", 7th Int. Conf. Numerical Ship Hydrodynamics);
//   exit     q = c_out sqrt(g) H_in^1.5 S, c_out = (2/3)^1.5: critical flow over a broad crest;
// S = (1 - (H_low/H_high)^1.5)^0.385 the submergence factor of Villemonte (1947, "Submerged-
// weir discharge studies", Engineering News-Record 139). The inflowing water enters with the
// sea's velocity relative to the deck, its normal part at least Ritter's 2/3 sqrt(g H_out).
// Freeing ports: Q = C_d A sqrt(2 g |H_in - H_out|) with the heads above the deck (a flap
// lets water out only).
//
// Forces: the water on deck moves with the deck plus its velocity u relative to it. On the
// ship it acts with -m_k (a_k - g) of each cell's mass at its position (in the mass matrix, so
// the water's inertia is implicit like the rigid body's) less its relative momentum rate
// rho A d(h u)/dt and the Coriolis force 2 m omega x u. The deck flow is advanced once per
// accepted step with the step's end state (the ship's acceleration from the change of its
// velocity over the step), so the relative part lags the ship by one step; within a step the
// water's mass distribution is held.

#include <memory>
#include <string>
#include <vector>

#include "seaway/forces/shallow_water.h"
#include "seaway/geometry/mesh.h"
#include "seaway/system/force_model.h"

namespace seaway::forces {

struct GreenWaterDeck {
  ShallowWaterGrid grid;           // in B: x forward, y to port, on the deck plane
  std::vector<std::uint8_t> open;  // cells on deck
  std::vector<double> bed;         // camber above the plane, m
  double height = 0.0;             // z of the deck plane in B, m
  double bulwark = 0.0;            // m above the deck edge
  int breakwaterFace = -1;         // x face index of a transverse wall (-1: none)
  struct Port {
    int side = 0;  // +1 port (y > 0), -1 starboard, 0 both
    double xAft = 0.0, xFore = 0.0;
    double area = 0.0;  // m2 on each side
    double cd = 0.6;
    bool nonReturn = false;
  };
  std::vector<Port> ports;
  double inflowCoefficient = 8.0 / 27.0;
  double outflowCoefficient = 0.5443310539518174;
  double initialDepth = 0.0;
  double cfl = 0.45;
};

// A deck of nx x ny cells over [xAft, xFore] and the given breadth; the cells whose centres
// lie within the half-breadth halfBreadth(x) are open (a rectangle where it is constant).
// The hull version takes the half-breadth of each station at its top (the deck edge) from
// the mesh's sections. Throws InputError if the deck has no open cell.
GreenWaterDeck rectangularDeck(int nx, int ny, double xAft, double xFore, double breadth,
                               double height, double camber);
GreenWaterDeck deckFromHull(const geometry::Mesh& hull, int nx, int ny, double height,
                            double camber, const double* xAft, const double* xFore,
                            const double* breadth);

class GreenWaterForce : public system::ForceModel {
 public:
  // The run state: the water on deck (depths, discharges), what is held over a step (its
  // mass, first and second moments about the origin, the relative force and moment it puts on
  // the ship, B), the totals in and out, and the last step's loads.
  struct Water : system::ModelDataOf<Water> {
    Water(const ShallowWaterGrid& grid, const std::vector<std::uint8_t>& open,
          const std::vector<double>& bed)
        : sw(grid, open, bed) {}
    ShallowWater sw;
    double mass = 0.0;
    Vec3 first = Vec3::Zero();
    Mat3 second = Mat3::Zero();
    Vec3 relForce = Vec3::Zero();
    Vec3 relMoment = Vec3::Zero();
    std::vector<double> hu0, hv0;
    std::vector<double> outRequest;
    struct Flow {
      double volume = 0.0;                          // m3 over a step: + in, - out
      Eigen::Vector2d u = Eigen::Vector2d::Zero();  // velocity it carries, relative to the deck
    };
    std::vector<Flow> flows;  // per edge face
    std::size_t edges = 0;    // of the deck (the checkpoint's sizes are checked against it)
    Vec6 nuPrev = Vec6::Zero();
    bool havePrev = false;
    double inflow = 0.0, outflow = 0.0;  // m3 since the start
    // Force of the deck water normal to the deck (N, positive down on the deck), the
    // breakwater's (N, positive pushing forward) and the deck flow's normal gravity (m/s2), at
    // the last step.
    double deckLoad = 0.0, breakwaterLoad = 0.0, gn = 0.0;
    double volume() const { return sw.volume(); }
    void save(std::vector<double>& out) const override;
    void load(system::RunStateReader& in) override;
  };

  GreenWaterForce(GreenWaterDeck deck, double rho, double g);
  std::string name() const override { return "green water"; }
  std::string frequencyDomainObstacle() const override {
    return "water on deck is a nonlinear effect the frequency domain cannot see; run the case in "
           "the time domain";
  }
  // The water on deck as the run starts (the deck's initial depth).
  std::unique_ptr<system::ModelData> makeData() const override;
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;
  bool drawsRunState() const override { return true; }
  // The water's surface (greenWaterMeshes) and its volume and deck load in the overlay (with
  // green water shown).
  void draw(const system::DrawContext& ctx, scene::Scene& scene) const override;
  void afterStep(const system::StageContext& ctx, double dt) const override;
  std::vector<std::string> outputNames() const override;
  void outputs(const system::StageContext& ctx, std::vector<double>& values) const override;

  const GreenWaterDeck& deck() const { return m_deck; }
  // The water's resultant on the ship (B, about the origin) at a stage, as evaluate adds it
  // less its mass-matrix part: for a ship at rest, all of it.
  Vec6 restingLoad(const Water& st, const system::ShipKinematics& ship) const;

 private:
  struct Edge {
    int cell = 0;
    double nx = 0.0, ny = 0.0;  // outward normal in the deck plane
    double length = 0.0;        // m
    double x = 0.0, y = 0.0;    // midpoint on the deck edge, B
    int port = -1;              // index of a freeing port here
    double portArea = 0.0;      // its share of the port's area, m2
  };
  void exchange(Water& st, const system::StageContext& ctx, double dt, double gn) const;
  void updateDistribution(Water& st) const;
  Vec3 cellPosition(const Water& st, int k) const;

  GreenWaterDeck m_deck;
  double m_rho, m_g;
  std::vector<Edge> m_edges;
  Water m_start;  // the water as a run starts (what makeData copies)
};

// The water on a deck in the earth frame: a quad at the surface of each cell at least
// `thinnest` deep, one mesh per depth band ("green water < 0.25 m", "0.25-0.5 m", "0.5-1 m",
// "1-2 m", "> 2 m", light to deep blue; empty bands left out), with its pressure on the deck
// rho g_n h (kPa) per face as the scalar "deck pressure".
std::vector<scene::SceneMesh> greenWaterMeshes(const GreenWaterForce& gw,
                                               const GreenWaterForce::Water& st, const Mat3& R_EB,
                                               const Vec3& p_E, double rho, double thinnest = 0.01);

}  // namespace seaway::forces
