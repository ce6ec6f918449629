// Writers give '.' decimals whatever LC_NUMERIC says: a program that embeds the core may run
// under a comma locale (the studio gets one from Qt). The test generates a German locale with
// localedef (Debian's locales data) and skips, saying why, where that cannot be done.

#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "seaway/geometry/generators.h"
#include "seaway/geometry/mesh_io.h"
#include "seaway/hydro/wamit.h"
#include "seaway/json.h"
#include "seaway_test.h"

namespace seaway {
namespace {

// A comma locale for LC_NUMERIC, or "" with the reason in `why`.
std::string commaLocale(const std::string& folder, std::string& why) {
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8"}) {
    if (std::setlocale(LC_NUMERIC, name)) {
      std::setlocale(LC_NUMERIC, "C");
      return name;
    }
  }
  // glibc finds a locale made by localedef in a folder of our own through LOCPATH.
  const std::string target = folder + "/seaway_de";
  const std::string cmd = "localedef -i de_DE -f UTF-8 '" + target + "' > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    why = "no de_DE locale and localedef could not make one (Debian's locales data missing)";
    return "";
  }
  setenv("LOCPATH", folder.c_str(), 1);
  if (!std::setlocale(LC_NUMERIC, "seaway_de")) {
    why = "localedef made " + target + " but setlocale refused it";
    return "";
  }
  std::setlocale(LC_NUMERIC, "C");
  return "seaway_de";
}

class CommaLocale : public test::ScratchFolderTest {};

TEST_F(CommaLocale, WritersKeepTheDecimalPoint) {
  std::string why;
  const std::string name = commaLocale(m_dir.string(), why);
  if (name.empty())
    GTEST_SKIP() << why;
  ASSERT_TRUE(std::setlocale(LC_NUMERIC, name.c_str()));
  char probe[16];
  std::snprintf(probe, sizeof probe, "%.1f", 1.5);
  const bool comma = std::string(probe) == "1,5";
  // Whatever happens below, the process goes back to the C locale.
  struct Restore {
    ~Restore() { std::setlocale(LC_NUMERIC, "C"); }
  } restore;
  ASSERT_TRUE(comma) << "the locale writes " << probe;

  EXPECT_EQ(jsonNumber(1.5), "1.5");
  hydro::CoefficientDatabase db;
  db.omegas = {0.5};
  db.headings = {0.0};
  db.addedMass = {Mat6::Identity() * 1.25e5};
  db.damping = {Mat6::Identity() * 2.5e4};
  db.excitation = {{hydro::Vec6c::Constant(std::complex<double>(1.5e5, -2.5e4))}};
  hydro::writeWamit(path("w"), db);
  for (const char* ext : {".1", ".3", ".hst"}) {
    const std::string text = test::fileText(path(std::string("w") + ext));
    EXPECT_EQ(text.find(','), std::string::npos) << ext << ": " << text.substr(0, 200);
    EXPECT_NE(text.find('.'), std::string::npos) << ext;
  }
  geometry::writeMesh(geometry::makeBox(1.5, 1.0, 0.5, 1.0, 8), path("b.obj"));
  const std::string obj = test::fileText(path("b.obj"));
  const std::size_t vertex = obj.find("\nv ");
  ASSERT_NE(vertex, std::string::npos);
  const std::string line = obj.substr(vertex + 1, obj.find('\n', vertex + 1) - vertex - 1);
  EXPECT_EQ(line.find(','), std::string::npos) << line;
  EXPECT_NE(line.find('.'), std::string::npos) << line;
  // And the readers read them back under it.
  const hydro::CoefficientDatabase back = hydro::readWamit(path("w"), db.rho, db.g, db.length);
  EXPECT_NEAR(back.addedMass[0](0, 0), 1.25e5, 1.0);
}

}  // namespace
}  // namespace seaway
