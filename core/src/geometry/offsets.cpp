#include "seaway/geometry/offsets.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../common/text_fields.h"
#include "mesh_build.h"
#include "seaway/error.h"

namespace seaway::geometry {
namespace {

// A finite number, or InputError naming the file, line and column.
double parseNumber(std::string_view s, const std::string& file, int line, const std::string& key) {
  double v = 0.0;
  const auto* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
    throw InputError("'" + std::string(s) + "' is not a finite number", file, line, key);
  }
  return v;
}

// Monotone piecewise cubic Hermite interpolant (Fritsch and Carlson 1980): slopes by the
// weighted harmonic mean of Fritsch and Butland (1984, SIAM J. Sci. Stat. Comput. 5(2)), zero at
// local extrema, and the shape-preserving three-point formula at the ends (as SciPy's
// PchipInterpolator). On every interval the curve stays between its end values. Knots strictly
// increasing.
class MonotoneCubic {
 public:
  MonotoneCubic(std::vector<double> t, std::vector<double> v)
      : m_t(std::move(t)), m_v(std::move(v)), m_d(m_t.size(), 0.0) {
    const std::size_t n = m_t.size();
    if (n < 2)
      return;
    std::vector<double> h(n - 1), delta(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      h[k] = m_t[k + 1] - m_t[k];
      delta[k] = (m_v[k + 1] - m_v[k]) / h[k];
    }
    if (n == 2) {
      m_d[0] = m_d[1] = delta[0];
      return;
    }
    for (std::size_t k = 1; k + 1 < n; ++k) {
      if (delta[k - 1] * delta[k] <= 0.0)
        continue;
      const double w1 = 2.0 * h[k] + h[k - 1];
      const double w2 = h[k] + 2.0 * h[k - 1];
      m_d[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
    }
    m_d[0] = endSlope(h[0], h[1], delta[0], delta[1]);
    m_d[n - 1] = endSlope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  }

  double operator()(double t) const {
    const std::size_t n = m_t.size();
    if (n == 1)
      return m_v[0];
    const auto it = std::upper_bound(m_t.begin(), m_t.end(), t);
    const std::size_t k =
        std::clamp<std::size_t>(static_cast<std::size_t>(it - m_t.begin()), 1, n - 1) - 1;
    const double h = m_t[k + 1] - m_t[k];
    const double s = std::clamp((t - m_t[k]) / h, 0.0, 1.0);
    // Cubic Hermite basis on [t_k, t_k+1].
    const double s2 = s * s;
    const double s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * m_v[k] + (s3 - 2 * s2 + s) * h * m_d[k] +
           (-2 * s3 + 3 * s2) * m_v[k + 1] + (s3 - s2) * h * m_d[k + 1];
  }

 private:
  static double endSlope(double h0, double h1, double d0, double d1) {
    const double d = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (d * d0 <= 0.0)
      return 0.0;
    if (d0 * d1 < 0.0 && std::abs(d) > 3.0 * std::abs(d0))
      return 3.0 * d0;
    return d;
  }

  std::vector<double> m_t, m_v, m_d;
};

// A section contour part (deck -> waterline or waterline -> keel) resampled at n + 1 equal
// steps of arc length along its polyline; a part of zero length gives n + 1 copies of its
// point. The end points are kept exactly (the waterline point has z = 0). The interior points
// are then moved off the polyline, along their normals, so that each chord encloses the area
// the polyline does between its ends (the chords of a coarse girth cut the bilge: on the S175
// at 800 panels they lost 0.75 % of the displacement and put GMt 0.065 m high).
std::vector<Eigen::Vector2d> resample(const std::vector<Eigen::Vector2d>& part, int n) {
  std::vector<double> s{0.0};
  for (std::size_t k = 1; k < part.size(); ++k)
    s.push_back(s.back() + (part[k] - part[k - 1]).norm());
  std::vector<Eigen::Vector2d> out(static_cast<std::size_t>(n) + 1, part.front());
  if (!(s.back() > 0.0))
    return out;
  // Index in `part` of the first polyline vertex after each resampled point.
  std::vector<std::size_t> after(static_cast<std::size_t>(n) + 1, part.size());
  after[0] = 1;
  std::size_t k = 1;
  for (int i = 1; i < n; ++i) {
    const double t = s.back() * i / n;
    while (k + 1 < s.size() && s[k] < t)
      ++k;
    const double u = s[k] > s[k - 1] ? (t - s[k - 1]) / (s[k] - s[k - 1]) : 1.0;
    out[static_cast<std::size_t>(i)] =
        part[k - 1] + std::clamp(u, 0.0, 1.0) * (part[k] - part[k - 1]);
    after[static_cast<std::size_t>(i)] = u >= 1.0 ? k + 1 : k;
  }
  out[static_cast<std::size_t>(n)] = part.back();
  if (n < 2)
    return out;
  // The area between each chord and the polyline it spans, positive where the polyline
  // bulges out of the chord (to the left of its direction in (y, z): outward for a contour
  // running deck -> keel on the y > 0 side).
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
  };
  std::vector<double> bulge(static_cast<std::size_t>(n), 0.0);
  for (int c = 0; c < n; ++c) {
    const Eigen::Vector2d& a = out[static_cast<std::size_t>(c)];
    const Eigen::Vector2d& b = out[static_cast<std::size_t>(c) + 1];
    Eigen::Vector2d prev = a;
    double twice = 0.0;
    for (std::size_t j = after[static_cast<std::size_t>(c)];
         j < part.size() && j < after[static_cast<std::size_t>(c) + 1]; ++j) {
      twice += cross(prev - a, part[j] - a);
      prev = part[j];
    }
    twice += cross(prev - a, b - a);
    bulge[static_cast<std::size_t>(c)] = -0.5 * twice;
  }
  // Each chord's area goes to its movable ends (both interior points, or the one interior
  // point of a chord at an end), moved along the normal of the neighbours' direction, but not
  // past the part's breadth or depth (the hull keeps its beam and its keel).
  Eigen::Vector2d lo = part.front(), hi = part.front();
  for (const Eigen::Vector2d& p : part) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::vector<Eigen::Vector2d> moved = out;
  for (int i = 1; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const Eigen::Vector2d t = out[u + 1] - out[u - 1];
    const double len = t.norm();
    if (!(len > 0.0))
      continue;
    const Eigen::Vector2d normal(-t.y() / len, t.x() / len);
    const double wl = i == 1 ? 1.0 : 0.5, wr = i == n - 1 ? 1.0 : 0.5;
    const double area = wl * bulge[u - 1] + wr * bulge[u];
    const double span = 0.5 * ((out[u] - out[u - 1]).norm() + (out[u + 1] - out[u]).norm());
    if (span > 0.0)
      moved[u] = (out[u] + (area / span) * normal).cwiseMax(lo).cwiseMin(hi);
  }
  return moved;
}

// Length of a polyline.
double length(const std::vector<Eigen::Vector2d>& part) {
  double l = 0.0;
  for (std::size_t k = 1; k < part.size(); ++k)
    l += (part[k] - part[k - 1]).norm();
  return l;
}

// A section's contour in body heights (z - draft), split at the waterline.
struct SplitSection {
  std::vector<Eigen::Vector2d> above;  // deck -> waterline
  std::vector<Eigen::Vector2d> below;  // waterline -> keel
};

SplitSection splitAtWaterline(const OffsetSection& sec, double draft) {
  std::vector<Eigen::Vector2d> c;
  for (std::size_t k = 0; k < sec.y.size(); ++k)
    c.emplace_back(sec.y[k], sec.z[k] - draft);
  SplitSection out;
  if (c.empty())
    return out;
  // Close the keel on the centre plane.
  const Eigen::Vector2d keel = c[c.size() - 1];
  if (keel.x() > 0.0)
    c.emplace_back(0.0, keel.y());
  std::size_t k = 0;
  while (k < c.size() && c[k].y() > 0.0)
    ++k;
  if (k == c.size()) {
    out.above = c;
    out.below = {c.back()};
    return out;
  }
  if (k == 0) {
    out.above = {c.front()};
    out.below = c;
    return out;
  }
  // The crossing point on segment k-1 -> k, with z = 0 exactly.
  const double t = c[k - 1].y() / (c[k - 1].y() - c[k].y());
  const Eigen::Vector2d w(c[k - 1].x() + t * (c[k].x() - c[k - 1].x()), 0.0);
  out.above.assign(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(k));
  out.above.push_back(w);
  out.below.push_back(w);
  for (std::size_t j = k; j < c.size(); ++j) {
    if (j == k && (c[j] - w).norm() <= 1e-12)
      continue;
    out.below.push_back(c[j]);
  }
  return out;
}

}  // namespace

SectionOffsets parseSectionOffsets(std::string_view text, const std::string& file) {
  SectionOffsets out;
  out.file = file;
  std::map<std::string, int> column;
  int lineNo = 0;
  int headerLine = 0;
  std::size_t pos = 0;
  double apOffset = 0.0;
  bool haveAp = false;
  int apLine = 0;
  while (pos <= text.size()) {
    const auto nl = text.find('\n', pos);
    const std::string_view raw =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++lineNo;
    const std::string_view line = text::trimView(raw);
    if (line.empty())
      continue;
    if (line[0] == '#') {
      out.header.emplace_back(text::trimView(line.substr(1)));
      continue;
    }
    const std::vector<std::string> fields = text::splitFields(std::string(line));
    // The first other line names the columns.
    if (column.empty()) {
      headerLine = lineNo;
      for (std::size_t i = 0; i < fields.size(); ++i)
        column[std::string(fields[i])] = static_cast<int>(i);
      continue;
    }
    auto field = [&](std::initializer_list<const char*> names,
                     bool required) -> std::optional<std::pair<std::string, std::string_view>> {
      for (const char* name : names) {
        const auto it = column.find(name);
        if (it == column.end())
          continue;
        if (static_cast<std::size_t>(it->second) >= fields.size()) {
          throw InputError("row has no value in this column", file, lineNo, name);
        }
        // A view of the row's own field (which outlives the lambda's use of it).
        return std::pair<std::string, std::string_view>(
            name, fields[static_cast<std::size_t>(it->second)]);
      }
      if (required) {
        throw InputError("missing column (the header line names the columns)", file, headerLine,
                         *names.begin());
      }
      return std::nullopt;
    };
    const auto idField = field({"mgf_section_id", "section"}, true);
    const auto yField = field({"half_breadth_y_m"}, true);
    const auto zField = field({"z_above_BL_m"}, true);
    const auto aftField = field({"x_mgf_m_aft_of_midship"}, false);
    const auto fwdField = aftField ? aftField : field({"x_m"}, false);
    if (!fwdField)
      throw InputError("missing column", file, headerLine, "x_mgf_m_aft_of_midship");
    const auto apField = field({"x_from_AP_m"}, false);

    const double idValue = parseNumber(idField->second, file, lineNo, idField->first);
    const double x =
        parseNumber(fwdField->second, file, lineNo, fwdField->first) * (aftField ? -1.0 : 1.0);
    const double y = parseNumber(yField->second, file, lineNo, yField->first);
    const double z = parseNumber(zField->second, file, lineNo, zField->first);
    if (y < 0.0)
      throw InputError("half-breadth is negative", file, lineNo, yField->first);
    if (apField) {
      const double off = parseNumber(apField->second, file, lineNo, apField->first) - x;
      if (!haveAp) {
        apOffset = off;
        haveAp = true;
        apLine = lineNo;
      } else if (std::abs(off - apOffset) > 1e-3) {
        throw InputError(
            "x_from_AP_m - x is not the same on every row (line " + std::to_string(apLine) + ")",
            file, lineNo, apField->first);
      }
    }
    const int id = static_cast<int>(std::lround(idValue));
    // A new section starts when the id changes; sections must be contiguous.
    if (out.sections.empty() || out.sections.back().id != id) {
      for (const OffsetSection& s : out.sections) {
        if (s.id == id) {
          throw InputError("section " + std::to_string(id) +
                               " continues after another section (its rows must be contiguous)",
                           file, lineNo, idField->first);
        }
      }
      OffsetSection s;
      s.id = id;
      s.x = x;
      s.line = lineNo;
      out.sections.push_back(s);
    }
    OffsetSection& s = out.sections.back();
    if (std::abs(x - s.x) > 1e-9)
      throw InputError("x changes within section " + std::to_string(id), file, lineNo,
                       fwdField->first);
    if (!s.z.empty() && z > s.z.back() + 1e-9) {
      throw InputError("height rises towards the keel (each section runs deck -> keel)", file,
                       lineNo, zField->first);
    }
    s.y.push_back(y);
    s.z.push_back(z);
  }
  if (column.empty())
    throw InputError("no column header and no data", file, lineNo, "");
  for (const OffsetSection& s : out.sections) {
    if (s.y.size() < 2)
      throw InputError("section " + std::to_string(s.id) + " has fewer than two points", file,
                       s.line, "");
  }
  if (out.sections.size() < 2)
    throw InputError("needs at least two sections", file, lineNo, "");
  std::stable_sort(out.sections.begin(), out.sections.end(),
                   [](const OffsetSection& a, const OffsetSection& b) { return a.x < b.x; });
  for (std::size_t i = 1; i < out.sections.size(); ++i) {
    if (out.sections[i].x - out.sections[i - 1].x <= 1e-9) {
      throw InputError("two sections at the same x", file, out.sections[i].line, "");
    }
  }
  if (haveAp)
    out.lpp = 2.0 * apOffset;
  return out;
}

SectionOffsets readSectionOffsets(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("cannot open the offsets file", path);
  std::ostringstream text;
  text << in.rdbuf();
  return parseSectionOffsets(text.str(), path);
}

Mesh makeOffsetsHull(const SectionOffsets& offsets, double draft, int panels) {
  detail::requirePositive(draft, "draft");
  detail::requirePanels(panels);
  const auto& secs = offsets.sections;
  if (secs.size() < 2)
    throw InputError("needs at least two sections", offsets.file, 0, "");
  double top = -1e300;
  for (const OffsetSection& s : secs)
    top = std::max(top, s.z.front());
  if (draft >= top)
    throw InputError("draft is at or above the deck", offsets.file, 0, "draft");

  // Contours split at the waterline; the largest girths set the panel size.
  std::vector<SplitSection> split;
  double girthBelow = 0.0, girthAbove = 0.0;
  for (const OffsetSection& s : secs) {
    split.push_back(splitAtWaterline(s, draft));
    girthBelow = std::max(girthBelow, length(split.back().below));
    girthAbove = std::max(girthAbove, length(split.back().above));
  }
  const double xLength = secs.back().x - secs.front().x;
  const double h0 = std::sqrt(2.0 * std::max(girthBelow, 1e-3 * xLength) * xLength / panels);

  // Stations: every section, and equal steps of about h0 between neighbours.
  std::vector<double> xs{secs.front().x};
  for (std::size_t i = 1; i < secs.size(); ++i) {
    const std::vector<double> seg = detail::linspace(
        secs[i - 1].x, secs[i].x, detail::intervals(secs[i].x - secs[i - 1].x, h0));
    xs.insert(xs.end(), seg.begin() + 1, seg.end());
  }
  const int nx = static_cast<int>(xs.size()) - 1;
  // Girth rows: 2 nx nBelow faces below the waterline; the same girth step above.
  const int nBelow = std::max(1, static_cast<int>(std::lround(panels / (2.0 * nx))));
  const double hg = std::max(girthBelow, 1e-3 * xLength) / nBelow;
  // The dry part at the same girth step, but with at most four times the wet part's rows: a
  // damaged table (a half breadth of 200 m at the deck of a hull 0.2 m wide below the
  // waterline) asked for tens of thousands of rows and millions of vertices (41 s under the
  // fuzzer); a real hull's girth above the waterline is shorter than below.
  const int nAbove = std::min(detail::intervals(girthAbove, hg), 4 * nBelow);
  const int nRows = nAbove + nBelow + 1;

  // Each section resampled: rows 0..nAbove deck -> waterline, then on to the keel.
  std::vector<std::vector<Eigen::Vector2d>> rows(secs.size());
  for (std::size_t s = 0; s < secs.size(); ++s) {
    rows[s] = resample(split[s].above, nAbove);
    const std::vector<Eigen::Vector2d> lower = resample(split[s].below, nBelow);
    rows[s].insert(rows[s].end(), lower.begin() + 1, lower.end());
  }
  // Each girth row interpolated along x through all sections.
  std::vector<double> sx(secs.size());
  for (std::size_t s = 0; s < secs.size(); ++s)
    sx[s] = secs[s].x;
  std::vector<std::vector<Eigen::Vector2d>> grid(
      xs.size(), std::vector<Eigen::Vector2d>(static_cast<std::size_t>(nRows)));
  for (int r = 0; r < nRows; ++r) {
    std::vector<double> ys(secs.size()), zs(secs.size());
    for (std::size_t s = 0; s < secs.size(); ++s) {
      ys[s] = rows[s][static_cast<std::size_t>(r)].x();
      zs[s] = rows[s][static_cast<std::size_t>(r)].y();
    }
    const MonotoneCubic fy(sx, ys), fz(sx, zs);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      grid[i][static_cast<std::size_t>(r)] = Eigen::Vector2d(std::max(0.0, fy(xs[i])), fz(xs[i]));
    }
  }
  auto point = [&](int i, int r, double side) {
    const Eigen::Vector2d& p = grid[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)];
    return Vec3(xs[static_cast<std::size_t>(i)], side * p.x(), p.y());
  };
  const int ni = static_cast<int>(xs.size());
  Mesh m;
  // Port (x x down-the-girth = +y) and starboard sides.
  detail::addGrid(m, ni, nRows, [&](int i, int r) { return point(i, r, 1.0); });
  detail::addGrid(m, nRows, ni, [&](int r, int i) { return point(i, r, -1.0); });
  // Deck lid between the deck edges (x x y = z) and end caps (rungs down the girth from
  // starboard to port: (-z) x y = +x at the bow), all about hg apart across.
  // An even number across, so that no face straddles the centre plane (a transom or deck that
  // goes under water keeps the mesh solvable as two mirror halves).
  auto across = [&](int i, int r) {
    // At most four times the wet rows across (a damaged breadth of 828 km at the deck asked
    // for millions; a real hull's breadth is at most twice its wetted half girth).
    const int n = std::min(detail::intervals(2.0 * point(i, r, 1.0).y(), hg), 4 * nBelow);
    return n + n % 2;
  };
  detail::addLadder(
      m, ni, false, [&](int i) { return point(i, 0, -1.0); },
      [&](int i) { return point(i, 0, 1.0); }, [&](int i) { return across(i, 0); });
  for (const int i : {0, ni - 1}) {
    detail::addLadder(
        m, nRows, i == 0, [&](int r) { return point(i, r, -1.0); },
        [&](int r) { return point(i, r, 1.0); }, [&](int r) { return across(i, r); });
  }
  detail::weld(m, 1e-9 * std::max(xLength, top));
  return detail::checkedHull(std::move(m), panels);
}

}  // namespace seaway::geometry
