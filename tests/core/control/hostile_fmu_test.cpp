// Hostile FMUs (control/external_law.h): archives written here with libzip that climb out of
// their folder, declare nonsense, bomb the XML parser, or are cut short; each is refused with
// a clear InputError, nothing is written outside the unpacking folder, and no temporary folder
// is left behind.

#include <gtest/gtest.h>
#include <zip.h>

#include <filesystem>
#include <string>
#include <vector>

#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway {
namespace {

class HostileFmu : public test::ScratchFolderTest {
 protected:
  // A zip of the given entries (name, bytes).
  std::string zipOf(const std::string& name,
                    const std::vector<std::pair<std::string, std::string>>& entries) {
    const std::string file = path(name);
    int err = 0;
    zip_t* z = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
    EXPECT_NE(z, nullptr);
    for (const auto& [entry, bytes] : entries) {
      zip_source_t* src = zip_source_buffer(z, bytes.data(), bytes.size(), 0);
      EXPECT_GE(zip_file_add(z, entry.c_str(), src, ZIP_FL_ENC_UTF_8), 0) << entry;
    }
    EXPECT_EQ(zip_close(z), 0);
    return file;
  }

  std::string buildError(const std::string& fmu) {
    try {
      const Case c =
          loadCase(test::sourcePath("resources/cases/stabilisers_s175_fins.yaml"),
                   {"control=[{type: fmu, file: " + fmu +
                    ", step: 0.1 s, inputs: {roll: roll}, outputs: {delta: fin.angle}}]"});
      build::Run run(c);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for " << fmu;
    return {};
  }
};

std::string description(const std::string& variables, const std::string& head = "") {
  return "<?xml version=\"1.0\"?>" + head +
         "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"g\">"
         "<CoSimulation modelIdentifier=\"m\"/><ModelVariables>" +
         variables + "</ModelVariables></fmiModelDescription>";
}

const std::string kGoodVariables =
    "<ScalarVariable name=\"roll\" valueReference=\"1\" causality=\"input\"><Real/>"
    "</ScalarVariable><ScalarVariable name=\"delta\" valueReference=\"2\" causality=\"output\">"
    "<Real/></ScalarVariable>";

std::size_t fmuFolders() {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
    n += e.path().filename().string().rfind("seaway_fmu_" + std::to_string(::getpid()) + "_", 0) ==
         0;
  return n;
}

TEST_F(HostileFmu, EachIsRefusedAndNothingIsLeftBehind) {
  const std::size_t before = fmuFolders();
  const auto says = [](const std::string& m, const std::string& part) {
    return m.find(part) != std::string::npos;
  };
  // An entry that climbs out of the unpacking folder.
  const std::string escape = zipOf(
      "escape.fmu",
      {{"modelDescription.xml", description(kGoodVariables)}, {"../../escaped_by_fmu.txt", "x"}});
  EXPECT_TRUE(says(buildError(escape), "outside its folder"));
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::temp_directory_path() / ".." /
                                       "escaped_by_fmu.txt"));
  const std::string absolute = zipOf(
      "absolute.fmu", {{"modelDescription.xml", description(kGoodVariables)}, {"/tmp/x", "x"}});
  EXPECT_TRUE(says(buildError(absolute), "outside its folder"));
  // No model description; not XML; the wrong root.
  EXPECT_TRUE(
      says(buildError(zipOf("none.fmu", {{"readme.txt", "hello"}})), "no modelDescription.xml"));
  EXPECT_TRUE(says(buildError(zipOf("notxml.fmu", {{"modelDescription.xml", "<a><b></a>"}})),
                   "not well-formed XML"));
  EXPECT_TRUE(says(buildError(zipOf("root.fmu", {{"modelDescription.xml", "<model/>"}})),
                   "no fmiModelDescription"));
  // Variables without a value reference, or with one that is no number.
  EXPECT_TRUE(says(
      buildError(zipOf(
          "novr.fmu",
          {{"modelDescription.xml", description("<ScalarVariable name=\"roll\" "
                                                "causality=\"input\"><Real/></ScalarVariable>")}})),
      "valueReference"));
  EXPECT_TRUE(
      says(buildError(zipOf("badvr.fmu", {{"modelDescription.xml",
                                           description("<ScalarVariable name=\"roll\" "
                                                       "valueReference=\"-1x\" causality=\"input\">"
                                                       "<Real/></ScalarVariable>")}})),
           "valueReference"));
  // An entity bomb (10^11 bytes if expanded): refused for its DOCTYPE (or by the parser's own
  // amplification limit) before any expansion.
  std::string bomb = "<!DOCTYPE fmiModelDescription [<!ENTITY a \"aaaaaaaaaa\">";
  for (char e = 'b'; e <= 'l'; ++e) {
    std::string refs;
    for (int i = 0; i < 10; ++i)
      refs += std::string("&") + static_cast<char>(e - 1) + ";";
    bomb += "<!ENTITY " + std::string(1, e) + " \"" + refs + "\">";
  }
  bomb += "]>";
  std::string bombed = description(kGoodVariables, bomb);
  bombed.replace(bombed.find("modelName=\"m\""), 13, "modelName=\"&l;\"");
  const std::string m = buildError(zipOf("bomb.fmu", {{"modelDescription.xml", bombed}}));
  EXPECT_TRUE(says(m, "DOCTYPE") || says(m, "XML")) << m;
  // Good description, no binary: the message lists what it has.
  EXPECT_TRUE(
      says(buildError(zipOf("win.fmu", {{"modelDescription.xml", description(kGoodVariables)},
                                        {"binaries/win64/m.dll", "MZ"}})),
           "it has: win64"));
  // A binary that is no shared library.
  EXPECT_TRUE(
      says(buildError(zipOf("fake.fmu", {{"modelDescription.xml", description(kGoodVariables)},
                                         {"binaries/linux64/m.so", "not an ELF file"}})),
           "does not load"));
  // Every unpacking folder is gone.
  EXPECT_EQ(fmuFolders(), before);
}

}  // namespace
}  // namespace seaway
