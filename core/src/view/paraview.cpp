#include "seaway/view/paraview.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "seaway/atomic_file.h"
#include "seaway/error.h"
#include "seaway/geometry/fe_export.h"

namespace seaway::view {
namespace {

// A file-name part from a mesh name: letters, digits, '-' and '_' kept, the rest '_'.
std::string fileToken(const std::string& name) {
  std::string out;
  for (char ch : name)
    out += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' ? ch : '_';
  return out.empty() ? std::string("mesh") : out;
}

// The XML attribute value of a name (the characters XML reserves escaped).
std::string xmlText(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

}  // namespace

ParaviewSeries::ParaviewSeries(const std::string& folder, const std::string& name,
                               const std::string& key)
    : m_folder(folder), m_name(fileToken(name)) {
  std::error_code ec;
  if (std::filesystem::exists(folder, ec) && !std::filesystem::is_directory(folder, ec))
    throw InputError("is a file, not a folder", folder, 0, key);
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder))
    throw InputError("cannot create the folder (" + ec.message() + ")", folder, 0, key);
  m_collection = (std::filesystem::path(folder) / (m_name + ".pvd")).string();
}

void ParaviewSeries::add(double t, const scene::Scene& s) {
  char index[32];
  std::snprintf(index, sizeof index, "%06d", m_frames);
  for (std::size_t k = 0; k < s.meshes.size(); ++k) {
    const scene::SceneMesh& mesh = s.meshes[k];
    if (mesh.faces.empty())
      continue;
    std::vector<geometry::VtuField> fields;
    if (!mesh.scalar.empty()) {
      const bool onCells = mesh.scalar.location == scene::ScalarLocation::kFace;
      const std::string unit = mesh.scalar.unit.empty() ? "" : "_" + mesh.scalar.unit;
      fields.push_back({fileToken(mesh.scalar.name + unit), mesh.scalar.values, onCells});
    }
    if (mesh.role == scene::MeshRole::kWaveSurface) {
      geometry::VtuField elevation{"elevation_m", {}, false};
      for (const Vec3& v : mesh.vertices)
        elevation.values.push_back(v.z());
      fields.push_back(std::move(elevation));
    }
    const std::string file =
        m_name + "_" + std::to_string(k) + "_" + fileToken(mesh.name) + "_" + index + ".vtu";
    AtomicFile out(std::filesystem::path(m_folder) / file);
    geometry::writeVtu(out.stream(), mesh.vertices, mesh.faces, fields);
    out.commit();
    m_entries.push_back({t, static_cast<int>(k), file, mesh.name});
  }
  ++m_frames;
  // The collection so far.
  AtomicFile pvd(m_collection);
  std::ostream& o = pvd.stream();
  o << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "<Collection>\n";
  char buf[64];
  for (const Entry& e : m_entries) {
    std::snprintf(buf, sizeof buf, "%.10g", e.t);
    o << "<DataSet timestep=\"" << buf << "\" group=\"" << xmlText(e.name) << "\" part=\"" << e.part
      << "\" file=\"" << xmlText(e.file) << "\"/>\n";
  }
  o << "</Collection>\n</VTKFile>\n";
  pvd.commit();
}

}  // namespace seaway::view
