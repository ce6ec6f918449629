#pragma once
// Shared helpers for the tests: paths to reference data and one tolerance helper.

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace seaway::test {

// Path of a file under tests/data (the reference tables, with their sources in its README).
inline std::string dataPath(const std::string& rel) {
  return std::string(SEAWAY_SOURCE_DIR) + "/tests/data/" + rel;
}
inline std::string sourcePath(const std::string& rel) {
  return std::string(SEAWAY_SOURCE_DIR) + "/" + rel;
}
inline std::string binaryPath(const std::string& rel) {
  return std::string(SEAWAY_BINARY_DIR) + "/" + rel;
}

// A whole text file written (replacing it) and read back.
inline void writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}
inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A box barge in beam seas, body-linear with given added mass and damping: the command-line
// tests' quick case (60 s of it in milliseconds; 3000 s in about 0.2 s).
inline const char* const kBeamSeasBox = R"(name: box
ship:
  hull: {generate: "box:100,20,5,12", panels: 600}
  kg: 6 m
  gyradius: [7 m, 28 m, 28 m]
waves: {type: regular, height: 2 m, period: 9 s, heading: 90 deg}
hydrodynamics:
  level: body-linear
  added_mass: {diagonal: [1e6, 5e6, 1.5e7, 3e7, 1e10, 1e10]}
  damping: {diagonal: [0, 1e6, 2e6, 0, 1e9, 1e9]}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: 60 s, dt: 0.05 s, dofs: [sway, heave, roll, pitch]}
)";

// Relative error |a - b| / |b| (absolute when b == 0).
inline double relErr(double a, double b) {
  return b == 0.0 ? std::abs(a) : std::abs(a - b) / std::abs(b);
}

// Asserts a within rel (a fraction) of b, with a readable message.
#define EXPECT_REL_NEAR(a, b, rel)                                      \
  EXPECT_LE(::seaway::test::relErr((a), (b)), (rel))                    \
      << #a " = " << (a) << ", " #b " = " << (b) << ", relative error " \
      << ::seaway::test::relErr((a), (b)) << " > " << (rel)

// A CSV reference file: '#' lines are the header with the source; the first other line names
// the columns. Quoted fields may hold commas.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name)
        return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double number(std::size_t row, const std::string& name) const {
    return std::stod(rows[row][static_cast<std::size_t>(column(name))]);
  }
  const std::string& text(std::size_t row, const std::string& name) const {
    return rows[row][static_cast<std::size_t>(column(name))];
  }
};

inline std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

inline CsvTable readCsv(const std::string& path) {
  CsvTable t;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    if (t.columns.empty()) {
      t.columns = splitCsvLine(line);
    } else {
      t.rows.push_back(splitCsvLine(line));
    }
  }
  return t;
}

// The whole content of a file ("" when it cannot be read).
inline std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh temporary folder per test (named after the suite, the process and the test),
// removed afterwards; path() names a file in it and write() creates one.
class ScratchFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_dir = std::filesystem::temp_directory_path() /
            ("seaway_" + std::string(info->test_suite_name()) + "_" + std::to_string(::getpid()) +
             "_" + info->name());
    std::filesystem::create_directories(m_dir);
  }
  void TearDown() override { std::filesystem::remove_all(m_dir); }
  std::string path(const std::string& name) const { return (m_dir / name).string(); }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }
  std::filesystem::path m_dir;
};

// Runs a shell command, returns its exit status and captures stdout+stderr.
struct RunResult {
  int status = -1;
  std::string output;
};
inline RunResult runCommand(const std::string& cmd) {
  RunResult r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p)
    return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p))
    r.output += buf;
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}
inline RunResult runSeaway(const std::string& args) {
  return runCommand(std::string(SEAWAY_CLI) + " " + args);
}

}  // namespace seaway::test
