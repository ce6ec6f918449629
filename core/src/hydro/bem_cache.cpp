#include "seaway/hydro/bem_cache.h"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "seaway/atomic_file.h"
#include "seaway/error.h"
#include "seaway/hydro/section_loads.h"

namespace seaway::hydro {
namespace {

// 4: the excitation of format 3 and earlier had the heave-type scattering reversed. 5: the
// potential formulation and its lid (format 4 holds the source formulation's coefficients).
constexpr const char* kMagic = "seaway-bem-cache 5";

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ull;
    }
  }
  void num(double v) { bytes(&v, sizeof v); }
  void num(int v) { bytes(&v, sizeof v); }
};

void writeMat(std::ostream& o, const Mat6& m) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      o << ' ' << m(i, j);
  o << '\n';
}
void writeVec(std::ostream& o, const Vec6c& v) {
  for (int i = 0; i < 6; ++i)
    o << ' ' << v[i].real() << ' ' << v[i].imag();
  o << '\n';
}
bool readMat(std::istream& in, Mat6& m) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (!(in >> m(i, j)))
        return false;
  return true;
}
bool readVec(std::istream& in, Vec6c& v) {
  for (int i = 0; i < 6; ++i) {
    double re = 0.0, im = 0.0;
    if (!(in >> re >> im))
      return false;
    v[i] = {re, im};
  }
  return true;
}

bool readCache(const std::string& path, const std::string& key, CoefficientDatabase& db) {
  std::ifstream in(path);
  if (!in)
    return false;
  std::string line;
  std::getline(in, line);
  if (line != kMagic)
    return false;
  std::string word, k;
  in >> word >> k;
  if (word != "key" || k != key)
    return false;
  std::size_t nw = 0, nh = 0;
  in >> word >> nw;
  db.omegas.resize(nw);
  for (double& w : db.omegas)
    in >> w;
  in >> word >> nh;
  db.headings.resize(nh);
  for (double& h : db.headings)
    in >> h;
  // The omega -> 0 limit is absent in finite depth.
  int hasZero = 0;
  in >> word >> hasZero;
  if (word != "zero")
    return false;
  Mat6 a0, ainf;
  if (!readMat(in, a0) || !readMat(in, ainf))
    return false;
  db.addedMassZero.reset();
  if (hasZero == 1)
    db.addedMassZero = a0;
  db.addedMassInfinite = ainf;
  db.addedMass.resize(nw);
  db.damping.resize(nw);
  db.excitation.assign(nw, std::vector<Vec6c>(nh));
  db.scattering.assign(nw, std::vector<Vec6c>(nh));
  for (std::size_t i = 0; i < nw; ++i) {
    if (!readMat(in, db.addedMass[i]) || !readMat(in, db.damping[i]))
      return false;
    for (std::size_t j = 0; j < nh; ++j)
      if (!readVec(in, db.excitation[i][j]) || !readVec(in, db.scattering[i][j]))
        return false;
  }
  return static_cast<bool>(in);
}

void writeCache(const std::string& path, const std::string& key, const CoefficientDatabase& db) {
  std::ostringstream o;
  o.precision(17);
  o << kMagic << "\nkey " << key << "\nomegas " << db.omegas.size();
  for (double w : db.omegas)
    o << ' ' << w;
  o << "\nheadings " << db.headings.size();
  for (double h : db.headings)
    o << ' ' << h;
  o << "\nzero " << (db.addedMassZero ? 1 : 0) << '\n';
  writeMat(o, db.addedMassZero.value_or(Mat6::Zero()));
  writeMat(o, db.addedMassInfinite.value_or(Mat6::Zero()));
  for (std::size_t i = 0; i < db.omegas.size(); ++i) {
    writeMat(o, db.addedMass[i]);
    writeMat(o, db.damping[i]);
    for (std::size_t j = 0; j < db.headings.size(); ++j) {
      writeVec(o, db.excitation[i][j]);
      writeVec(o, db.scattering[i][j]);
    }
  }
  // A cache that cannot be written is no error: the next run solves again.
  try {
    AtomicFile out(path);
    out.stream() << o.str();
    out.commit();
  } catch (const Error&) {
    std::error_code ec;
    std::filesystem::remove(path + ".partial", ec);
  }
}

}  // namespace

std::string bemCacheFolder() {
  if (const char* d = std::getenv("SEAWAY_CACHE_DIR"); d && *d)
    return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::string(x) + "/seaway";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::string(h) + "/.cache/seaway";
  return {};
}

std::string bemCacheKey(const geometry::Mesh& wetted, const std::vector<double>& omegas,
                        const std::vector<double>& headings, const BemOptions& o) {
  Fnv f;
  f.bytes(kMagic, std::strlen(kMagic));
  for (const Vec3& v : wetted.vertices()) {
    f.num(v.x());
    f.num(v.y());
    f.num(v.z());
  }
  for (const geometry::Face& face : wetted.faces()) {
    for (int i = 0; i < 4; ++i)
      f.num(face.v[static_cast<std::size_t>(i)]);
  }
  f.num(static_cast<int>(omegas.size()));
  for (double w : omegas)
    f.num(w);
  f.num(static_cast<int>(headings.size()));
  for (double h : headings)
    f.num(h);
  f.num(o.rho);
  f.num(o.g);
  f.num(o.depth);
  f.num(o.referencePoint.x());
  f.num(o.referencePoint.y());
  f.num(o.referencePoint.z());
  f.num(o.useSymmetry ? 1 : 0);
  f.num(o.lid ? 1 : 0);
  f.num(o.lidDepth);
  f.num(o.limits ? 1 : 0);
  f.num(static_cast<int>(o.formulation));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(f.h));
  return buf;
}

namespace {

// The cache folder made if need be, or "" where it cannot be used (no cache then).
std::string usableCacheFolder() {
  const std::string folder = bemCacheFolder();
  if (folder.empty())
    return "";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  return !ec && std::filesystem::is_directory(folder, ec) ? folder : "";
}

}  // namespace

CachedCoefficients cachedBem(const geometry::Mesh& wetted, const std::vector<double>& omegas,
                             const std::vector<double>& headings, const BemOptions& options) {
  CachedCoefficients out;
  const std::string key = bemCacheKey(wetted, omegas, headings, options);
  if (const std::string folder = usableCacheFolder(); !folder.empty())
    out.cacheFile = folder + "/bem-" + key + ".txt";
  if (!out.cacheFile.empty()) {
    CoefficientDatabase db;
    if (readCache(out.cacheFile, key, db)) {
      db.rho = options.rho;
      db.g = options.g;
      out.database = std::move(db);
      out.fromCache = true;
      return out;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const BemResult r = solveBem(wetted, omegas, headings, options);
  out.solveSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.database = makeDatabase(r, Mat6::Zero(), options.rho, options.g, 1.0);
  if (!out.cacheFile.empty())
    writeCache(out.cacheFile, key, out.database);
  return out;
}

CachedParts cachedPartDatabases(const geometry::Mesh& wetted, const std::vector<double>& omegas,
                                const std::vector<double>& headings, const BemOptions& options,
                                const std::vector<double>& stations, double neutralAxisZ,
                                const Mat3& bodyAxes) {
  CachedParts out;
  Fnv f;
  const std::string base = bemCacheKey(wetted, omegas, headings, options);
  f.bytes(base.data(), base.size());
  f.bytes("parts", 5);
  f.num(static_cast<int>(stations.size()));
  for (double x : stations)
    f.num(x);
  f.num(neutralAxisZ);
  for (int i = 0; i < 9; ++i)
    f.num(bodyAxes(i / 3, i % 3));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(f.h));
  const std::string key = buf;
  const std::size_t nc = stations.size() + 1;
  std::vector<std::string> files;
  if (const std::string folder = usableCacheFolder(); !folder.empty())
    for (std::size_t k = 0; k < nc; ++k)
      files.push_back(folder + "/bem-" + key + "-part" + std::to_string(k) + ".txt");
  if (!files.empty()) {
    std::vector<CoefficientDatabase> parts(nc);
    bool all = true;
    for (std::size_t k = 0; k < nc && all; ++k)
      all = readCache(files[k], key + "-part" + std::to_string(k), parts[k]);
    if (all) {
      for (CoefficientDatabase& db : parts) {
        db.rho = options.rho;
        db.g = options.g;
        db.depth = options.depth;
        db.addedMassZero.reset();
        db.addedMassInfinite.reset();
      }
      out.parts = std::move(parts);
      out.fromCache = true;
      return out;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  BemOptions o = options;
  o.keepPanelPotentials = true;
  const BemResult r = solveBem(wetted, omegas, headings, o);
  const SectionCuts cuts(wetted, bodyAxes, options.referencePoint, stations, neutralAxisZ);
  out.parts = partDatabases(cuts, wetted, r, options.rho, options.g, options.depth);
  out.solveSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (std::size_t k = 0; k < files.size(); ++k)
    writeCache(files[k], key + "-part" + std::to_string(k), out.parts[k]);
  return out;
}

namespace {

constexpr const char kPanelMagic[16] = "seaway-panels 1";

// The payload: the counts, frequencies and headings, then per frequency the radiation
// (faces x 6) and scattering (faces x headings) pressures, column-major, real and imaginary.
void panelPayload(const PanelPressureTable& t, std::vector<double>& out) {
  out.clear();
  out.push_back(double(t.faces()));
  out.push_back(double(t.omegas.size()));
  out.push_back(double(t.headings.size()));
  out.insert(out.end(), t.omegas.begin(), t.omegas.end());
  out.insert(out.end(), t.headings.begin(), t.headings.end());
  for (std::size_t i = 0; i < t.omegas.size(); ++i)
    for (const Eigen::MatrixXcd* m : {&t.radiation[i], &t.scattering[i]}) {
      const auto* d = reinterpret_cast<const double*>(m->data());
      out.insert(out.end(), d, d + 2 * m->size());
    }
}

bool readPanelTable(const std::string& path, const std::string& key, PanelPressureTable& t) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return false;
  char magic[16] = {}, k[16] = {};
  std::uint64_t count = 0, hash = 0;
  if (!in.read(magic, 16) || std::memcmp(magic, kPanelMagic, 16) != 0 || !in.read(k, 16) ||
      std::string(k, 16) != key || !in.read(reinterpret_cast<char*>(&count), sizeof count))
    return false;
  const Eigen::Index nf = t.faces();
  const std::size_t nw = t.omegas.size(), nh = t.headings.size();
  const std::uint64_t expected = 3 + nw + nh + nw * std::uint64_t(nf) * (6 + nh) * 2;
  if (count != expected)
    return false;
  std::vector<double> data(count);
  if (!in.read(reinterpret_cast<char*>(data.data()), std::streamsize(count * sizeof(double))) ||
      !in.read(reinterpret_cast<char*>(&hash), sizeof hash))
    return false;
  Fnv f;
  f.bytes(data.data(), data.size() * sizeof(double));
  if (f.h != hash || data[0] != double(nf) || data[1] != double(nw) || data[2] != double(nh))
    return false;
  std::size_t at = 3;
  for (std::size_t i = 0; i < nw; ++i)
    if (data[at++] != t.omegas[i])
      return false;
  for (std::size_t h = 0; h < nh; ++h)
    if (data[at++] != t.headings[h])
      return false;
  t.radiation.assign(nw, Eigen::MatrixXcd(nf, 6));
  t.scattering.assign(nw, Eigen::MatrixXcd(nf, Eigen::Index(nh)));
  for (std::size_t i = 0; i < nw; ++i)
    for (Eigen::MatrixXcd* m : {&t.radiation[i], &t.scattering[i]}) {
      const std::size_t n = 2 * std::size_t(m->size());
      std::memcpy(reinterpret_cast<double*>(m->data()), data.data() + at, n * sizeof(double));
      at += n;
    }
  return true;
}

void writePanelTable(const std::string& path, const std::string& key, const PanelPressureTable& t) {
  std::vector<double> data;
  panelPayload(t, data);
  Fnv f;
  f.bytes(data.data(), data.size() * sizeof(double));
  const std::uint64_t count = data.size(), hash = f.h;
  try {
    AtomicFile out(path);
    out.stream().write(kPanelMagic, 16);
    out.stream().write(key.data(), 16);
    out.stream().write(reinterpret_cast<const char*>(&count), sizeof count);
    out.stream().write(reinterpret_cast<const char*>(data.data()),
                       std::streamsize(data.size() * sizeof(double)));
    out.stream().write(reinterpret_cast<const char*>(&hash), sizeof hash);
    out.commit();
  } catch (const Error&) {
    std::error_code ec;
    std::filesystem::remove(path + ".partial", ec);
  }
}

}  // namespace

CachedPanelTable cachedPanelPressureTable(const geometry::Mesh& wetted,
                                          const std::vector<double>& omegas,
                                          const std::vector<double>& headings,
                                          const BemOptions& options) {
  CachedPanelTable out;
  BemOptions o = options;
  o.keepPanelPotentials = true;
  o.limits = false;
  const std::string key = bemCacheKey(wetted, omegas, headings, o);
  if (const std::string folder = usableCacheFolder(); !folder.empty())
    out.cacheFile = folder + "/bem-" + key + "-panels.bin";
  if (!out.cacheFile.empty()) {
    // The geometry from the mesh, the pressures from the file.
    BemResult shape;
    shape.headings = headings;
    out.table = panelPressureTable(wetted, shape, o);
    out.table.omegas = omegas;
    if (readPanelTable(out.cacheFile, key, out.table)) {
      out.fromCache = true;
      return out;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const BemResult r = solveBem(wetted, omegas, headings, o);
  out.table = panelPressureTable(wetted, r, o);
  out.solveSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!out.cacheFile.empty())
    writePanelTable(out.cacheFile, key, out.table);
  return out;
}

}  // namespace seaway::hydro
