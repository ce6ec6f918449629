// Hull pressure mapped onto a structural mesh and written as Nastran bulk data or VTK XML
// (fe_export.h).
#include "seaway/geometry/fe_export.h"

#include <array>
#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

#include "seaway/error.h"

namespace seaway::geometry {
namespace {

// A real in a 16-character Nastran field: 9 decimals in E notation ("-1.234567890E+05").
std::string field16(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%16.9E", v);
  return buf;
}

std::string int16(long long v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%16lld", v);
  return buf;
}

std::string int8(long long v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%8lld", v);
  return buf;
}

// Points of a rule over the element with its shape functions and area vectors there (n dA,
// summing to the element's area vector when flat): an m x m subdivision with 2 x 2 Gauss points
// per cell on a quad's bilinear map, m^2 similar triangles with their edge-midpoint rule on a
// triangle. m = 1 is exact for the load of a pressure interpolated from the corners (p r is
// quadratic on a triangle, bicubic at most on a flat quad).
template <class Add>
void elementRule(const Vec3 v[4], int n, int m, Add&& add) {
  if (n == 4) {
    const double g = 0.5 / std::sqrt(3.0);
    const double at[2] = {0.5 - g, 0.5 + g};
    for (int a = 0; a < m; ++a) {
      for (int b = 0; b < m; ++b) {
        for (double ou : at) {
          for (double ow : at) {
            const double u = (a + ou) / m, w = (b + ow) / m;
            const double sh[4] = {(1 - u) * (1 - w), u * (1 - w), u * w, (1 - u) * w};
            Vec3 x = Vec3::Zero();
            for (int k = 0; k < 4; ++k)
              x += sh[k] * v[k];
            const Vec3 du = (1 - w) * (v[1] - v[0]) + w * (v[2] - v[3]);
            const Vec3 dw = (1 - u) * (v[3] - v[0]) + u * (v[2] - v[1]);
            add(x, sh, Vec3(du.cross(dw) / (4.0 * m * m)));
          }
        }
      }
    }
    return;
  }
  const Vec3 dA = 0.5 * (v[1] - v[0]).cross(v[2] - v[0]) / (3.0 * m * m);
  // A sub-triangle by the barycentric coordinates of its corners; its edge midpoints.
  auto tri = [&](const Vec3& l0, const Vec3& l1, const Vec3& l2) {
    for (const Vec3& l : {Vec3(0.5 * (l0 + l1)), Vec3(0.5 * (l1 + l2)), Vec3(0.5 * (l2 + l0))}) {
      const double sh[4] = {l[0], l[1], l[2], 0.0};
      add(Vec3(l[0] * v[0] + l[1] * v[1] + l[2] * v[2]), sh, dA);
    }
  };
  // Lattice point (a, b): barycentric (1 - (a + b)/m, a/m, b/m).
  auto lat = [&](int a, int b) {
    return Vec3(1.0 - double(a + b) / m, double(a) / m, double(b) / m);
  };
  for (int i = 0; i < m; ++i) {
    for (int j = 0; i + j < m; ++j) {
      tri(lat(i, j), lat(i + 1, j), lat(i, j + 1));
      if (i + j + 1 < m)
        tri(lat(i + 1, j), lat(i + 1, j + 1), lat(i, j + 1));
    }
  }
}

// The subdivision the field is projected with: the field's kink at the wave surface resolved to
// a quarter element.
constexpr int kProjectionCells = 4;

}  // namespace

MappedPressure mapPressure(const Mesh& structure, const std::function<double(const Vec3&)>& field) {
  if (structure.empty())
    throw InputError("the structural mesh has no elements", "", 0, "structure");
  MappedPressure out;
  out.vertexPressure.reserve(structure.vertexCount());
  for (const Vec3& v : structure.vertices()) {
    const double p = field(v);
    if (!std::isfinite(p))
      throw InputError("the pressure is not finite at a grid point of the structural mesh", "", 0,
                       "structure");
    out.vertexPressure.push_back(p);
  }
  const auto& vs = structure.vertices();
  out.elementPressure.reserve(structure.faceCount());
  for (const Face& f : structure.faces()) {
    const int n = f.size();
    Vec3 v[4];
    for (int k = 0; k < n; ++k)
      v[k] = vs[static_cast<std::size_t>(f.v[static_cast<std::size_t>(k)])];
    // The L2 projection of the field onto the element's shape functions: M P = b with
    // M = int N N^T dA and b = int N p dA.
    Eigen::Matrix4d mass = Eigen::Matrix4d::Zero();
    Eigen::Vector4d load = Eigen::Vector4d::Zero();
    elementRule(v, n, kProjectionCells, [&](const Vec3& x, const double sh[4], const Vec3& dA) {
      const double w = dA.norm();
      const double p = field(x);
      if (!std::isfinite(p))
        throw InputError("the pressure is not finite on an element of the structural mesh", "", 0,
                         "structure");
      for (int i = 0; i < n; ++i) {
        load[i] += w * sh[i] * p;
        for (int j = 0; j < n; ++j)
          mass(i, j) += w * sh[i] * sh[j];
      }
    });
    std::array<double, 4> corner{0.0, 0.0, 0.0, 0.0};
    if (mass.topLeftCorner(n, n).trace() > 0.0) {
      const Eigen::VectorXd c = mass.topLeftCorner(n, n).ldlt().solve(load.head(n)).eval();
      for (int k = 0; k < n; ++k)
        corner[static_cast<std::size_t>(k)] = c[k];
    }
    out.elementPressure.push_back(corner);
    // The load the finite-element model sees: the corner values interpolated, -p n dA.
    elementRule(v, n, 1, [&](const Vec3& x, const double sh[4], const Vec3& dA) {
      double p = 0.0;
      for (int k = 0; k < n; ++k)
        p += sh[k] * corner[static_cast<std::size_t>(k)];
      const Vec3 onHull = -p * dA;
      out.force += onHull;
      out.moment += x.cross(onHull);
    });
  }
  return out;
}

void writeNastranPressure(std::ostream& out, const Mesh& structure, const MappedPressure& mapped,
                          int loadSet, const std::string& title) {
  if (mapped.vertexPressure.size() != structure.vertexCount() ||
      mapped.elementPressure.size() != structure.faceCount())
    throw Error("writeNastranPressure: the pressure is not of this mesh");
  out << "$ Seaway: hull pressure load set " << loadSet << "\n$ " << title << '\n'
      << "$ " << structure.vertexCount() << " grid points, " << structure.faceCount()
      << " elements (PID 1); PLOAD4 pressures in Pa, positive along the element normal\n"
      << "$ (the water's pressure on the hull is negative: the normals point into the water).\n"
      << "$ Resultant of the load on the hull (N, N m about the origin):\n"
      << "$   force  " << field16(mapped.force.x()) << field16(mapped.force.y())
      << field16(mapped.force.z()) << "\n$   moment " << field16(mapped.moment.x())
      << field16(mapped.moment.y()) << field16(mapped.moment.z()) << '\n';
  const auto& vs = structure.vertices();
  for (std::size_t i = 0; i < vs.size(); ++i) {
    out << "GRID*   " << int16(static_cast<long long>(i) + 1) << std::string(16, ' ')
        << field16(vs[i].x()) << field16(vs[i].y()) << "\n*       " << field16(vs[i].z()) << '\n';
  }
  const auto& fs = structure.faces();
  for (std::size_t e = 0; e < fs.size(); ++e) {
    const Face& f = fs[e];
    out << (f.isQuad() ? "CQUAD4  " : "CTRIA3  ") << int8(static_cast<long long>(e) + 1) << int8(1);
    for (int k = 0; k < f.size(); ++k)
      out << int8(f.v[static_cast<std::size_t>(k)] + 1LL);
    out << '\n';
  }
  for (std::size_t e = 0; e < fs.size(); ++e) {
    const Face& f = fs[e];
    double p[4] = {0.0, 0.0, 0.0, 0.0};
    for (int k = 0; k < f.size(); ++k)
      p[k] = -mapped.elementPressure[e][static_cast<std::size_t>(k)];
    out << "PLOAD4* " << int16(loadSet) << int16(static_cast<long long>(e) + 1) << field16(p[0])
        << field16(p[1]) << "\n*       " << field16(p[2]);
    if (f.isQuad())
      out << field16(p[3]);
    out << '\n';
  }
  out << "$ end of the load set\n";
}

void writeVtuPressure(std::ostream& out, const Mesh& structure, const MappedPressure& mapped) {
  if (mapped.vertexPressure.size() != structure.vertexCount())
    throw Error("writeVtuPressure: the pressure is not of this mesh");
  writeVtu(out, structure.vertices(), structure.faces(), {{"pressure", mapped.vertexPressure}});
}

void writeVtu(std::ostream& out, const std::vector<Vec3>& points, const std::vector<Face>& faces,
              const std::vector<VtuField>& fields) {
  for (const VtuField& f : fields)
    if (f.values.size() != (f.onCells ? faces.size() : points.size()))
      throw Error("writeVtu: the field " + f.name + " has the wrong length");
  char buf[96];
  auto data = [&](bool cells) {
    const char* tag = cells ? "CellData" : "PointData";
    bool open = false;
    for (const VtuField& f : fields) {
      if (f.onCells != cells)
        continue;
      if (!open) {
        out << "<" << tag << " Scalars=\"" << f.name << "\">\n";
        open = true;
      }
      out << "<DataArray type=\"Float64\" Name=\"" << f.name << "\" format=\"ascii\">\n";
      for (double v : f.values) {
        std::snprintf(buf, sizeof buf, "%.10g\n", v);
        out << buf;
      }
      out << "</DataArray>\n";
    }
    if (open)
      out << "</" << tag << ">\n";
  };
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\""
      << faces.size() << "\">\n";
  data(false);
  data(true);
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& v : points) {
    std::snprintf(buf, sizeof buf, "%.10g %.10g %.10g\n", v.x(), v.y(), v.z());
    out << buf;
  }
  out << "</DataArray>\n</Points>\n<Cells>\n"
      << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const Face& f : faces) {
    for (int k = 0; k < f.size(); ++k)
      out << (k ? " " : "") << f.v[static_cast<std::size_t>(k)];
    out << '\n';
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  long long offset = 0;
  for (const Face& f : faces) {
    offset += f.size();
    out << offset << '\n';
  }
  // VTK cell types: 5 triangle, 9 quad.
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (const Face& f : faces)
    out << (f.isQuad() ? 9 : 5) << '\n';
  out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace seaway::geometry
