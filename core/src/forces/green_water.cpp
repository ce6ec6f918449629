#include "seaway/forces/green_water.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "seaway/error.h"
#include "seaway/system/model.h"
#include "seaway/waves/wave_field.h"

namespace seaway::forces {
namespace {

// Villemonte's submergence factor for heads hi >= lo above a crest.
double submergence(double hi, double lo) {
  if (lo <= 0.0)
    return 1.0;
  return std::pow(std::max(0.0, 1.0 - std::pow(lo / hi, 1.5)), 0.385);
}

GreenWaterDeck deckOf(int nx, int ny, double xAft, double xFore, double breadth, double height,
                      double camber, const std::vector<double>& halfBreadths) {
  if (!(xFore > xAft) || !(breadth > 0.0))
    throw InputError("green water: the deck has no extent");
  if (!std::isfinite(xFore - xAft) || !std::isfinite(breadth) || !std::isfinite(height) ||
      !std::isfinite(camber) || (xFore - xAft) / nx <= 0.0 || breadth / ny <= 0.0)
    throw InputError("green water: the deck's size is not a finite length");
  GreenWaterDeck d;
  d.grid.nx = nx;
  d.grid.ny = ny;
  d.grid.dx = (xFore - xAft) / nx;
  d.grid.dy = breadth / ny;
  d.grid.x0 = xAft;
  d.grid.y0 = -0.5 * breadth;
  d.height = height;
  const auto n = static_cast<std::size_t>(nx * ny);
  d.open.assign(n, 0);
  d.bed.assign(n, 0.0);
  int open = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const auto k = static_cast<std::size_t>(d.grid.index(i, j));
      const double hb = halfBreadths[static_cast<std::size_t>(i)];
      const double y = d.grid.cellY(j);
      if (hb > 0.0 && std::abs(y) <= hb) {
        d.open[k] = 1;
        ++open;
        const double e = y / hb;
        d.bed[k] = camber * (1.0 - e * e);
      }
    }
  if (open == 0)
    throw InputError("green water: no cell of the deck grid lies on the deck");
  return d;
}

}  // namespace

GreenWaterDeck rectangularDeck(int nx, int ny, double xAft, double xFore, double breadth,
                               double height, double camber) {
  return deckOf(nx, ny, xAft, xFore, breadth, height, camber,
                std::vector<double>(static_cast<std::size_t>(nx), 0.5 * breadth));
}

GreenWaterDeck deckFromHull(const geometry::Mesh& hull, int nx, int ny, double height,
                            double camber, const double* xAft, const double* xFore,
                            const double* breadth) {
  if (hull.empty())
    throw InputError("green water: the deck comes from the hull, and there is no hull mesh");
  const auto& v = hull.vertices();
  double x0 = v[0].x(), x1 = v[0].x();
  for (const Vec3& p : v) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
  }
  if (xAft)
    x0 = *xAft;
  if (xFore)
    x1 = *xFore;
  if (!(x1 > x0))
    throw InputError("green water: the deck has no length");
  // The deck edge of each station: the half-breadth at the top of the hull's section there
  // (the points where the edges of the faces cross the station's plane).
  std::vector<double> half(static_cast<std::size_t>(nx), 0.0);
  const double dx = (x1 - x0) / nx;
  for (int i = 0; i < nx; ++i) {
    const double xs = x0 + (i + 0.5) * dx;
    double top = -1e300, hb = 0.0;
    std::vector<std::pair<double, double>> pts;  // (z, |y|)
    for (const geometry::Face& f : hull.faces()) {
      const int m = f.size();
      for (int e = 0; e < m; ++e) {
        const Vec3& a = v[static_cast<std::size_t>(f.v[static_cast<std::size_t>(e)])];
        const Vec3& b = v[static_cast<std::size_t>(f.v[static_cast<std::size_t>((e + 1) % m)])];
        if ((a.x() - xs) * (b.x() - xs) > 0.0 || a.x() == b.x())
          continue;
        const double s = (xs - a.x()) / (b.x() - a.x());
        const Vec3 p = a + s * (b - a);
        pts.emplace_back(p.z(), std::abs(p.y()));
        top = std::max(top, p.z());
      }
    }
    const double band = 0.02 * std::max(1.0, std::abs(top));
    for (const auto& [z, y] : pts)
      if (z >= top - band)
        hb = std::max(hb, y);
    half[static_cast<std::size_t>(i)] = hb;
  }
  double b = breadth ? *breadth : 2.0 * *std::max_element(half.begin(), half.end());
  if (breadth)
    std::fill(half.begin(), half.end(), 0.5 * b);
  return deckOf(nx, ny, x0, x1, b, height, camber, half);
}

GreenWaterForce::GreenWaterForce(GreenWaterDeck deck, double rho, double g)
    : m_deck(std::move(deck)), m_rho(rho), m_g(g), m_start(m_deck.grid, m_deck.open, m_deck.bed) {
  Water& st = m_start;
  const ShallowWaterGrid& gr = m_deck.grid;
  if (m_deck.breakwaterFace > 0 && m_deck.breakwaterFace < gr.nx)
    for (int j = 0; j < gr.ny; ++j)
      st.sw.setWallX(m_deck.breakwaterFace, j);
  // The deck's edge: every face of an open cell towards a closed cell or out of the grid.
  for (int j = 0; j < gr.ny; ++j)
    for (int i = 0; i < gr.nx; ++i) {
      const int k = gr.index(i, j);
      if (!st.sw.open(k))
        continue;
      auto closed = [&](int ii, int jj) {
        return ii < 0 || jj < 0 || ii >= gr.nx || jj >= gr.ny || !st.sw.open(gr.index(ii, jj));
      };
      const double x = gr.cellX(i), y = gr.cellY(j);
      if (closed(i - 1, j))
        m_edges.push_back({k, -1.0, 0.0, gr.dy, x - 0.5 * gr.dx, y, -1, 0.0});
      if (closed(i + 1, j))
        m_edges.push_back({k, 1.0, 0.0, gr.dy, x + 0.5 * gr.dx, y, -1, 0.0});
      if (closed(i, j - 1))
        m_edges.push_back({k, 0.0, -1.0, gr.dx, x, y - 0.5 * gr.dy, -1, 0.0});
      if (closed(i, j + 1))
        m_edges.push_back({k, 0.0, 1.0, gr.dx, x, y + 0.5 * gr.dy, -1, 0.0});
    }
  // Freeing ports on the side edges within their span, the area shared by length.
  for (std::size_t p = 0; p < m_deck.ports.size(); ++p) {
    const GreenWaterDeck::Port& port = m_deck.ports[p];
    for (int side : {1, -1}) {
      if (port.side != 0 && port.side != side)
        continue;
      double length = 0.0;
      std::vector<std::size_t> mine;
      for (std::size_t e = 0; e < m_edges.size(); ++e) {
        const Edge& ed = m_edges[e];
        if (ed.ny * side > 0.5 && ed.x >= port.xAft && ed.x <= port.xFore && ed.port < 0) {
          mine.push_back(e);
          length += ed.length;
        }
      }
      if (mine.empty())
        throw InputError("green water: a freeing port spans no part of the deck's side");
      for (std::size_t e : mine) {
        m_edges[e].port = static_cast<int>(p);
        m_edges[e].portArea = port.area * m_edges[e].length / length;
      }
    }
  }
  for (int k = 0; k < gr.cells(); ++k)
    if (st.sw.open(k))
      st.sw.h()[static_cast<std::size_t>(k)] =
          std::max(0.0, m_deck.initialDepth - m_deck.bed[static_cast<std::size_t>(k)]);
  st.hu0.assign(static_cast<std::size_t>(gr.cells()), 0.0);
  st.hv0 = st.hu0;
  st.outRequest = st.hu0;
  st.gn = m_g;
  st.edges = m_edges.size();
  updateDistribution(st);
}

std::unique_ptr<system::ModelData> GreenWaterForce::makeData() const {
  return std::make_unique<Water>(m_start);
}

Vec3 GreenWaterForce::cellPosition(const Water& st, int k) const {
  const ShallowWaterGrid& gr = m_deck.grid;
  const int i = k % gr.nx, j = k / gr.nx;
  const auto kk = static_cast<std::size_t>(k);
  return {gr.cellX(i), gr.cellY(j), m_deck.height + m_deck.bed[kk] + 0.5 * st.sw.h()[kk]};
}

void GreenWaterForce::updateDistribution(Water& st) const {
  const ShallowWaterGrid& gr = m_deck.grid;
  const double area = gr.dx * gr.dy;
  st.mass = 0.0;
  st.first.setZero();
  st.second.setZero();
  double load = 0.0;
  for (int k = 0; k < gr.cells(); ++k) {
    const double h = st.sw.h()[static_cast<std::size_t>(k)];
    if (h <= 0.0)
      continue;
    const double mk = m_rho * area * h;
    const Vec3 r = cellPosition(st, k);
    st.mass += mk;
    st.first += mk * r;
    st.second += mk * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    load += mk * st.gn;
  }
  st.deckLoad = load;
  double bw = 0.0;
  const int i = m_deck.breakwaterFace;
  if (i > 0 && i < gr.nx)
    for (int j = 0; j < gr.ny; ++j) {
      const double ha = st.sw.h()[static_cast<std::size_t>(gr.index(i - 1, j))];
      const double hf = st.sw.h()[static_cast<std::size_t>(gr.index(i, j))];
      bw += 0.5 * m_rho * st.gn * (ha * ha - hf * hf) * gr.dy;
    }
  st.breakwaterLoad = bw;
}

void GreenWaterForce::evaluate(const system::StageContext& ctx, system::StageOutput& out) const {
  const Water& st = ctx.dataAs<Water>();
  if (st.mass <= 0.0)
    return;
  const Vec3 v = ctx.ship.nu.head<3>();
  const Vec3 w = ctx.ship.nu.tail<3>();
  const Vec3 gB = ctx.ship.R_EB.transpose() * Vec3(0.0, 0.0, -m_g);
  // The water as point masses moving with the deck (Fossen 2011, eqs. 3.44 and 3.63).
  auto M = out.M;
  M.block<3, 3>(0, 0) += st.mass * Mat3::Identity();
  M.block<3, 3>(0, 3) -= skew(st.first);
  M.block<3, 3>(3, 0) += skew(st.first);
  M.block<3, 3>(3, 3) += st.second;
  const Vec3 wv = w.cross(v);
  out.f.head<3>() += st.mass * (gB - wv) - w.cross(w.cross(st.first)) - st.relForce;
  out.f.segment<3>(3) +=
      st.first.cross(gB) - st.first.cross(wv) - w.cross(st.second * w) - st.relMoment;
}

Vec6 GreenWaterForce::restingLoad(const Water& st, const system::ShipKinematics& ship) const {
  const Vec3 gB = ship.R_EB.transpose() * Vec3(0.0, 0.0, -m_g);
  Vec6 f;
  f.head<3>() = st.mass * gB - st.relForce;
  f.tail<3>() = st.first.cross(gB) - st.relMoment;
  return f;
}

void GreenWaterForce::exchange(Water& st, const system::StageContext& ctx, double dt,
                               double gn) const {
  const ShallowWaterGrid& gr = m_deck.grid;
  const double area = gr.dx * gr.dy;
  const system::ShipKinematics& s = ctx.ship;
  const Vec3 p = s.eta.head<3>();
  const Vec3 v = s.nu.head<3>();
  const Vec3 w = s.nu.tail<3>();
  const double ramp = s.model ? s.model->rampFactor(s.t) : 1.0;
  std::fill(st.outRequest.begin(), st.outRequest.end(), 0.0);
  std::vector<Water::Flow>& flows = st.flows;
  flows.assign(m_edges.size(), {0.0, Eigen::Vector2d::Zero()});
  for (std::size_t e = 0; e < m_edges.size(); ++e) {
    const Edge& ed = m_edges[e];
    const auto k = static_cast<std::size_t>(ed.cell);
    const double h = st.sw.h()[k];
    const double bed = m_deck.bed[k];
    const Vec3 rDeck(ed.x, ed.y, m_deck.height + bed);
    const Vec3 rCrest = rDeck + Vec3(0.0, 0.0, m_deck.bulwark);
    const Vec3 pCrest = p + s.R_EB * rCrest;
    const Vec3 pDeck = p + s.R_EB * rDeck;
    const double zeta = s.waves ? ramp * s.waves->elevation(s.t, pCrest.x(), pCrest.y()) : 0.0;
    const double hOut = zeta - pCrest.z();
    const double hIn = h - m_deck.bulwark;
    double q = 0.0;  // volume per unit length and time, + in
    const double hi = std::max(hOut, hIn);
    if (hi > 0.0) {
      const double lo = std::min(hOut, hIn);
      if (hOut > hIn)
        q = m_deck.inflowCoefficient * std::sqrt(m_g) * std::pow(hOut, 1.5) * submergence(hi, lo);
      else
        q = -m_deck.outflowCoefficient * std::sqrt(gn) * std::pow(hIn, 1.5) * submergence(hi, lo);
    }
    double volume = q * ed.length * dt;
    if (ed.port >= 0) {
      const GreenWaterDeck::Port& port = m_deck.ports[static_cast<std::size_t>(ed.port)];
      const double outside = std::max(0.0, zeta - pDeck.z());
      const double head = h - outside;
      if (head > 0.0)
        volume -= port.cd * ed.portArea * std::sqrt(2.0 * gn * head) * dt;
      else if (head < 0.0 && !port.nonReturn)
        volume += port.cd * ed.portArea * std::sqrt(2.0 * m_g * -head) * dt;
    }
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    if (volume > 0.0) {
      // The sea's velocity relative to the deck, its inward part at least Ritter's.
      Vec3 rel = -(v + w.cross(rCrest));
      if (s.waves)
        rel += ramp * s.R_EB.transpose() * s.waves->velocity(s.t, pCrest);
      const Eigen::Vector2d nIn(-ed.nx, -ed.ny);
      Eigen::Vector2d r2(rel.x(), rel.y());
      const double un = r2.dot(nIn);
      const double ritter = (2.0 / 3.0) * std::sqrt(m_g * std::max(hOut, 0.0));
      u = r2 + (std::max(un, ritter) - un) * nIn;
    } else if (volume < 0.0) {
      st.outRequest[k] += -volume;
      if (h > ShallowWater::kDryDepth)
        u = Eigen::Vector2d(st.sw.hu()[k], st.sw.hv()[k]) / h;
    }
    flows[e] = {volume, u};
  }
  // No cell gives more than it holds.
  for (std::size_t e = 0; e < m_edges.size(); ++e) {
    Water::Flow& f = flows[e];
    const auto k = static_cast<std::size_t>(m_edges[e].cell);
    if (f.volume < 0.0) {
      const double have = st.sw.h()[k] * area;
      if (st.outRequest[k] > have)
        f.volume *= have / st.outRequest[k];
    }
  }
  for (std::size_t e = 0; e < m_edges.size(); ++e) {
    const Water::Flow& f = flows[e];
    if (f.volume == 0.0)
      continue;
    const auto k = static_cast<std::size_t>(m_edges[e].cell);
    st.sw.h()[k] = std::max(0.0, st.sw.h()[k] + f.volume / area);
    st.sw.hu()[k] += f.volume * f.u.x() / area;
    st.sw.hv()[k] += f.volume * f.u.y() / area;
    if (f.volume > 0.0)
      st.inflow += f.volume;
    else
      st.outflow -= f.volume;
    if (st.sw.h()[k] <= ShallowWater::kDryDepth) {
      st.sw.hu()[k] = 0.0;
      st.sw.hv()[k] = 0.0;
    }
  }
}

void GreenWaterForce::afterStep(const system::StageContext& ctx, double dt) const {
  if (!(dt > 0.0))
    return;
  Water& st = ctx.dataAs<Water>();
  const system::ShipKinematics& s = ctx.ship;
  const Vec3 v = s.nu.head<3>();
  const Vec3 w = s.nu.tail<3>();
  const Vec6 nuDot = st.havePrev ? Vec6((s.nu - st.nuPrev) / dt) : Vec6::Zero();
  st.nuPrev = s.nu;
  st.havePrev = true;
  const Vec3 alpha = nuDot.tail<3>();
  const Vec3 aO = nuDot.head<3>() + w.cross(v);
  const ShallowWaterGrid& gr = m_deck.grid;
  const Vec3 rc(gr.x0 + 0.5 * gr.nx * gr.dx, gr.y0 + 0.5 * gr.ny * gr.dy, m_deck.height);
  const Vec3 gB = s.R_EB.transpose() * Vec3(0.0, 0.0, -m_g);
  const Vec3 geff = gB - (aO + alpha.cross(rc) + w.cross(w.cross(rc)));
  ShallowWaterForcing f;
  f.gn = std::max(-geff.z(), 0.05 * m_g);
  f.a0 = geff.head<2>();
  f.centre = rc.head<2>();
  const Mat3 grad = -(skew(alpha) + skew(w) * skew(w));
  f.gradient = grad.topLeftCorner<2, 2>();
  f.omegaNormal = w.z();
  st.gn = f.gn;

  exchange(st, ctx, dt, f.gn);
  st.hu0 = st.sw.hu();
  st.hv0 = st.sw.hv();
  st.sw.advance(dt, f, m_deck.cfl);
  // The relative momentum rate of each cell and the Coriolis force of its relative motion.
  const double area = gr.dx * gr.dy;
  st.relForce.setZero();
  st.relMoment.setZero();
  for (int k = 0; k < gr.cells(); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const Vec3 rate(st.sw.hu()[kk] - st.hu0[kk], st.sw.hv()[kk] - st.hv0[kk], 0.0);
    const Vec3 q(st.sw.hu()[kk], st.sw.hv()[kk], 0.0);
    if (rate.isZero() && q.isZero())
      continue;
    const Vec3 fk = m_rho * area * (rate / dt + 2.0 * w.cross(q));
    st.relForce += fk;
    st.relMoment += cellPosition(st, k).cross(fk);
  }
  updateDistribution(st);
}

std::vector<std::string> GreenWaterForce::outputNames() const {
  return {"green_water_m3", "green_water_in_m3", "green_water_out_m3", "deck_load_kN",
          "breakwater_load_kN"};
}

void GreenWaterForce::outputs(const system::StageContext& ctx, std::vector<double>& values) const {
  const Water& st = ctx.dataAs<Water>();
  values.push_back(st.sw.volume());
  values.push_back(st.inflow);
  values.push_back(st.outflow);
  values.push_back(st.deckLoad / 1000.0);
  values.push_back(st.breakwaterLoad / 1000.0);
}

void GreenWaterForce::Water::save(std::vector<double>& out) const {
  // Each list with its length (some are sized at the first step).
  const auto put = [&](const double* p, std::size_t n) { out.insert(out.end(), p, p + n); };
  for (const std::vector<double>* v : {&sw.h(), &sw.hu(), &sw.hv(), &hu0, &hv0, &outRequest}) {
    out.push_back(static_cast<double>(v->size()));
    put(v->data(), v->size());
  }
  out.push_back(static_cast<double>(flows.size()));
  for (const Flow& f : flows) {
    out.push_back(f.volume);
    put(f.u.data(), 2);
  }
  out.push_back(mass);
  put(first.data(), 3);
  put(second.data(), 9);
  put(relForce.data(), 3);
  put(relMoment.data(), 3);
  put(nuPrev.data(), 6);
  out.insert(out.end(), {havePrev ? 1.0 : 0.0, inflow, outflow, deckLoad, breakwaterLoad, gn});
}

void GreenWaterForce::Water::load(system::RunStateReader& in) {
  const std::size_t cells = sw.h().size();
  const auto length = [&](std::size_t most) {
    const double n = in.next();
    if (!(n >= 0.0) || n > static_cast<double>(most))
      throw InputError("the checkpoint's deck has another size (another case?)");
    return static_cast<std::size_t>(n);
  };
  for (std::vector<double>* v : {&sw.h(), &sw.hu(), &sw.hv()}) {
    if (length(cells) != cells)
      throw InputError("the checkpoint's deck has another size (another case?)");
    in.next(v->data(), v->size());
  }
  for (std::vector<double>* v : {&hu0, &hv0, &outRequest}) {
    v->resize(length(std::max<std::size_t>(cells, edges) * 4));
    in.next(v->data(), v->size());
  }
  flows.resize(length(edges * 4 + 4));
  for (Flow& f : flows) {
    f.volume = in.next();
    in.next(f.u.data(), 2);
  }
  mass = in.next();
  in.next(first.data(), 3);
  in.next(second.data(), 9);
  in.next(relForce.data(), 3);
  in.next(relMoment.data(), 3);
  in.next(nuPrev.data(), 6);
  havePrev = in.next() != 0.0;
  inflow = in.next();
  outflow = in.next();
  deckLoad = in.next();
  breakwaterLoad = in.next();
  gn = in.next();
}

void GreenWaterForce::draw(const system::DrawContext& ctx, scene::Scene& scene) const {
  if (!ctx.greenWater)
    return;
  const Water* st = ctx.dataAs<Water>();
  if (!st)
    st = &m_start;
  for (scene::SceneMesh& water : greenWaterMeshes(*this, *st, ctx.R_EB, ctx.p_EB, ctx.rho))
    scene.meshes.push_back(std::move(water));
  char line[96];
  std::snprintf(line, sizeof line, "water on deck %.1f m3  deck load %.0f kN", st->volume(),
                st->deckLoad / 1000.0);
  scene.overlay.emplace_back(line);
}

std::vector<scene::SceneMesh> greenWaterMeshes(const GreenWaterForce& gw,
                                               const GreenWaterForce::Water& st, const Mat3& R_EB,
                                               const Vec3& p_E, double rho, double thinnest) {
  // Depth bands, from light to deep blue.
  struct Band {
    double upTo;
    const char* name;
    scene::Colour colour;
  };
  const Band bands[] = {{0.25, "green water < 0.25 m", {0.62, 0.86, 0.96}},
                        {0.5, "green water 0.25-0.5 m", {0.38, 0.68, 0.92}},
                        {1.0, "green water 0.5-1 m", {0.20, 0.48, 0.85}},
                        {2.0, "green water 1-2 m", {0.10, 0.30, 0.72}},
                        {1e300, "green water > 2 m", {0.04, 0.14, 0.52}}};
  std::vector<scene::SceneMesh> meshes(std::size(bands));
  for (std::size_t b = 0; b < meshes.size(); ++b) {
    scene::SceneMesh& w = meshes[b];
    w.name = bands[b].name;
    w.role = scene::MeshRole::kWaveSurface;
    w.colour = bands[b].colour;
    w.opacity = 0.9;
    // Its own scalar: with the hull's colour range (to the keel's pressure) a deck's water
    // would be the colour of the dry deck.
    w.scalar.name = "deck pressure";
    w.scalar.unit = "kPa";
    w.scalar.location = scene::ScalarLocation::kFace;
  }
  const GreenWaterDeck& d = gw.deck();
  const ShallowWaterGrid& g = d.grid;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const auto k = static_cast<std::size_t>(g.index(i, j));
      const double h = st.sw.h()[k];
      if (!(h >= thinnest))
        continue;
      std::size_t b = 0;
      while (h >= bands[b].upTo)
        ++b;
      scene::SceneMesh& water = meshes[b];
      const double z = d.height + d.bed[k] + h;
      const double x0 = g.cellX(i) - 0.5 * g.dx, x1 = x0 + g.dx;
      const double y0 = g.cellY(j) - 0.5 * g.dy, y1 = y0 + g.dy;
      const int base = static_cast<int>(water.vertices.size());
      for (const Vec3& c : {Vec3(x0, y0, z), Vec3(x1, y0, z), Vec3(x1, y1, z), Vec3(x0, y1, z)})
        water.vertices.push_back(R_EB * c + p_E);
      water.faces.push_back(geometry::Face{{base, base + 1, base + 2, base + 3}});
      water.scalar.values.push_back(rho * st.gn * h / 1000.0);
    }
  meshes.erase(std::remove_if(meshes.begin(), meshes.end(),
                              [](const scene::SceneMesh& m) { return m.faces.empty(); }),
               meshes.end());
  return meshes;
}

}  // namespace seaway::forces
