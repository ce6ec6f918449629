#include "seaway/geometry/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "seaway/atomic_file.h"
#include "seaway/error.h"
#include "seaway/geometry/diagnosis.h"

namespace seaway::geometry {
namespace {

// The file's extension in lower case, with its dot (".stl").
std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// A binary STL is an 80-byte header, a 32-bit little-endian triangle count and 50 bytes per
// triangle. Assimp may read a truncated one without complaint, so the size is checked here
// (longer files are accepted: some writers pad them). A file of another size that starts with
// "solid" and holds "facet" or "endsolid" early on is ascii, and must have a facet.
void checkStl(const std::string& path, std::uintmax_t size) {
  std::ifstream in(path, std::ios::binary);
  std::string head(static_cast<std::size_t>(std::min<std::uintmax_t>(size, 1024)), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  const auto start = head.find_first_not_of(" \t\r\n");
  const bool solid = start != std::string::npos && head.compare(start, 5, "solid") == 0;
  std::uintmax_t expected = 0;
  std::uint32_t count = 0;
  if (size >= 84) {
    for (int k = 3; k >= 0; --k)
      count = (count << 8) | static_cast<unsigned char>(head[80 + k]);
    expected = 84 + 50 * static_cast<std::uintmax_t>(count);
    if (size == expected)
      return;
  }
  if (solid &&
      (head.find("facet") != std::string::npos || head.find("endsolid") != std::string::npos)) {
    // Ascii: it must hold at least one facet.
    in.clear();
    in.seekg(0);
    std::string word;
    while (in >> word) {
      if (word == "facet")
        return;
    }
    throw InputError("the mesh file has no faces (an ascii STL without facets)", path);
  }
  if (size < 84) {
    throw InputError(
        "truncated binary STL: " + std::to_string(size) + " bytes, shorter than the 84-byte header",
        path);
  }
  if (size < expected) {
    throw InputError("truncated binary STL: its header counts " + std::to_string(count) +
                         " triangles (" + std::to_string(expected) + " bytes), the file has " +
                         std::to_string(size) + " bytes",
                     path);
  }
}

// Assimp's text parsers do not all keep a "nan" or "inf" coordinate (some read it as 0), so the
// vertex lines of ascii OBJ, STL and PLY files are checked here, with their line numbers.
void checkTextCoordinates(const std::string& path, const std::string& ext) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int lineNo = 0;
  // PLY: vertex rows follow the header when the vertex element comes first.
  long plyRows = -1;
  bool plyAscii = false, inHeader = ext == ".ply", vertexFirst = false, seenElement = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find('\0') != std::string::npos)
      return;  // binary
    std::istringstream tokens(line);
    std::string first;
    if (!(tokens >> first))
      continue;
    int values = 0;
    if (ext == ".ply") {
      if (inHeader) {
        if (first == "format") {
          std::string kind;
          tokens >> kind;
          plyAscii = kind == "ascii";
        } else if (first == "element") {
          std::string name;
          long count = 0;
          tokens >> name >> count;
          if (!seenElement && name == "vertex") {
            vertexFirst = true;
            plyRows = count;
          }
          seenElement = true;
        } else if (first == "end_header") {
          inHeader = false;
          if (!plyAscii || !vertexFirst)
            return;
        }
        continue;
      }
      if (plyRows-- <= 0)
        return;
      tokens.clear();
      tokens.str(line);
      values = 3;
    } else if ((ext == ".obj" && first == "v") || (ext == ".stl" && first == "vertex")) {
      values = 3;
    }
    for (int k = 0; k < values; ++k) {
      std::string token;
      if (!(tokens >> token))
        break;
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end != token.c_str() && !std::isfinite(v)) {
        throw InputError("coordinate '" + token + "' is not finite (NaN or Inf)", path, lineNo);
      }
    }
  }
}

// A PLY file as the format defines it (Turk, "The PLY polygon file format", 1994), checked
// before assimp reads it. The header: "ply", one "format ascii|binary_little_endian|
// binary_big_endian 1.0", then "comment", "obj_info", "element NAME COUNT" and "property TYPE
// NAME" / "property list TYPE TYPE NAME" lines, ended by "end_header". The body: for ASCII,
// each element's COUNT rows with one number per property (a list: its length, then that many
// numbers, at most 64 for a face); for binary, at least the bytes the counts need. Assimp's
// PLY reader looped forever on a damaged header (a line cut off after a second "ply") and
// took 9.7 GB and more than a minute on a 5.9 kB ASCII file with damaged face rows; both were
// found by fuzz_mesh_ply. Messages name the line.
// Checks a PLY file against its header before assimp reads it. Returns the text assimp is to
// read instead of the file, when it must not read the file as it is: an ASCII PLY whose list
// lengths have a signed type (char, short, int) sent assimp into a 32 GB allocation under the
// fuzzer, while the same file with the unsigned twins (uchar, ushort, uint) reads correctly;
// the lengths are checked here to be 0..64, so the two mean the same.
std::optional<std::string> checkPly(const std::string& path, std::uintmax_t fileSize) {
  static const std::map<std::string, int> sizes = {
      {"char", 1},  {"uchar", 1},  {"short", 2},   {"ushort", 2}, {"int", 4},   {"uint", 4},
      {"float", 4}, {"double", 8}, {"int8", 1},    {"uint8", 1},  {"int16", 2}, {"uint16", 2},
      {"int32", 4}, {"uint32", 4}, {"float32", 4}, {"float64", 8}};
  struct Property {
    bool list = false;
    int countBytes = 0, itemBytes = 0;
  };
  struct Element {
    std::string name;
    std::uintmax_t count = 0;
    std::vector<Property> properties;
  };
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int lineNo = 0;
  std::string format;
  std::vector<Element> elements;
  std::size_t bytes = 0;
  auto bad = [&](const std::string& what) {
    throw InputError("not a PLY file: " + what, path, lineNo);
  };
  bool ended = false;
  bool signedCount = false;
  while (!ended && std::getline(in, line)) {
    ++lineNo;
    bytes += line.size() + 1;
    if (bytes > (1u << 20))
      bad("no end_header in the first megabyte");
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    // The header is plain text: a control byte (a NUL, say) is damage, and assimp's header
    // parser reads such lines differently from this one (a fuzzed header with NULs in its
    // element lines took assimp 2.3 GB).
    for (const char ch : line) {
      const auto u = static_cast<unsigned char>(ch);
      if ((u < 0x20 && ch != '\t') || u == 0x7f)
        bad("a control byte (" + std::to_string(u) + ") in the header");
    }
    std::istringstream tokens(line);
    std::string word;
    tokens >> word;
    std::string extra;
    if (lineNo == 1) {
      if (word != "ply" || (tokens >> word))
        bad("the first line is not 'ply'");
      continue;
    }
    if (word == "comment" || word == "obj_info")
      continue;
    if (word == "end_header") {
      if (format.empty())
        bad("no 'format' line before end_header");
      ended = true;
    } else if (word == "format") {
      std::string kind, version;
      if (!format.empty() || !(tokens >> kind >> version) ||
          (kind != "ascii" && kind != "binary_little_endian" && kind != "binary_big_endian"))
        bad("'format' must come once, as 'format ascii 1.0' (or binary_little_endian, "
            "binary_big_endian)");
      format = kind;
    } else if (word == "element") {
      std::string name, count;
      if (!(tokens >> name >> count) || count.empty() || count.size() > 12 ||
          count.find_first_not_of("0123456789") != std::string::npos || (tokens >> extra))
        bad("expected 'element NAME COUNT'");
      for (const Element& e : elements) {
        if (e.name == name)
          bad("element '" + name + "' is declared twice");
      }
      elements.push_back({name, std::stoull(count), {}});
      // Every row takes at least one byte per property (two in ASCII): a count the file
      // cannot hold is refused before anything is allocated for it.
      if (elements.back().count > fileSize)
        bad("element '" + name + "' has " + count + " rows, more than the file has bytes");
    } else if (word == "property") {
      std::string type, name;
      if (elements.empty() || !(tokens >> type))
        bad("a 'property' line outside an element");
      Property p;
      if (type == "list") {
        std::string countType, itemType;
        if (!(tokens >> countType >> itemType >> name) || !sizes.count(countType) ||
            !sizes.count(itemType) || (tokens >> extra))
          bad("expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
        p.list = true;
        p.countBytes = sizes.at(countType);
        signedCount = signedCount || countType == "char" || countType == "short" ||
                      countType == "int" || countType == "int8" || countType == "int16" ||
                      countType == "int32";
        p.itemBytes = sizes.at(itemType);
      } else if (!sizes.count(type) || !(tokens >> name) || (tokens >> extra)) {
        bad("expected 'property TYPE NAME' with a PLY type (float, double, int, uchar, ...)");
      } else {
        p.itemBytes = sizes.at(type);
      }
      elements.back().properties.push_back(p);
    } else {
      bad("unknown header line '" + line.substr(0, 40) + "'");
    }
  }
  if (!ended) {
    ++lineNo;
    bad("the file ends before end_header");
  }
  if (format != "ascii") {
    // Binary: at least the fixed part of every row (a list counts its length field only).
    std::uintmax_t need = 0;
    for (const Element& e : elements) {
      std::uintmax_t row = 0;
      for (const Property& p : e.properties)
        row += p.list ? static_cast<std::uintmax_t>(p.countBytes) : p.itemBytes;
      need += row * e.count;
    }
    if (bytes + need > fileSize)
      bad("the file has " + std::to_string(fileSize - bytes) +
          " bytes after its header, fewer "
          "than the " +
          std::to_string(need) + " its element counts need");
    return std::nullopt;
  }
  // ASCII: the rows, one per line, each with as many numbers as its properties ask for.
  for (const Element& e : elements) {
    for (std::uintmax_t row = 0; row < e.count; ++row) {
      do {
        if (!std::getline(in, line)) {
          ++lineNo;
          bad("the file ends in row " + std::to_string(row + 1) + " of the " +
              std::to_string(e.count) + " " + e.name + " rows the header announces");
        }
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
          line.pop_back();
      } while (line.find_first_not_of(" \t") == std::string::npos);
      std::istringstream tokens(line);
      std::size_t found = 0;
      for (const Property& p : e.properties) {
        std::string token;
        if (!(tokens >> token))
          bad("too few values in this " + e.name + " row");
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end != token.c_str() + token.size())
          bad("'" + token.substr(0, 20) + "' is not a number");
        ++found;
        if (!p.list)
          continue;
        if (!(v >= 0.0 && v <= 64.0) || v != std::floor(v))
          bad("a list length must be a whole number from 0 to 64, not '" + token + "'");
        for (int k = 0; k < static_cast<int>(v); ++k) {
          if (!(tokens >> token))
            bad("the list is shorter than its length " + std::to_string(static_cast<int>(v)));
          std::strtod(token.c_str(), &end);
          if (end != token.c_str() + token.size())
            bad("'" + token.substr(0, 20) + "' is not a number");
        }
      }
      std::string extra;
      if (tokens >> extra)
        bad("more values than the " + std::to_string(found) + " properties of this " + e.name +
            " row");
    }
  }
  // The file holds exactly the rows its header declares (rows beyond them sent assimp into a
  // 32 GB allocation under the fuzzer).
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      bad("more rows than the header declares");
  }
  if (!signedCount)
    return std::nullopt;
  // The same text with the list lengths' types unsigned (the header only).
  std::ifstream again(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>());
  const std::size_t headerEnd = text.find("end_header");
  static const std::pair<const char*, const char*> twins[] = {
      {"property list char ", "property list uchar "},
      {"property list short ", "property list ushort "},
      {"property list int ", "property list uint "},
      {"property list int8 ", "property list uint8 "},
      {"property list int16 ", "property list uint16 "},
      {"property list int32 ", "property list uint32 "}};
  std::string header = text.substr(0, headerEnd);
  for (const auto& [from, to] : twins) {
    for (std::size_t at = header.find(from); at != std::string::npos;
         at = header.find(from, at + std::strlen(to)))
      header.replace(at, std::strlen(from), to);
  }
  return header + text.substr(headerEnd);
}

// True when no coordinate is NaN or Inf.
bool finite(const Vec3& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// Writers: binary STL, ascii OBJ and PLY.
void writeStl(const Mesh& mesh, std::ostream& out) {
  const Mesh tri = mesh.triangulated();
  char header[80] = {};
  std::snprintf(header, sizeof header, "seaway binary STL, %zu triangles", tri.faceCount());
  out.write(header, sizeof header);
  auto put32 = [&](std::uint32_t v) {
    const char b[4] = {static_cast<char>(v & 0xff), static_cast<char>((v >> 8) & 0xff),
                       static_cast<char>((v >> 16) & 0xff), static_cast<char>((v >> 24) & 0xff)};
    out.write(b, 4);
  };
  auto putFloat = [&](double v) {
    const float f = static_cast<float>(v);
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, 4);
    put32(bits);
  };
  put32(static_cast<std::uint32_t>(tri.faceCount()));
  for (std::size_t i = 0; i < tri.faceCount(); ++i) {
    const Vec3 n = tri.faceNormal(i);
    for (int a = 0; a < 3; ++a)
      putFloat(n[a]);
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = tri.vertices()[tri.faces()[i].v[k]];
      for (int a = 0; a < 3; ++a)
        putFloat(p[a]);
    }
    const char attribute[2] = {0, 0};
    out.write(attribute, 2);
  }
}

void writeObj(const Mesh& mesh, std::ostream& out) {
  out << "# seaway mesh: " << mesh.vertexCount() << " vertices, " << mesh.faceCount() << " faces\n";
  for (const Vec3& p : mesh.vertices())
    out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const Face& f : mesh.faces()) {
    out << 'f';
    for (int k = 0; k < f.size(); ++k)
      out << ' ' << f.v[k] + 1;
    out << '\n';
  }
}

void writePly(const Mesh& mesh, std::ostream& out) {
  out << "ply\nformat ascii 1.0\ncomment seaway mesh\nelement vertex " << mesh.vertexCount()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
      << mesh.faceCount() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& p : mesh.vertices())
    out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const Face& f : mesh.faces()) {
    out << f.size();
    for (int k = 0; k < f.size(); ++k)
      out << ' ' << f.v[k];
    out << '\n';
  }
}

}  // namespace

Mat3 parseAxes(const std::string& spec) {
  Mat3 axes = Mat3::Zero();
  std::array<bool, 3> used{false, false, false};
  std::stringstream in(spec);
  std::string token;
  int row = 0;
  const std::string usage = "expected three of x, y, z with optional signs, as 'x,-z,y'";
  while (std::getline(in, token, ',')) {
    token.erase(
        std::remove_if(token.begin(), token.end(), [](unsigned char c) { return std::isspace(c); }),
        token.end());
    double sign = 1.0;
    if (!token.empty() && (token[0] == '-' || token[0] == '+')) {
      sign = token[0] == '-' ? -1.0 : 1.0;
      token.erase(0, 1);
    }
    if (row >= 3 || token.size() != 1 || token[0] < 'x' || token[0] > 'z') {
      throw InputError("'" + spec + "': " + usage, "", 0, "axes");
    }
    const int axis = token[0] - 'x';
    if (used[static_cast<std::size_t>(axis)]) {
      throw InputError("'" + spec + "' uses " + token + " twice; " + usage, "", 0, "axes");
    }
    used[static_cast<std::size_t>(axis)] = true;
    axes(row++, axis) = sign;
  }
  if (row != 3)
    throw InputError("'" + spec + "': " + usage, "", 0, "axes");
  return axes;
}

Mesh importMesh(const std::string& path, const ImportOptions& options) {
  if (!(options.scale > 0.0) || !std::isfinite(options.scale)) {
    throw InputError("scale must be positive", path, 0, "scale");
  }
  // The file itself: present, not empty, a known format, a complete binary STL.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError("no such mesh file", path);
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec)
    throw InputError("cannot read the mesh file", path);
  if (size == 0)
    throw InputError("the mesh file is empty", path);
  const std::string ext = lowerExtension(path);
  Assimp::Importer importer;
  if (ext.empty() || !importer.IsExtensionSupported(ext)) {
    throw InputError("unknown mesh format '" + ext +
                         "' (STL, OBJ, PLY, glTF and the other formats assimp reads)",
                     path);
  }
  if (ext == ".stl")
    checkStl(path, size);
  std::optional<std::string> plyText;
  if (ext == ".ply")
    plyText = checkPly(path, size);
  if (ext == ".stl" || ext == ".obj" || ext == ".ply")
    checkTextCoordinates(path, ext);

  // Read with no processing but assimp's own validation of the data it built, then check every
  // face index against its mesh before any post-processing touches them (a PLY face naming
  // vertex 100000 of four crashed assimp's vertex joining). Then: normals dropped so that
  // identical positions join; no triangulation, so quads stay quads. A file without polygons
  // is rejected before the node transforms are applied.
  const aiScene* scene = plyText
                             ? importer.ReadFileFromMemory(plyText->data(), plyText->size(),
                                                           aiProcess_ValidateDataStructure, "ply")
                             : importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (!scene) {
    throw InputError(std::string("cannot read the mesh file: ") + importer.GetErrorString(), path);
  }
  bool polygons = false;
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* am = scene->mMeshes[mi];
    if (!am || (am->mNumVertices > 0 && !am->mVertices))
      throw InputError("mesh " + std::to_string(mi + 1) + " has no vertex data", path);
    for (unsigned fi = 0; fi < am->mNumFaces; ++fi) {
      const aiFace& f = am->mFaces[fi];
      if (f.mNumIndices > 0 && !f.mIndices)
        throw InputError("face " + std::to_string(fi + 1) + " has no vertex indices", path);
      for (unsigned k = 0; k < f.mNumIndices; ++k) {
        if (f.mIndices[k] >= am->mNumVertices) {
          throw InputError("face " + std::to_string(fi + 1) + " of mesh " + std::to_string(mi + 1) +
                               " names vertex " + std::to_string(f.mIndices[k]) + " of " +
                               std::to_string(am->mNumVertices),
                           path);
        }
      }
      polygons = polygons || f.mNumIndices >= 3;
    }
  }
  if (!polygons)
    throw InputError("the mesh file has no faces", path);
  scene = importer.ApplyPostProcessing(aiProcess_DropNormals | aiProcess_JoinIdenticalVertices);
  if (!scene) {
    throw InputError(std::string("cannot read the mesh file: ") + importer.GetErrorString(), path);
  }
  scene = importer.ApplyPostProcessing(aiProcess_PreTransformVertices);
  if (!scene) {
    throw InputError(std::string("cannot read the mesh file: ") + importer.GetErrorString(), path);
  }

  // Gather all meshes; polygons beyond quads become fans.
  Mesh mesh;
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* am = scene->mMeshes[mi];
    const int offset = static_cast<int>(mesh.vertexCount());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      const Vec3 q(static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z));
      if (!finite(q)) {
        throw InputError("vertex " + std::to_string(v + 1) + " of mesh " + std::to_string(mi + 1) +
                             " is not finite (NaN or Inf)",
                         path);
      }
      mesh.addVertex(q);
    }
    for (unsigned fi = 0; fi < am->mNumFaces; ++fi) {
      const aiFace& f = am->mFaces[fi];
      const unsigned n = f.mNumIndices;
      auto id = [&](unsigned k) { return offset + static_cast<int>(f.mIndices[k]); };
      if (n == 3) {
        mesh.addTriangle(id(0), id(1), id(2));
      } else if (n == 4) {
        mesh.addQuad(id(0), id(1), id(2), id(3));
      } else if (n > 4) {
        for (unsigned k = 1; k + 1 < n; ++k)
          mesh.addTriangle(id(0), id(k), id(k + 1));
      }
    }
  }
  if (mesh.empty())
    throw InputError("the mesh file has no faces", path);
  // Join identical positions across meshes and attributes (texture seams).
  mergeVertices(mesh, 0.0);

  // To the body frame.
  mesh.scale(options.scale);
  mesh.translate(-options.origin);
  mesh.transform(options.axes, Vec3::Zero());
  if (options.axes.determinant() < 0.0)
    mesh.flipAll();
  const BoundingBox box = mesh.bounds();
  Vec3 shift = Vec3::Zero();
  if (options.centreXY) {
    shift.x() = -box.centre().x();
    shift.y() = -box.centre().y();
  }
  if (options.draft)
    shift.z() = -*options.draft - box.min.z();
  mesh.translate(shift);
  return mesh;
}

void writeMesh(const Mesh& mesh, const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext != ".stl" && ext != ".obj" && ext != ".ply") {
    throw InputError("unknown output format '" + ext + "' (use .stl, .obj or .ply)", path);
  }
  // Through a temporary file: an existing mesh survives a failed write.
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  if (ext == ".stl") {
    writeStl(mesh, out);
  } else if (ext == ".obj") {
    writeObj(mesh, out);
  } else {
    writePly(mesh, out);
  }
  file.commit();
}

}  // namespace seaway::geometry
