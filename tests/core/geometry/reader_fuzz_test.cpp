// Mutation fuzzing of the geometry readers (tests/support/text_fuzz.h): the S175 section
// offsets and mesh files (ASCII STL and OBJ written by writeMesh, then damaged) are either read
// or refused with an InputError naming the file; never another exception or a crash.

#include <random>
#include <string>

#include "seaway/geometry/generators.h"
#include "seaway/geometry/mesh_io.h"
#include "seaway/geometry/offsets.h"
#include "seaway_test.h"
#include "text_fuzz.h"

namespace seaway::geometry {
namespace {

TEST(ReaderFuzz, DamagedSectionOffsets) {
  const std::string file = test::sourcePath("resources/hulls/s175_offsets.csv");
  std::mt19937 rng(11);
  const test::FuzzTally t =
      test::fuzzReader(test::fileText(file), 600, rng, file, [&](const std::string& text) {
        const SectionOffsets o = parseSectionOffsets(text, file);
        makeOffsetsHull(o, 9.5, 400);  // what the parsed offsets are for
      });
  std::printf("offsets: %d read, %d refused\n", t.accepted, t.refused);
  EXPECT_GT(t.accepted, 0);
  EXPECT_GT(t.refused, 0);
}

class MeshReaderFuzz : public test::ScratchFolderTest {};

TEST_F(MeshReaderFuzz, DamagedStlAndObjFiles) {
  const Mesh box = makeBox(10, 4, 2, 4, 60);
  for (const char* ext : {".stl", ".obj"}) {
    const std::string original = path(std::string("box") + ext);
    writeMesh(box, original);
    const std::string damagedPath = path(std::string("damaged") + ext);
    std::mt19937 rng(13);
    const test::FuzzTally t = test::fuzzReader(test::fileText(original), 300, rng, damagedPath,
                                               [&](const std::string& text) {
                                                 test::writeText(damagedPath, text);
                                                 importMesh(damagedPath);
                                               });
    std::printf("%s: %d read, %d refused\n", ext, t.accepted, t.refused);
    EXPECT_GT(t.accepted + t.refused, 0);
  }
}

// A binary STL (the ONR tumblehome model of resources/hulls) with bytes overwritten (0xFF
// makes a NaN coordinate), its triangle count changed or the file cut short: read with finite
// vertices, or refused with an InputError.
TEST_F(MeshReaderFuzz, DamagedBinaryStl) {
  const std::string original =
      test::fileText(test::sourcePath("resources/hulls/onrt_model_mm.stl"));
  ASSERT_GT(original.size(), 84u);
  const std::string damagedPath = path("damaged.stl");
  std::mt19937 rng(31);
  auto pick = [&](std::size_t n) { return test::pickBelow(rng, n); };
  int read = 0, refused = 0;
  for (int k = 0; k < 60; ++k) {
    std::string d = original;
    switch (k % 3) {
      case 0:  // overwrite a few bytes
        for (int b = 0; b < 4; ++b)
          d[84 + pick(d.size() - 84)] = static_cast<char>(0xFF);
        break;
      case 1:  // another triangle count
        d[80 + pick(4)] = static_cast<char>(pick(256));
        break;
      default:  // cut short
        d.resize(pick(d.size()));
        break;
    }
    test::writeText(damagedPath, d);
    try {
      const Mesh m = importMesh(damagedPath);
      ++read;
      for (const Vec3& v : m.vertices())
        ASSERT_TRUE(v.allFinite()) << "case " << k;
    } catch (const InputError& e) {
      ++refused;
      EXPECT_EQ(e.file(), damagedPath) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "case " << k << ": not an InputError: " << e.what();
    }
  }
  std::printf("binary STL: %d read, %d refused\n", read, refused);
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace seaway::geometry
