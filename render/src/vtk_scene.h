#pragma once
// Conversions from the render-neutral scene to VTK data: polydata for meshes, lines and
// markers, colour maps, and the camera for a preset.

#include <vtkCamera.h>
#include <vtkLookupTable.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

#include "seaway/scene/scene.h"

namespace seaway::render::detail {

// Fills data with the mesh's points, faces (triangles and quads) and, when the mesh carries
// the scalar named colouredName, that scalar as point or cell scalars.
void fillPolyData(const scene::SceneMesh& mesh, const std::string& colouredName, vtkPolyData* data);

// Polylines as VTK lines; markers as vertices.
vtkSmartPointer<vtkPolyData> linesPolyData(const scene::LineSet& lines);
vtkSmartPointer<vtkPolyData> markersPolyData(const scene::MarkerSet& markers);

// A resolved colour map's colour (RGB in 0..1) at t in 0..1.
std::array<double, 3> colourMapColour(scene::ColourMap map, double t);

// A 256-entry lookup table for a resolved colour map (not kAuto).
void fillLookupTable(scene::ColourMap map, vtkLookupTable* table);

// Colour-bar ticks: a range, its label count and the decimals of the labels.
struct Ticks {
  scene::ScalarRange range;
  int labels = 5;
  int decimals = 0;
  double first = 0.0;  // the first label's value
  double step = 0.0;   // between labels (0: labels at even positions over the range)
};

// Ticks at round steps (1, 2, 2.5 or 5 times a power of ten, at most 6 intervals). With
// widen, the range grows outwards to whole steps (an automatic range: 0..108 becomes 0..120
// by 20); without, it is kept and labelled at the round values inside it (0..118.8 by 20:
// 0, 20, ..., 100).
Ticks niceTicks(const scene::ScalarRange& range, bool widen);

// Screen space kept free for the colour bar (right) and the text overlay (top), as fractions
// of the width and height.
struct Reserved {
  double right = 0.0;
  double top = 0.0;
};

// The points the camera must keep in view: the corners of the scene's fitBox when it has one,
// else the vertices of its hull meshes (of all meshes when there is no hull).
std::vector<Vec3> fitPoints(const scene::Scene& scene);

// Points the camera at the centre of box from the preset's direction, at the distance where
// all points lie in the part of the view not reserved, for a view of width / height aspect.
// The beam and bow views look level from the waterline z = 0 when the box crosses it, in
// parallel projection.
void placeCamera(vtkCamera* camera, const geometry::BoundingBox& box,
                 const std::vector<Vec3>& points, scene::CameraPreset preset, double aspect,
                 const Reserved& reserved);

}  // namespace seaway::render::detail
