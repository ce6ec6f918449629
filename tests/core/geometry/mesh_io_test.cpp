#include "seaway/geometry/mesh_io.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "seaway/error.h"
#include "seaway/geometry/diagnosis.h"
#include "seaway/geometry/generators.h"
#include "seaway/geometry/hull_spec.h"
#include "seaway_test.h"
#include "submerged_part.h"

namespace seaway::geometry {
namespace {

namespace fs = std::filesystem;

class MeshIo : public test::ScratchFolderTest {};

// The message of the InputError that importMesh throws, or "no error".
std::string importError(const std::string& file, const ImportOptions& o = {}) {
  try {
    importMesh(file, o);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    return e.what();
  }
  return "no error";
}

// A binary STL of one triangle with the given corner coordinates.
std::string binaryStl(const std::array<float, 9>& corners, std::uint32_t count = 1) {
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&count), 4);
  const float normal[3] = {0, 0, 1};
  s.append(reinterpret_cast<const char*>(normal), 12);
  s.append(reinterpret_cast<const char*>(corners.data()), 36);
  s.append(2, '\0');
  return s;
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size())
      v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size())
      v |= static_cast<unsigned char>(bytes[i + 2]);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[v & 63] : '=';
  }
  return out;
}

TEST_F(MeshIo, RoundTripsThroughStlObjAndPly) {
  const Mesh box = makeBox(10, 4, 2, 3, 200);
  const double volume = diagnose(box).signedVolume;
  for (const std::string ext : {".stl", ".obj", ".ply"}) {
    writeMesh(box, path("box" + ext));
    const Mesh m = importMesh(path("box" + ext));
    const MeshDiagnosis d = diagnose(m);
    EXPECT_TRUE(d.clean()) << ext;
    EXPECT_EQ(m.vertexCount(), box.vertexCount()) << ext;
    EXPECT_REL_NEAR(d.signedVolume, volume, 1e-6);
    if (ext == ".stl") {
      EXPECT_EQ(d.triangles, 2 * box.faceCount());
    } else {
      EXPECT_EQ(d.quads, box.faceCount()) << ext;
    }
  }
}

TEST_F(MeshIo, ScaleOriginAndAxesMapToTheBodyFrame) {
  // A 10 x 4 x 3 box written with its length along the file's y and its height along x.
  Mesh box = makeBox(10, 4, 2, 3, 200);
  box.transform(parseAxes("z,x,y"), Vec3::Zero());
  writeMesh(box, path("box.ply"));
  ImportOptions o;
  o.scale = 2.0;
  o.axes = parseAxes("y,z,x");
  o.origin = Vec3(0, 1, 0);
  const Mesh m = importMesh(path("box.ply"), o);
  const BoundingBox b = m.bounds();
  EXPECT_NEAR(b.min.x(), -11.0, 1e-12);
  EXPECT_NEAR(b.max.x(), 9.0, 1e-12);
  EXPECT_NEAR(b.extent().y(), 8.0, 1e-12);
  EXPECT_NEAR(b.min.z(), -4.0, 1e-12);
  EXPECT_NEAR(b.max.z(), 2.0, 1e-12);
  EXPECT_REL_NEAR(diagnose(m).signedVolume, 8 * 120.0, 1e-12);
  // Helpers: centred in x and y, keel at z = -draft.
  o.centreXY = true;
  o.draft = 1.5;
  const BoundingBox c = importMesh(path("box.ply"), o).bounds();
  EXPECT_NEAR(c.min.x(), -10.0, 1e-12);
  EXPECT_NEAR(c.max.y(), 4.0, 1e-12);
  EXPECT_NEAR(c.min.z(), -1.5, 1e-12);
}

TEST_F(MeshIo, AMirrorKeepsTheNormalsOutward) {
  writeMesh(makeSphere(1.0, 200), path("s.obj"));
  ImportOptions o;
  o.axes = parseAxes("-x,y,z");
  const MeshDiagnosis d = diagnose(importMesh(path("s.obj"), o));
  EXPECT_TRUE(d.watertight);
  EXPECT_GT(d.signedVolume, 4.0);
}

TEST_F(MeshIo, ParsesAxisMappings) {
  EXPECT_TRUE(parseAxes("x,y,z").isIdentity());
  const Mat3 a = parseAxes(" x , -z , +y ");
  EXPECT_TRUE((a * Vec3(1, 2, 3)).isApprox(Vec3(1, -3, 2)));
  for (const char* bad : {"x,x,z", "x,y", "x,y,z,x", "a,b,c", "", "xy,z,x", "-,y,z"}) {
    try {
      parseAxes(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "axes") << bad;
    }
  }
}

TEST_F(MeshIo, ReadsGltfAndFiveSidedPolygons) {
  // A unit right tetrahedron in glTF with an embedded buffer: 4 float positions, 12 indices.
  const float pos[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const std::uint16_t idx[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::string buffer(reinterpret_cast<const char*>(pos), 48);
  buffer.append(reinterpret_cast<const char*>(idx), 24);
  const std::string gltf =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      R"("buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,)" +
      base64(buffer) +
      R"("}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},)"
      R"({"buffer":0,"byteOffset":48,"byteLength":24}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3",)"
      R"("min":[0,0,0],"max":[1,1,1]},{"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"}]})";
  const MeshDiagnosis d = diagnose(importMesh(write("tet.gltf", gltf)));
  EXPECT_TRUE(d.watertight);
  EXPECT_NEAR(std::abs(d.signedVolume), 1.0 / 6.0, 1e-7);

  // An OBJ pentagon becomes a fan of three triangles.
  const Mesh p =
      importMesh(write("pent.obj", "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n"));
  EXPECT_EQ(p.faceCount(), 3u);
  EXPECT_NEAR(p.totalArea(), 5.0, 1e-12);
}

TEST_F(MeshIo, BadFilesAreInputErrorsNamingTheFile) {
  EXPECT_NE(importError(path("missing.stl")).find("no such mesh file"), std::string::npos);
  EXPECT_NE(importError(write("empty.stl", "")).find("empty"), std::string::npos);
  EXPECT_NE(importError(write("x.xyz", "1 2 3\n")).find("unknown mesh format"), std::string::npos);
  EXPECT_NE(importError(write("noext", "v 0 0 0\n")).find("unknown mesh format"),
            std::string::npos);
  // Truncated binary STL: the header counts 1000 triangles, the file holds one.
  EXPECT_NE(importError(write("cut.stl", binaryStl({0, 0, 0, 1, 0, 0, 0, 1, 0}, 1000)))
                .find("truncated binary STL"),
            std::string::npos);
  EXPECT_NE(importError(write("short.stl", "abc")).find("truncated binary STL"), std::string::npos);
  const float nan = std::nanf("");
  EXPECT_NE(importError(write("nan.stl", binaryStl({0, 0, 0, nan, 0, 0, 0, 1, 0}))).find("NaN"),
            std::string::npos);
  const float inf = INFINITY;
  EXPECT_NE(
      importError(write("inf.stl", binaryStl({0, 0, 0, 1, 0, 0, 0, inf, 0}))).find("NaN or Inf"),
      std::string::npos);
  // Text formats: the line of the bad coordinate is named.
  // Also found by fuzz_mesh_ply: a 5.9 kB ASCII PLY with damaged face rows (a list length of
  // 110066472744, rows of two values) took assimp 9.7 GB and more than a minute; its rows are
  // now checked against the header first (tests/data/README.md).
  EXPECT_NE(importError(test::dataPath("fuzz/ply_damaged_face_rows.ply")).find("not a PLY file"),
            std::string::npos)
      << importError(test::dataPath("fuzz/ply_damaged_face_rows.ply"));
  // And an ASCII PLY with a signed type for its list lengths ('short') and more face rows than
  // its header declares: assimp asked for 32 GB (for the signed type; the rows beyond the header
  // are refused too).
  EXPECT_NE(importError(test::dataPath("fuzz/ply_extra_rows_oom.ply")).find("more rows"),
            std::string::npos)
      << importError(test::dataPath("fuzz/ply_extra_rows_oom.ply"));
  {
    // Its declared rows alone, with the signed type: read (through the unsigned twin).
    std::ifstream damaged(test::dataPath("fuzz/ply_extra_rows_oom.ply"));
    std::string text, row;
    for (int n = 0; n < 123 && std::getline(damaged, row); ++n)
      text += row + "\n";
    const Mesh m = importMesh(write("short_count.ply", text));
    std::string twin = text;
    twin.replace(twin.find("list short"), 10, "list ushort");
    const Mesh u = importMesh(write("ushort_count.ply", twin));
    EXPECT_GT(m.faceCount(), 20u);
    EXPECT_EQ(m.faceCount(), u.faceCount());
    EXPECT_EQ(m.vertexCount(), u.vertexCount());
  }
  // And a 7.6 kB ASCII PLY whose header has NUL bytes in its element lines took assimp 2.3 GB
  // (out of memory under the fuzzer); a header is plain text now.
  EXPECT_NE(importError(test::dataPath("fuzz/ply_header_garbage_oom.ply")).find("control byte"),
            std::string::npos)
      << importError(test::dataPath("fuzz/ply_header_garbage_oom.ply"));
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n"},
           {"inf.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n0 1 -inf\n3 0 1 2\n"},
           {"nan.stl",
            "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 NaN\n"
            "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n"}}) {
    const std::string line = name == "nan.obj" ? ":2:" : name == "inf.ply" ? ":12:" : ":5:";
    EXPECT_NE(importError(write(name, text)).find(path(name) + line + " coordinate"),
              std::string::npos)
        << importError(path(name));
  }
  EXPECT_NE(importError(write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")).find("no faces"),
            std::string::npos);
  EXPECT_NE(importError(write("none.stl", "solid x\nendsolid x\n")).find("no faces"),
            std::string::npos);
  EXPECT_NE(importError(write("junk.ply", "this is not a ply file\n")).find("not a PLY file"),
            std::string::npos);
  // A face naming a vertex the file does not have, and a truncated ASCII PLY: assimp crashed
  // (SIGSEGV in its vertex joining) on the first; both are refused before any processing.
  const std::string plyHeader =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_NE(importError(write("index.ply", plyHeader + "0 0 -1\n1 0 -1\n0 1 -1\n1 1 0\n3 0 1 2\n"
                                                       "3 100000 2 3\n"))
                .find("out of range"),
            std::string::npos)
      << importError(path("index.ply"));
  const std::string cut = importError(write("cut.ply", plyHeader + "0 0 -1\n1 0 -1\n0 1\n"));
  EXPECT_NE(cut.find(path("cut.ply")), std::string::npos) << cut;
  // Found by fuzz_mesh_ply (packaging/fuzz.sh): a header cut off inside a line after a second
  // "ply" made assimp's reader seek forever (seaway mesh info hung); PLY headers are checked
  // line by line before assimp reads them, and the message names the line.
  const std::string hang =
      "ply\nformat ascii 1.0\ncomment seaway mesh\nelement vertex 116\nproperty double x\n"
      "property double y\nproperty double z\nelement face 118\n"
      "property list uchar int vertex_indices\nply\nformat ascii 1.0\ncomment seaway mesh\n"
      "element vertex 116\npropertend_heady d";
  EXPECT_NE(importError(write("hang.ply", hang)).find(path("hang.ply") + ":10: not a PLY file"),
            std::string::npos)
      << importError(path("hang.ply"));
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"},
           {"noformat.ply", "ply\nelement vertex 3\nproperty float x\nend_header\n"},
           {"badtype.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty real x\n"
            "end_header\n"}}) {
    EXPECT_NE(importError(write(name, text)).find("not a PLY file"), std::string::npos)
        << importError(path(name));
  }
  const std::string objIndex =
      importError(write("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 99\n"));
  EXPECT_NE(objIndex.find(path("index.obj")), std::string::npos) << objIndex;
  ImportOptions o;
  o.scale = -1.0;
  EXPECT_NE(importError(write("ok.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), o).find("'scale'"),
            std::string::npos);
}

TEST_F(MeshIo, WriterRejectsUnknownExtensionsAndUnwritablePaths) {
  const Mesh box = makeBox(1, 1, 0.5, 1, 8);
  for (const std::string& p : {path("box.xyz"), path("no/such/dir/box.stl")}) {
    try {
      writeMesh(box, p);
      ADD_FAILURE() << p;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), p);
    }
  }
}

TEST_F(MeshIo, KcsAtFullScale) {
  // Model 1:37.89 in millimetres, x from the AP.
  ImportOptions o;
  o.scale = 37.89 / 1000.0;
  const Mesh m = importMesh(test::sourcePath("resources/hulls/kcs_model_mm.stl"), o);
  const MeshDiagnosis d = diagnose(m);
  EXPECT_EQ(d.faces, 17200u);
  EXPECT_FALSE(d.watertight);  // open at the deck and the transom
  EXPECT_GT(d.boundaryLoops, 0u);
  EXPECT_EQ(d.nonManifoldEdges, 0u);
  EXPECT_EQ(d.inconsistentEdges, 0u);
  EXPECT_EQ(d.nonFiniteVertices, 0u);
  EXPECT_GT(d.openVolume, 0.0);  // outward normals
  // Extents: overall length about 244 m round Lpp = 230 m, beam 32.2 m.
  EXPECT_NEAR(d.bounds.min.x(), -8.05, 0.01);
  EXPECT_NEAR(d.bounds.max.x(), 235.97, 0.01);
  EXPECT_NEAR(d.bounds.extent().y(), 32.2, 0.01);
  EXPECT_NEAR(d.bounds.centre().y(), 0.0, 0.01);
  EXPECT_NEAR(d.bounds.min.z(), -12.69, 0.01);
  EXPECT_NEAR(d.bounds.max.z(), 11.43, 0.01);
  // Its 14 patches are already consistent across their seams: repair leaves the volume.
  Mesh repaired = m;
  const OrientationRepair r = repairOrientation(repaired);
  EXPECT_EQ(r.components, 14u);
  EXPECT_LT(r.flippedFaces, 10u);
  EXPECT_REL_NEAR(diagnose(repaired).openVolume, d.openVolume, 1e-4);
  // And put together again when every patch is turned inside out.
  repaired.flipAll();
  repairOrientation(repaired);
  EXPECT_REL_NEAR(diagnose(repaired).openVolume, d.openVolume, 1e-4);
}

TEST_F(MeshIo, KcsWaterlineIsAtMidshipDraftWithOneDegreeTrim) {
  // Keel line of the file: z rises 0.01739 m per metre forward, z = -10.8 m at midship.
  ImportOptions o;
  o.scale = 37.89 / 1000.0;
  o.origin = Vec3(115.0, 0.0, 0.0);
  const Mesh pitched = importMesh(test::sourcePath("resources/hulls/kcs_model_mm.stl"), o);
  auto keelAt = [](const Mesh& m, double x) {
    double z = 1e300;
    for (const Vec3& p : m.vertices()) {
      if (std::abs(p.x() - x) < 3.0 && std::abs(p.y()) < 0.5)
        z = std::min(z, p.z());
    }
    return z;
  };
  EXPECT_NEAR(keelAt(pitched, 0.0), -10.8, 0.03);
  EXPECT_NEAR((keelAt(pitched, 80.0) - keelAt(pitched, -80.0)) / 160.0, 0.01739, 2e-4);
  // Pitched bow down by that slope about midship: even keel, the quoted displacement.
  o.axes = Eigen::AngleAxisd(std::atan(0.01739), Vec3::UnitY()).toRotationMatrix();
  const Mesh level = importMesh(test::sourcePath("resources/hulls/kcs_model_mm.stl"), o);
  EXPECT_NEAR(keelAt(level, -80.0), keelAt(level, 80.0), 0.03);
  EXPECT_NEAR(keelAt(level, 0.0), -10.8, 0.03);
  EXPECT_REL_NEAR(test::submergedPart(level).volume, 52030.0, 5e-3);
}

TEST_F(MeshIo, HullSpecsGenerateOrImport) {
  const Mesh box = loadHull("box:100,20,5");
  EXPECT_EQ(box.vertexCount(), makeBox(100, 20, 5, 10, kDefaultPanels).vertexCount());
  EXPECT_NEAR(diagnose(box).signedVolume, 100 * 20 * 10, 1e-6);
  const Mesh units = loadHull("Box:0.1 km,20 m,500 cm,8@500");
  EXPECT_NEAR(diagnose(units).signedVolume, 100 * 20 * 8, 1e-6);
  EXPECT_EQ(units.vertexCount(), makeBox(100, 20, 5, 8, 500).vertexCount());
  const auto w = test::submergedPart(loadHull("wigley:100,10,6.25,0.2,0,1@3000"));
  EXPECT_REL_NEAR(w.volume / 6250.0, 0.5607311207, 5e-3);
  EXPECT_NEAR(loadHull("wigley:100,10,6.25,9").bounds().max.z(), 2.75, 1e-12);
  EXPECT_NEAR(loadHull("wigley:100,10,6.25,0,0,0,7").bounds().max.z(), 0.75, 1e-12);
  EXPECT_NEAR(loadHull("sphere:2", 0.5).bounds().max.z(), 1.0, 1e-12);
  EXPECT_FALSE(diagnose(loadHull("hemisphere:1@100")).watertight);
  EXPECT_NEAR(loadHull("cylinder:1,2").bounds().max.z(), 2.0, 1e-12);
  EXPECT_NEAR(loadHull("cylinder:1,2,0.5").bounds().max.z(), 0.5, 1e-12);
  EXPECT_NEAR(loadHull("hcylinder:1,10,1.5").bounds().min.z(), -1.5, 1e-12);
  EXPECT_NEAR(loadHull("s175@500").bounds().max.x(), 87.5, 1e-9);
  EXPECT_TRUE(isGeneratorSpec("s175"));
  EXPECT_TRUE(isGeneratorSpec("box:1,2,3@10"));
  EXPECT_FALSE(isGeneratorSpec("hull.stl"));
  // A file path is imported, with the scale.
  writeMesh(makeBox(2, 2, 1, 2, 8), path("b.obj"));
  EXPECT_NEAR(diagnose(loadHull(path("b.obj"), 3.0)).signedVolume, 8.0 * 27.0, 1e-4);
}

TEST_F(MeshIo, BadHullSpecsNameTheParameter) {
  auto error = [](const std::string& spec) -> std::pair<std::string, std::string> {
    try {
      loadHull(spec);
    } catch (const InputError& e) {
      return {e.key().empty() ? e.file() : e.key(), e.what()};
    }
    return {"no error", ""};
  };
  EXPECT_EQ(error("box:100,20").first, "box");
  EXPECT_EQ(error("box:100,-20,5").first, "beam");
  EXPECT_NE(error("box:100,-20,5").second.find("hull 'box:100,-20,5'"), std::string::npos);
  EXPECT_EQ(error("sphere:abc").first, "radius");
  EXPECT_EQ(error("sphere:1 s").first, "radius");
  EXPECT_EQ(error("box:1,1,1@x").first, "panels");
  EXPECT_EQ(error("box:1,1,1@4").first, "panels");
  EXPECT_EQ(error("wigley:100,10,6,-3,0,0").first, "coefficients");
  EXPECT_EQ(error("s175:1").first, "depth");  // below the offsets' top at 11 m
  EXPECT_EQ(error("s175:15,2").first, "s175");
  EXPECT_EQ(error("s175:15.4").first, "no error");
  EXPECT_EQ(error("nosuch.stl").first, "nosuch.stl");
  EXPECT_NE(error("nosuch.stl").second.find("no such mesh file"), std::string::npos);
  EXPECT_EQ(error("torus:1,2").first, "torus:1,2");
  EXPECT_EQ(error("sphere:1").first, "no error");
  try {
    loadHull("sphere:1", -2.0);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "scale");
  }
}

}  // namespace
}  // namespace seaway::geometry
