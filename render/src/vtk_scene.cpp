#include "vtk_scene.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace seaway::render::detail {

namespace {

// Float points from Vec3s.
vtkSmartPointer<vtkPoints> makePoints(const std::vector<Vec3>& vertices) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(vertices.size()));
  float* p = static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0);
  for (const Vec3& v : vertices) {
    *p++ = static_cast<float>(v.x());
    *p++ = static_cast<float>(v.y());
    *p++ = static_cast<float>(v.z());
  }
  return points;
}

// A cell array from offsets and connectivity built by fill(offsets, connectivity).
template <class Fill>
vtkSmartPointer<vtkCellArray> makeCells(vtkIdType cells, vtkIdType indices, Fill&& fill) {
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(cells + 1);
  connectivity->SetNumberOfValues(indices);
  fill(offsets->GetPointer(0), connectivity->GetPointer(0));
  auto array = vtkSmartPointer<vtkCellArray>::New();
  array->SetData(offsets, connectivity);
  return array;
}

// Colour-map control points (position in [0, 1], r, g, b).
using ControlPoint = std::array<double, 4>;

// Matplotlib's viridis (van der Walt and Smith, 2015) sampled at ninths.
constexpr std::array<ControlPoint, 9> kViridis{{
    {0.000, 0.267004, 0.004874, 0.329415},
    {0.125, 0.282623, 0.140926, 0.457517},
    {0.250, 0.229739, 0.322361, 0.545706},
    {0.375, 0.172719, 0.448791, 0.557885},
    {0.500, 0.127568, 0.566949, 0.550556},
    {0.625, 0.157851, 0.683765, 0.501686},
    {0.750, 0.369214, 0.788888, 0.382914},
    {0.875, 0.678489, 0.863742, 0.189503},
    {1.000, 0.993248, 0.906157, 0.143936},
}};

// Moreland's cool-warm diverging map (Moreland, 2009, "Diverging color maps for scientific
// visualization"), sampled at eighths.
constexpr std::array<ControlPoint, 9> kCoolWarm{{
    {0.000, 0.229806, 0.298718, 0.753683},
    {0.125, 0.348832, 0.465768, 0.888926},
    {0.250, 0.484199, 0.614863, 0.973670},
    {0.375, 0.628634, 0.736291, 0.999820},
    {0.500, 0.865003, 0.865003, 0.865003},
    {0.625, 0.960587, 0.725530, 0.610070},
    {0.750, 0.958716, 0.570062, 0.451545},
    {0.875, 0.869012, 0.387246, 0.292451},
    {1.000, 0.705673, 0.015556, 0.150233},
}};

// Linear interpolation of control points at t in [0, 1].
std::array<double, 3> sample(const std::array<ControlPoint, 9>& map, double t) {
  std::size_t k = 1;
  while (k + 1 < map.size() && map[k][0] < t)
    ++k;
  const ControlPoint& a = map[k - 1];
  const ControlPoint& b = map[k];
  const double s = std::clamp((t - a[0]) / (b[0] - a[0]), 0.0, 1.0);
  return {a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]), a[3] + s * (b[3] - a[3])};
}

}  // namespace

void fillPolyData(const scene::SceneMesh& mesh, const std::string& colouredName,
                  vtkPolyData* data) {
  data->Initialize();
  data->SetPoints(makePoints(mesh.vertices));
  // Faces: 3 or 4 point ids each.
  vtkIdType indices = 0;
  for (const geometry::Face& f : mesh.faces)
    indices += f.size();
  data->SetPolys(makeCells(static_cast<vtkIdType>(mesh.faces.size()), indices,
                           [&](vtkIdType* offsets, vtkIdType* connectivity) {
                             vtkIdType at = 0;
                             *offsets++ = 0;
                             for (const geometry::Face& f : mesh.faces) {
                               for (int k = 0; k < f.size(); ++k) {
                                 connectivity[at++] = f.v[static_cast<std::size_t>(k)];
                               }
                               *offsets++ = at;
                             }
                           }));
  // The coloured scalar, where the mesh carries it.
  if (mesh.scalar.empty() || colouredName.empty() || mesh.scalar.name != colouredName)
    return;
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName(mesh.scalar.name.c_str());
  values->SetNumberOfValues(static_cast<vtkIdType>(mesh.scalar.values.size()));
  for (std::size_t i = 0; i < mesh.scalar.values.size(); ++i) {
    values->SetValue(static_cast<vtkIdType>(i), static_cast<float>(mesh.scalar.values[i]));
  }
  if (mesh.scalar.location == scene::ScalarLocation::kVertex) {
    data->GetPointData()->SetScalars(values);
  } else {
    data->GetCellData()->SetScalars(values);
  }
}

vtkSmartPointer<vtkPolyData> linesPolyData(const scene::LineSet& lines) {
  std::vector<Vec3> points;
  vtkIdType cells = 0;
  for (const auto& line : lines.polylines) {
    if (line.size() < 2)
      continue;
    points.insert(points.end(), line.begin(), line.end());
    ++cells;
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(makePoints(points));
  data->SetLines(makeCells(cells, static_cast<vtkIdType>(points.size()),
                           [&](vtkIdType* offsets, vtkIdType* connectivity) {
                             vtkIdType at = 0;
                             *offsets++ = 0;
                             for (const auto& line : lines.polylines) {
                               if (line.size() < 2)
                                 continue;
                               for (std::size_t k = 0; k < line.size(); ++k) {
                                 connectivity[at] = at;
                                 ++at;
                               }
                               *offsets++ = at;
                             }
                           }));
  return data;
}

vtkSmartPointer<vtkPolyData> markersPolyData(const scene::MarkerSet& markers) {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(makePoints(markers.points));
  const auto n = static_cast<vtkIdType>(markers.points.size());
  data->SetVerts(makeCells(n, n, [&](vtkIdType* offsets, vtkIdType* connectivity) {
    for (vtkIdType i = 0; i < n; ++i) {
      offsets[i] = i;
      connectivity[i] = i;
    }
    offsets[n] = n;
  }));
  return data;
}

std::array<double, 3> colourMapColour(scene::ColourMap map, double t) {
  return sample(map == scene::ColourMap::kDiverging ? kCoolWarm : kViridis,
                std::clamp(t, 0.0, 1.0));
}

void fillLookupTable(scene::ColourMap map, vtkLookupTable* table) {
  const auto& points = map == scene::ColourMap::kDiverging ? kCoolWarm : kViridis;
  constexpr int kEntries = 256;
  table->SetNumberOfTableValues(kEntries);
  for (int i = 0; i < kEntries; ++i) {
    const auto c = sample(points, static_cast<double>(i) / (kEntries - 1));
    table->SetTableValue(i, c[0], c[1], c[2], 1.0);
  }
  table->Modified();
}

Ticks niceTicks(const scene::ScalarRange& range, bool widen) {
  const double span = std::max(range.max - range.min, 1e-12);
  // The smallest round step giving at most 6 intervals.
  constexpr double kMaxIntervals = 6.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(span / kMaxIntervals)));
  double step = 10.0 * magnitude;
  for (double f : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (f * magnitude * kMaxIntervals >= span * (1.0 - 1e-9)) {
      step = f * magnitude;
      break;
    }
  }
  Ticks ticks;
  ticks.range = range;
  ticks.step = step;
  if (widen) {
    ticks.range.min = std::floor(range.min / step + 1e-9) * step;
    ticks.range.max = std::ceil(range.max / step - 1e-9) * step;
    ticks.labels = static_cast<int>(std::lround((ticks.range.max - ticks.range.min) / step)) + 1;
    ticks.first = ticks.range.min;
  } else {
    // A fixed range keeps its ends; the labels sit at the round values inside it.
    ticks.first = std::ceil(range.min / step - 1e-9) * step;
    ticks.labels = static_cast<int>(std::floor((range.max - ticks.first) / step + 1e-9)) + 1;
  }
  // Decimals: enough for the step (2.5 needs one more than 2).
  int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  const double scaled = step * std::pow(10.0, decimals);
  if (std::abs(scaled - std::round(scaled)) > 1e-6)
    ++decimals;
  ticks.decimals = std::min(decimals, 6);
  return ticks;
}

std::vector<Vec3> fitPoints(const scene::Scene& scene) {
  std::vector<Vec3> points;
  if (scene.fitBox) {
    const geometry::BoundingBox& b = *scene.fitBox;
    for (int k = 0; k < 8; ++k) {
      points.emplace_back((k & 1) ? b.max.x() : b.min.x(), (k & 2) ? b.max.y() : b.min.y(),
                          (k & 4) ? b.max.z() : b.min.z());
    }
    return points;
  }
  for (const scene::SceneMesh& m : scene.meshes) {
    if (m.role == scene::MeshRole::kHull)
      points.insert(points.end(), m.vertices.begin(), m.vertices.end());
  }
  if (points.empty()) {
    for (const scene::SceneMesh& m : scene.meshes)
      points.insert(points.end(), m.vertices.begin(), m.vertices.end());
  }
  return points;
}

void placeCamera(vtkCamera* camera, const geometry::BoundingBox& box,
                 const std::vector<Vec3>& points, scene::CameraPreset preset, double aspect,
                 const Reserved& reserved) {
  // Direction from the box centre to the camera.
  Vec3 toCamera;
  switch (preset) {
    case scene::CameraPreset::kBeam:
      toCamera = Vec3(0.0, -1.0, 0.0);
      break;
    case scene::CameraPreset::kBow:
      toCamera = Vec3(1.0, 0.0, 0.0);
      break;
    case scene::CameraPreset::kUnderwater:
      toCamera = Vec3(0.55, -1.0, -0.6);
      break;
    case scene::CameraPreset::kThreeQuarter:
    default:
      toCamera = Vec3(0.9, -1.2, 0.55);
      break;
  }
  toCamera.normalize();
  const Vec3 forward = -toCamera;
  const Vec3 right = forward.cross(Vec3::UnitZ()).normalized();
  const Vec3 up = right.cross(forward);

  // Level views of a floating body look from the waterline, so the water is seen edge-on, and
  // project in parallel, as a profile or body plan; the others are in perspective.
  Vec3 centre = box.centre();
  const bool level = preset == scene::CameraPreset::kBeam || preset == scene::CameraPreset::kBow;
  if (level && box.min.z() < 0.0 && box.max.z() > 0.0) {
    centre.z() = 0.0;
  }
  constexpr double kViewAngleDeg = 30.0;
  constexpr double kMargin = 1.06;
  const double freeV = 1.0 - reserved.top;
  const double freeH = aspect * (1.0 - reserved.right);
  const double tanHalf = std::tan(deg2rad(kViewAngleDeg) / 2.0);
  double distance = 1e-3;
  double halfHeight = 1e-3;
  double nearest = 0.0;
  for (const Vec3& p : points) {
    const Vec3 d = p - centre;
    const double depth = d.dot(toCamera);
    const double across = std::max(std::abs(d.dot(right)) / freeH, std::abs(d.dot(up)) / freeV);
    // Perspective: the distance at which the point is inside the frustum's free part.
    distance = std::max(distance, depth + across / tanHalf);
    // Parallel: the half height of the view that holds the point.
    halfHeight = std::max(halfHeight, across);
    nearest = std::max(nearest, depth);
  }
  camera->SetParallelProjection(level);
  if (level) {
    halfHeight *= kMargin;
    camera->SetParallelScale(halfHeight);
    distance = nearest + 2.0 * halfHeight;
  } else {
    distance *= kMargin;
  }

  const Vec3 eye = centre + distance * toCamera;
  camera->SetViewAngle(kViewAngleDeg);
  camera->SetFocalPoint(centre.x(), centre.y(), centre.z());
  camera->SetPosition(eye.x(), eye.y(), eye.z());
  camera->SetViewUp(up.x(), up.y(), up.z());
  // Shifts the picture left and down, off the reserved bands (viewport coordinates [-1, 1]).
  camera->SetWindowCenter(reserved.right, reserved.top);
}

}  // namespace seaway::render::detail
