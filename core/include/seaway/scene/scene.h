#pragma once
// Render-neutral scene description: what a picture of a simulation holds (hull panels with a
// scalar such as pressure, the wave surface, appendages, device markers, wake panels, text)
// without any rendering library. seaway::render draws it; other front ends may too.
// Coordinates are in the earth frame E (z up, origin in the mean free surface), in metres.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "seaway/frames.h"
#include "seaway/geometry/mesh.h"

namespace seaway::scene {

// What a mesh stands for; the renderer picks defaults (lighting, fit) by role.
enum class MeshRole { kHull, kWaveSurface, kAppendage, kDevice, kWake };

// Linear RGB colour with components in [0, 1].
struct Colour {
  double r = 0.8;
  double g = 0.8;
  double b = 0.8;
};

// Where the values of a scalar field live.
enum class ScalarLocation { kNone, kVertex, kFace };

// A scalar field on a mesh, in display units (for example pressure in kPa): one value per
// vertex or per face.
struct ScalarField {
  std::string name;  // "pressure"
  std::string unit;  // "kPa"
  ScalarLocation location = ScalarLocation::kNone;
  std::vector<double> values;

  bool empty() const { return location == ScalarLocation::kNone || values.empty(); }
};

// A surface made of triangles and quads (the panel mesh's Face convention).
struct SceneMesh {
  std::string name;
  MeshRole role = MeshRole::kHull;
  std::vector<Vec3> vertices;
  std::vector<geometry::Face> faces;
  ScalarField scalar;  // optional: drawn through the colour map when its name is coloured
  Colour colour;       // used where no scalar is coloured
  double opacity = 1.0;
  bool showEdges = false;

  std::size_t triangleCount() const;
};

// Polylines (a waterline, a trajectory, a rudder stock) drawn with one colour and width.
struct LineSet {
  std::string name;
  std::vector<std::vector<Vec3>> polylines;
  Colour colour{0.1, 0.1, 0.1};
  double width = 2.0;  // pixels
};

// Point markers (a device position, a sensor, the centre of gravity) drawn as spheres.
struct MarkerSet {
  std::string name;
  std::vector<Vec3> points;
  Colour colour{0.9, 0.2, 0.1};
  double size = 8.0;  // pixels
};

// Text at a point of the scene, facing the camera (a scale bar's length, the waves' arrow).
struct Label {
  std::string text;
  Vec3 at = Vec3::Zero();
  Colour colour{0.05, 0.05, 0.05};
};

// Where the camera looks from. Ship axes: x forward, y to port, z up.
enum class CameraPreset {
  kThreeQuarter,  // from ahead, starboard and above
  kBeam,          // from starboard, at the waterline
  kBow,           // from ahead, at the waterline
  kUnderwater,    // from below the starboard bilge, looking up
};

// Colour maps for scalars. kAuto picks kDiverging when the range straddles zero and
// kViridis otherwise.
enum class ColourMap { kAuto, kViridis, kDiverging };

struct ScalarRange {
  double min = 0.0;
  double max = 1.0;
};

struct Scene {
  std::vector<SceneMesh> meshes;
  std::vector<LineSet> lines;
  std::vector<MarkerSet> markers;
  std::vector<Label> labels;
  // A compass in the lower-left corner: the earth x (the initial course) and y axes as the
  // camera sees them, redrawn as the camera moves.
  bool compass = false;
  // Text lines drawn in the top-left corner (time, motions).
  std::vector<std::string> overlay;
  // The state those lines describe (filled by sceneOfRun), so that a front end can write the
  // overlay in its own words and language.
  struct State {
    bool valid = false;
    double time = 0.0;   // s
    double roll = 0.0;   // rad
    double pitch = 0.0;  // rad
    double heave = 0.0;  // m from the calm-water equilibrium
  } state;
  // Title of the colour bar; empty: the coloured scalar's name and unit, "pressure (kPa)".
  std::string colourBarTitle;
  CameraPreset camera = CameraPreset::kThreeQuarter;
  // The box the camera frames; by default the bounds of the hull meshes (all meshes when
  // there is no hull).
  std::optional<geometry::BoundingBox> fitBox;
  // The scalar drawn through the colour map (by name); by default the first mesh scalar.
  std::optional<std::string> colourBy;
  // The colour-map range; by default the range of the coloured values.
  std::optional<ScalarRange> scalarRange;
  ColourMap colourMap = ColourMap::kAuto;
};

// Names as the command line and case files spell them ("three-quarter", "beam", "bow",
// "underwater"). parseCameraPreset throws InputError naming the presets for any other text.
const char* cameraPresetName(CameraPreset preset);
CameraPreset parseCameraPreset(std::string_view text);

// Adds a point (E) to the scene's marker set of that name, made with the colour and size when
// the scene has none of that name yet (one legend entry per set).
void addMarker(Scene& scene, const std::string& set, const Colour& colour, double size,
               const Vec3& point);

// Throws InputError if a face index is out of range, a face has fewer than 3 vertices, the
// scalar has the wrong number of values or a value is not finite, or opacity is outside [0, 1].
void validate(const SceneMesh& mesh);
void validate(const Scene& scene);

// Bounds of all meshes, lines and markers (a zero box when the scene is empty).
geometry::BoundingBox sceneBounds(const Scene& scene);
// The box the camera frames: fitBox, else the hull meshes' bounds, else sceneBounds.
geometry::BoundingBox fitBounds(const Scene& scene);

// The name of the coloured scalar (colourBy, else the first mesh scalar); empty when none.
std::string colouredScalar(const Scene& scene);
// Unit of the coloured scalar (from the first mesh carrying it).
std::string colouredScalarUnit(const Scene& scene);
// scalarRange, else the min and max of the coloured scalar over all meshes (widened when
// all values are equal; symmetric about zero for a diverging map); nullopt when nothing is
// coloured.
std::optional<ScalarRange> effectiveScalarRange(const Scene& scene);
// The colour map used: colourMap, with kAuto resolved against scalarRange or the data range.
ColourMap effectiveColourMap(const Scene& scene);

}  // namespace seaway::scene
