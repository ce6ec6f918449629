#pragma once
// Hydrostatics of a ship poised on a static wave: the immersed volume below a long-crested
// sinusoidal wave profile that runs along the ship, and the free-trim GZ curve on it (heave and
// trim balanced for the displacement at each heel). The quantities of the IMO second-generation
// intact stability criteria for pure loss of stability and parametric roll (MSC.1/Circ.1627,
// 2.2 and 2.3: GZ and GM on a wave crest and trough at positions along the hull); the
// hydrostatic pressure under the wave profile, without the Smith effect, as they prescribe.
//
// Axes as in hydrostatics.h: earth-aligned with the origin at the body origin, q = R p; the
// still-water surface is q_z = zw (FloatingPosition's draft), the wave surface
// q_z = zw + (H / 2) cos(2 pi (q_x - crest) / lambda).

#include <vector>

#include "seaway/geometry/hydrostatics.h"
#include "seaway/geometry/mesh.h"

namespace seaway::geometry {

struct StaticWave {
  double length = 0.0;  // lambda (m), > 0
  double height = 0.0;  // H, crest to trough (m), >= 0; 0 is still water
  double crest = 0.0;   // q_x of a crest (m); crest = lambda / 2 puts a trough at the origin
  double elevation(double qx) const;
};

// Volume below the wave surface and its centroid, in the earth-aligned axes: the divergence
// theorem with fields that vanish on the wave surface, so that only the wetted hull counts
// (V = int d n_z dS with d = q_z - surface height; d interpolated linearly over each panel,
// exact for a flat surface, second order in the panel size on a wave).
struct ImmersedVolume {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
};
ImmersedVolume immersedVolume(const Mesh& mesh, const FloatingPosition& position,
                              const StaticWave& wave);

// GZ on the wave at each heel (rad): draft and trim such that rho V = mass and the centroid of
// the immersed volume lies on the earth vertical through G (Newton on the two, finite-difference
// Jacobian, continued from heel to heel), then GZ = y_G - y_B in the earth-aligned axes. cog in
// the body frame. Throws InputError for a non-positive mass or wave length.
std::vector<GzPoint> gzCurveInWave(const Mesh& mesh, double mass, const Vec3& cog,
                                   const std::vector<double>& heels, const StaticWave& wave,
                                   const FloatOptions& options = {});

}  // namespace seaway::geometry
