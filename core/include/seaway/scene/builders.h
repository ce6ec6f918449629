#pragma once
// Helpers that build scene parts from the core's data: a hull coloured with hydrostatic
// pressure, and a wave surface patch sampled from an elevation function.

#include <functional>

#include "seaway/frames.h"
#include "seaway/geometry/mesh.h"
#include "seaway/scene/scene.h"

namespace seaway::scene {

// The hull (vertices in the earth frame) with the hydrostatic pressure p = -rho g z below the
// mean free surface z = 0 and p = 0 above, per vertex, in kPa. Faces that cross z = 0 are
// split there (new vertices on the waterline are shared between neighbouring faces), so the
// zero contour of the interpolated field is the waterline itself.
// Throws InputError if rho or g is not positive.
SceneMesh hullWithHydrostaticPressure(const geometry::Mesh& hull_E, double rho = kRhoSeaWater,
                                      double g = kGravity);

// A rectangle of the horizontal plane.
struct Rect {
  double xMin = -1.0;
  double xMax = 1.0;
  double yMin = -1.0;
  double yMax = 1.0;
};

// A wave surface patch z = eta(x, y) over rect, sampled on an nx by ny grid of quads, with
// the elevation (m) as a per-vertex scalar named "elevation". Sea blue, 60 % opaque.
// Throws InputError if the rectangle is empty, nx or ny is below 1 or eta is not finite.
SceneMesh waveSurfacePatch(const std::function<double(double x, double y)>& eta, const Rect& rect,
                           int nx, int ny);

// The rectangle around a box's horizontal extent, grown by margin times its larger side.
Rect surroundingRect(const geometry::BoundingBox& box, double margin = 0.25);

// Extends a wave surface patch of nx x ny cells (waveSurfacePatch's) with `rings` rings of
// calm sea (z = 0) out to `factor` times its size, the rings growing geometrically and sharing
// the patch's edge vertices (no seam): the sea reaches the horizon in the beam and bow views.
void extendToHorizon(SceneMesh& patch, int nx, int ny, double factor, int rings = 8);

// The waterline z = 0 of a pressure-coloured hull: the polylines where the hull crosses the
// mean free surface (segments of faces with vertices on z = 0).
LineSet waterline(const SceneMesh& hull, double tolerance = 1e-9);

}  // namespace seaway::scene
