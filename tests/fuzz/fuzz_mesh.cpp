// libFuzzer target: the mesh readers (seaway::geometry::importMesh: the project's own checks,
// then assimp) followed by what `seaway mesh info` and `seaway hydrostatics` do with a mesh:
// diagnosis and hydrostatics at half the design draft. Built once per format; the file gets
// the extension SEAWAY_FUZZ_MESH_EXT (".stl", ".ply", ".obj"), which picks the reader.
// Seeds: resources/hulls and meshes written by `seaway mesh generate`.

#include <cmath>
#include <cstdint>

#include "fuzz_support.h"
#include "seaway/geometry/diagnosis.h"
#include "seaway/geometry/hydrostatics.h"
#include "seaway/geometry/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      seaway::fuzz::writeScratch("mesh" SEAWAY_FUZZ_MESH_EXT, seaway::fuzz::asText(data, size));
  return seaway::fuzz::guarded([&] {
    namespace g = seaway::geometry;
    const g::Mesh mesh = g::importMesh(path);
    (void)g::diagnose(mesh);
    const double draft = g::designDraft(mesh);
    if (std::isfinite(draft) && draft > 0.0)
      (void)g::hydrostatics(mesh, g::FloatingPosition{0.5 * draft, 0.0, 0.0});
  });
}
