#pragma once
// Still-water and quasi-static wave hull-girder loads (the naval architect's longitudinal
// strength calculation): the ship balanced on a static wave (or in still water) in heave and
// trim with a mass distribution, then at each station the vertical shear force and bending
// moment from the forces on the part of the ship aft of the cut: the hydrostatic pressure on
// the hull's wetted skin aft of it (rho g times the depth below the local wave surface, the
// quasi-static wave of wave_hydrostatics.h, no Smith effect) and the weight of the mass items
// aft of it. Body axes; the cut is the plane x = x_s; the moments are about the point
// (x_s, 0, z_na) on the neutral axis, so the hull's end pressures (axial forces below or above
// the neutral axis) are in them.
//
//   shear(x_s)  = weight aft - vertical pressure force aft (N): positive when the part aft of
//                 the cut is the heavier;
//   moment(x_s) = - (moment of the forces aft about the cut's point)_y (N m): hogging positive.
// Both vanish past the ends when the ship is balanced (a closure check of the calculation).

#include <string>
#include <vector>

#include "seaway/geometry/hydrostatics.h"
#include "seaway/geometry/mesh.h"
#include "seaway/geometry/wave_hydrostatics.h"

namespace seaway::geometry {

// A mass spread over [xAft, xFore] along the ship (a point mass where they are equal), with
// its centre at (y, z) across. Its density per metre is linear along the span,
// (mass / span) (1 + slope (2 (x - x_mid) / span)), slope in [-1, 1]: 0 spreads it evenly, 1
// is a triangle rising to the fore end (a segment of a weight curve).
struct MassItem {
  std::string name;
  double mass = 0.0;  // kg
  double xAft = 0.0, xFore = 0.0;
  double y = 0.0, z = 0.0;
  double slope = 0.0;
  // Radius of gyration of each section about the item's own axis (m): its roll inertia
  // (hydro/section_loads.h); the static loads do not depend on it.
  double rollRadius = 0.0;
  // Mass and first moment along x of the part aft of x (kg, kg m).
  void aftOf(double x, double& massAft, double& momentAft) const;
  double centreX() const;
};

struct StationLoad {
  double x = 0.0;
  double shear = 0.0;   // N
  double moment = 0.0;  // N m, hogging positive
};

// The hydrostatic pressure on the hull at a pose on a static wave (or in still water): rho g
// times the depth below the local wave surface, zero above it.
struct HullPressure {
  Mat3 R = Mat3::Identity();  // earth-aligned axes from body axes, q = R p
  double zw = 0.0;            // the still-water surface at q_z = zw
  StaticWave wave;
  double rhoG = 0.0;
  // Height of the body point p above the local wave surface (m, negative below it).
  double height(const Vec3& p) const;
  // Pressure at p (Pa, >= 0).
  double at(const Vec3& p) const;
};

struct GirderLoads {
  FloatingPosition position;  // the balance found (heel 0)
  HullPressure pressure;      // the pressure on the hull there
  double mass = 0.0;          // of the items, kg
  Vec3 cog = Vec3::Zero();    // of the items, body frame
  std::vector<StationLoad> stations;
  // Shear and moment past the fore end (ideally zero), and their largest values over the
  // stations, for the closure check.
  double endShear = 0.0, endMoment = 0.0;
  // The pressure's resultant on the whole hull, -int p n dA (body frame, N), and its moment
  // about the body origin (N m), from the same clipped integration. On a wave it has a
  // horizontal part (the wave's slope under the hull) that the static balance, free in heave
  // and trim only, leaves as it is.
  Vec3 pressureForce = Vec3::Zero();
  Vec3 pressureMoment = Vec3::Zero();
};

// The hull's surface cut by the planes x = cuts[k] (ascending) into slabs: slab 0 aft of the
// first plane, slab k between planes k - 1 and k, the last fore of the last plane; each a
// triangle mesh (quads split), the slabs together the whole surface.
// Vertices within 1e-9 of the hull's size are one (the slabs share their cut corners).
std::vector<Mesh> slabsAlongX(const Mesh& hull, const std::vector<double>& cuts);
// The slabs joined into one mesh of the same triangles and vertices (the hull cut at the
// planes: its pressure integrated slab by slab sums to its pressure integrated whole).
Mesh joinSlabs(const std::vector<Mesh>& slabs);

// Throws InputError for no items, a non-positive total mass, an item with a negative mass or
// its span reversed, or a ship that does not float balanced on the wave.
GirderLoads quasiStaticGirderLoads(const Mesh& hull, const std::vector<MassItem>& items,
                                   const std::vector<double>& stations, double neutralAxisZ,
                                   const StaticWave& wave, const FloatOptions& options = {});

}  // namespace seaway::geometry
