// WAMIT .1 / .3 / .hst writers and readers (wamit.h).
#include "seaway/hydro/wamit.h"
#include <charconv>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "seaway/atomic_file.h"
#include "seaway/error.h"
#include "seaway/units.h"

namespace seaway::hydro {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;

// Exponents of L (wamit.h).
int massExponent(int i, int j) {
  return 3 + (i >= 3) + (j >= 3);
}
int forceExponent(int i) {
  return 2 + (i >= 3);
}
int restoringExponent(int i, int j) {
  return 2 + (i >= 3) + (j >= 3);
}

// printf's %W.PE in the C locale whatever the process's (std::to_chars), right-aligned.
std::string sci(double v, int width, int precision = 6) {
  char buf[64];
  auto [end, ec] =
      std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, precision);
  std::string s(buf, ec == std::errc() ? end : buf);
  // to_chars writes e+00; WAMIT files (and printf) write E+00 with at least two digits.
  for (char& c : s)
    if (c == 'e')
      c = 'E';
  return std::string(static_cast<std::size_t>(std::max<int>(0, width - int(s.size()))), ' ') + s;
}
std::string integer(int v, int width) {
  const std::string s = std::to_string(v);
  return std::string(static_cast<std::size_t>(std::max<int>(0, width - int(s.size()))), ' ') + s;
}

// The numbers of a data line (at least `columns` of them), or none for a line that is not
// data: blank, or not starting with a number (a header or comment some tools write). A line
// that starts with a number is data, and a malformed or non-finite field in it, or too few
// fields, is an InputError naming the line.
std::optional<std::vector<double>> dataLine(const std::string& line, std::size_t columns,
                                            const std::string& path, int lineNo) {
  std::istringstream in(line);
  std::vector<double> out;
  std::string tok;
  while (in >> tok) {
    const auto number = leadingNumber(tok);
    if (!number || !number->second.empty()) {
      if (out.empty())
        return std::nullopt;
      throw InputError("'" + tok + "' is not a number", path, lineNo);
    }
    const double v = number->first;
    if (!std::isfinite(v))
      throw InputError("'" + tok + "' is not a finite number", path, lineNo);
    out.push_back(v);
  }
  if (out.empty())
    return std::nullopt;
  if (out.size() < columns) {
    throw InputError("expected at least " + std::to_string(columns) + " numbers, found " +
                         std::to_string(out.size()),
                     path, lineNo);
  }
  return out;
}

// A mode index 1..6 of a data line, as 0..5.
int modeIndex(double v, const std::string& path, int lineNo, const char* key) {
  if (!(v >= 1.0 && v <= 6.0) || v != std::floor(v))
    throw InputError("mode index out of 1..6", path, lineNo, key);
  return static_cast<int>(v) - 1;
}

int indexOf(std::vector<double>& keys, double value) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (std::abs(keys[i] - value) <= 1e-6 * std::max(1.0, std::abs(value)))
      return int(i);
  }
  keys.push_back(value);
  return int(keys.size()) - 1;
}

double omegaOfPeriod(double per) {
  return 2.0 * kPi / per;
}

}  // namespace

CoefficientDatabase makeDatabase(const BemResult& result, const Mat6& restoring, double rho,
                                 double g, double length) {
  CoefficientDatabase db;
  db.rho = rho;
  db.g = g;
  db.length = length;
  db.headings = result.headings;
  for (const BemFrequency& f : result.frequencies) {
    db.omegas.push_back(f.omega);
    db.addedMass.push_back(f.addedMass);
    db.damping.push_back(f.damping);
    db.excitation.push_back(f.excitation);
    db.scattering.push_back(f.scattering);
  }
  db.addedMassZero = result.addedMassZero;
  db.addedMassInfinite = result.addedMassInfinite;
  db.restoring = restoring;
  return db;
}

void writeWamit1(const std::string& path, const CoefficientDatabase& db) {
  AtomicFile file(path);
  std::ostream& f = file.stream();
  const double rho = db.rho, len = db.length;
  // The omega = 0 (PER = -1) and omega = infinity (PER = 0) rows: added mass only.
  auto limit = [&](const std::optional<Mat6>& a, double per) {
    if (!a)
      return;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        f << sci(per, 14) << ' ' << integer(i + 1, 5) << ' ' << integer(j + 1, 5) << ' '
          << sci((*a)(i, j) / (rho * std::pow(len, massExponent(i, j))), 14) << '\n';
  };
  limit(db.addedMassZero, -1.0);
  limit(db.addedMassInfinite, 0.0);
  for (std::size_t w = 0; w < db.omegas.size(); ++w) {
    const double om = db.omegas[w];
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const double scale = rho * std::pow(len, massExponent(i, j));
        f << sci(2.0 * kPi / om, 14) << ' ' << integer(i + 1, 5) << ' ' << integer(j + 1, 5) << ' '
          << sci(db.addedMass[w](i, j) / scale, 14) << ' '
          << sci(db.damping[w](i, j) / (scale * om), 14) << '\n';
      }
    }
  }
  file.commit();
}

void writeWamit3(const std::string& path, const CoefficientDatabase& db) {
  AtomicFile file(path);
  std::ostream& f = file.stream();
  for (std::size_t w = 0; w < db.omegas.size(); ++w) {
    for (std::size_t h = 0; h < db.headings.size(); ++h) {
      for (int i = 0; i < 6; ++i) {
        const std::complex<double> x =
            db.excitation[w][h][i] / (db.rho * db.g * std::pow(db.length, forceExponent(i)));
        f << sci(2.0 * kPi / db.omegas[w], 14) << ' ' << sci(db.headings[h] * kDeg, 14) << ' '
          << integer(i + 1, 5) << ' ' << sci(std::abs(x), 14) << ' ' << sci(std::arg(x) * kDeg, 14)
          << ' ' << sci(x.real(), 14) << ' ' << sci(x.imag(), 14) << '\n';
      }
    }
  }
  file.commit();
}

void writeWamitHst(const std::string& path, const CoefficientDatabase& db) {
  AtomicFile file(path);
  std::ostream& f = file.stream();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      f << integer(i + 1, 5) << ' ' << integer(j + 1, 5) << ' '
        << sci(db.restoring(i, j) / (db.rho * db.g * std::pow(db.length, restoringExponent(i, j))),
               14)
        << '\n';
  file.commit();
}

void writeWamit(const std::string& prefix, const CoefficientDatabase& db) {
  writeWamit1(prefix + ".1", db);
  writeWamit3(prefix + ".3", db);
  writeWamitHst(prefix + ".hst", db);
}

void readWamit1(const std::string& path, CoefficientDatabase& db) {
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open " + path, path);
  std::string line;
  int lineNo = 0;
  std::vector<double> omegas;
  std::map<int, std::pair<Mat6, Mat6>> rows;
  Mat6 zero = Mat6::Zero(), inf = Mat6::Zero();
  bool haveZero = false, haveInf = false;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto row = dataLine(line, 4, path, lineNo);
    if (!row)
      continue;
    const std::vector<double>& v = *row;
    const int i = modeIndex(v[1], path, lineNo, "I"), j = modeIndex(v[2], path, lineNo, "J");
    const double scale = db.rho * std::pow(db.length, massExponent(i, j));
    const double per = v[0];
    if (per < 0.0 || per == 0.0) {
      (per < 0.0 ? zero : inf)(i, j) = v[3] * scale;
      (per < 0.0 ? haveZero : haveInf) = true;
      continue;
    }
    if (v.size() < 5)
      throw InputError("missing damping column", path, lineNo, "B");
    const double om = omegaOfPeriod(per);
    const int w = indexOf(omegas, om);
    auto& [a, b] = rows.try_emplace(w, Mat6::Zero(), Mat6::Zero()).first->second;
    a(i, j) = v[3] * scale;
    b(i, j) = v[4] * scale * om;
  }
  // Sort by frequency.
  std::vector<int> order(omegas.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = int(k);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return omegas[a] < omegas[b]; });
  db.omegas.clear();
  db.addedMass.clear();
  db.damping.clear();
  for (int k : order) {
    db.omegas.push_back(omegas[k]);
    db.addedMass.push_back(rows[k].first);
    db.damping.push_back(rows[k].second);
  }
  if (haveZero)
    db.addedMassZero = zero;
  if (haveInf)
    db.addedMassInfinite = inf;
  // An empty or binary file, or one with the PER = -1 / 0 limits alone, gives no frequency.
  if (db.omegas.empty())
    throw InputError(
        "no added mass and damping at any wave period (data lines: PER I J A B, "
        "PER > 0)",
        path, 0, "PER");
}

void readWamit3(const std::string& path, CoefficientDatabase& db) {
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open " + path, path);
  std::string line;
  int lineNo = 0;
  std::vector<double> headings = db.headings;
  std::map<std::pair<int, int>, Vec6c> values;
  std::vector<double> omegas = db.omegas;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto row = dataLine(line, 7, path, lineNo);
    if (!row)
      continue;
    const std::vector<double>& v = *row;
    const int i = modeIndex(v[2], path, lineNo, "I");
    if (!(v[0] > 0.0))
      continue;
    const int w = indexOf(omegas, omegaOfPeriod(v[0]));
    const int h = indexOf(headings, v[1] / kDeg);
    const double scale = db.rho * db.g * std::pow(db.length, forceExponent(i));
    values.try_emplace({w, h}, Vec6c::Zero()).first->second[i] =
        std::complex<double>(v[5], v[6]) * scale;
  }
  if (omegas.size() != db.omegas.size() && !db.omegas.empty())
    throw InputError("frequencies differ from the .1 file", path, 0, "PER");
  db.omegas = omegas;
  db.headings = headings;
  db.excitation.assign(omegas.size(), std::vector<Vec6c>(headings.size(), Vec6c::Zero()));
  for (const auto& [key, x] : values)
    db.excitation[key.first][key.second] = x;
}

void readWamitHst(const std::string& path, CoefficientDatabase& db) {
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open " + path, path);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto row = dataLine(line, 3, path, lineNo);
    if (!row)
      continue;
    const std::vector<double>& v = *row;
    const int i = modeIndex(v[0], path, lineNo, "I"), j = modeIndex(v[1], path, lineNo, "J");
    db.restoring(i, j) = v[2] * db.rho * db.g * std::pow(db.length, restoringExponent(i, j));
  }
}

CoefficientDatabase readWamit(const std::string& prefix, double rho, double g, double length) {
  CoefficientDatabase db;
  db.rho = rho;
  db.g = g;
  db.length = length;
  readWamit1(prefix + ".1", db);
  // The excitation is not optional: without it a run would have no diffraction force, and
  // nothing would say so.
  if (!std::filesystem::exists(prefix + ".3"))
    throw InputError("no such file: the excitation (.3) must lie beside the .1", prefix + ".3");
  readWamit3(prefix + ".3", db);
  if (db.excitation.empty() || db.headings.empty())
    throw InputError("no excitation at any period and heading", prefix + ".3", 0, "PER");
  if (std::filesystem::exists(prefix + ".hst"))
    readWamitHst(prefix + ".hst", db);
  return db;
}

}  // namespace seaway::hydro
