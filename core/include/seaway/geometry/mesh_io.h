#pragma once
// Mesh files: import through assimp (STL ascii and binary, OBJ, PLY, glTF and anything else
// assimp reads) into the body frame, and simple writers for STL (binary), OBJ and PLY (ascii).
//
// Sample hulls (resources/hulls, see its README):
//   kcs_model_mm.stl  KCS model 1:37.89 in millimetres, x from the AP forward, y to port, z up.
//     Full scale: scale = 37.89 / 1000. Measured: x from -8.05 m (transom) to 235.97 m (bulb),
//     y within +-16.10 m (B = 32.2 m), z from -12.69 m to 11.43 m. z = 0 is the design
//     waterline at midship (x = 115 m, where the keel is at z = -10.8 m), but the hull is
//     pitched bow up by 1.0 deg about that point: the keel line rises 0.01739 m per metre, at
//     z = -12.8 m at the AP and -8.8 m at the FP. Rotated by atan(0.01739) = 0.996 deg (bow
//     down) about (115, 0, 0) it sits at even keel on T = 10.79 m with 51,914 m3 below z = 0
//     (quoted: 52,030 m3). Besides the deck and transom openings its 14 surface patches were
//     meshed separately with non-matching seams (1988 open edges in 14 loops; welding does not
//     close them), which the flux volume (MeshDiagnosis::openVolume) does not mind.

#include <optional>
#include <string>

#include "seaway/frames.h"
#include "seaway/geometry/mesh.h"

namespace seaway::geometry {

struct ImportOptions {
  // File units to metres (0.001 for millimetres; times the model scale for a model file).
  double scale = 1.0;
  // A point in the file's scaled coordinates that becomes the body origin.
  Vec3 origin = Vec3::Zero();
  // Body axes from file axes: p_body = axes * (scale * p_file - origin). A signed permutation
  // (see parseAxes) or any rotation; a mirror (negative determinant) keeps the normals
  // outward by reversing the faces.
  Mat3 axes = Mat3::Identity();
  // After the mapping, shift x and y so that the bounding box is centred on the origin.
  bool centreXY = false;
  // After the mapping, shift z so that the lowest point is at z = -draft (a file with z = 0
  // at the keel gets its waterline at z = 0).
  std::optional<double> draft;
};

// Parses an axis mapping such as "x,y,z", "-x,y,z" or "x,-z,y": the file coordinate (with
// its sign) that becomes body x, y and z. Throws InputError (key "axes") unless each of x, y,
// z appears exactly once.
Mat3 parseAxes(const std::string& spec);

// Imports a mesh file: identical vertices joined, quads kept where the file has them (larger
// polygons split into fans of triangles, points and lines ignored), all meshes of the scene
// with their node transforms. Throws InputError naming the file for a missing or empty file,
// an unknown format, a binary STL shorter than its triangle count says, NaN or Inf vertices,
// a file with no faces, or scale <= 0 (key "scale").
Mesh importMesh(const std::string& path, const ImportOptions& options = {});

// Writes a mesh chosen by the extension: .stl (binary, quads split into triangles), .obj or
// .ply (ascii, quads kept). Throws InputError naming the file for another extension or when
// the file cannot be written.
void writeMesh(const Mesh& mesh, const std::string& path);

}  // namespace seaway::geometry
