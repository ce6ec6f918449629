#pragma once
// Hull pressure for structural analysis: a pressure field (a function of the body point) mapped
// onto a structural mesh's grid points and written as the load data set of a finite-element
// model, with the balance check of the mapped load against the field's own resultant.
//
// Mapping: per element, corner pressures for Nastran's PLOAD4 (linear over a triangle,
// bilinear over a quad) by the L2 projection of the field onto the element's shape functions
// (the field integrated on a 4 x 4 subdivision of the element). Since the shape functions sum
// to one and reproduce x, the projection keeps each flat element's force and moment: an
// element the wave surface crosses gets its wet part's load, where corner values of the field
// itself would smear the pressure over the whole element. The mapped
// resultant integrates the corner values as the finite-element model will (three points on a
// triangle, 2 x 2 Gauss points on the bilinear map of a quad: exact for a flat element). The
// field at the grid points themselves is kept for pictures (the VTU).
//
// Files:
// - Nastran bulk data (MSC/NX Nastran Quick Reference Guide, entries GRID, CQUAD4, CTRIA3,
//   PLOAD4): GRID* and PLOAD4* in large-field format (16-character fields, a '*' in column 1
//   of the continuation line), CQUAD4/CTRIA3 in small-field format with property PID 1; load
//   set SID. The elements keep the mesh's vertex order (normal out of the hull, into the
//   water), and PLOAD4's positive pressure acts along the element normal (right-hand rule over
//   G1, G2, G3), so water pressure p is written as -p. Grid and element numbers start at 1;
//   no material or property entries (the structural model has its own), the file is meant
//   for an INCLUDE.
// - VTK XML unstructured grid (.vtu, ASCII): the mesh with the point data "pressure" (Pa).
#include <array>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "seaway/frames.h"
#include "seaway/geometry/mesh.h"

namespace seaway::geometry {

struct MappedPressure {
  std::vector<double> vertexPressure;  // Pa, the field at each vertex, compressive positive
  // Pa, PLOAD4's corner values per element (the fourth zero for a triangle).
  std::vector<std::array<double, 4>> elementPressure;
  // Resultant on the hull of the mapped load, -int p n dA, and its moment about the body
  // origin (N, N m).
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
};

// The field at the vertices and the resultant. Throws InputError for an empty mesh or a field
// value that is not finite.
MappedPressure mapPressure(const Mesh& structure, const std::function<double(const Vec3&)>& field);

// Nastran bulk data of the mapped pressure (see above); `title` goes into the comment lines.
void writeNastranPressure(std::ostream& out, const Mesh& structure, const MappedPressure& mapped,
                          int loadSet, const std::string& title);

// VTK XML unstructured grid with the point data "pressure".
void writeVtuPressure(std::ostream& out, const Mesh& structure, const MappedPressure& mapped);

// A scalar field of a VTU file: one value per point, or per cell.
struct VtuField {
  std::string name;
  std::vector<double> values;
  bool onCells = false;
};
// A VTK XML unstructured grid (ASCII) of triangles and quads with scalar fields. Throws Error
// for a field of the wrong length.
void writeVtu(std::ostream& out, const std::vector<Vec3>& points, const std::vector<Face>& faces,
              const std::vector<VtuField>& fields);

}  // namespace seaway::geometry
