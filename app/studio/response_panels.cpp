#include "response_panels.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "seaway/frames.h"
#include "table_files.h"

namespace seaway::studio {

namespace {

const char* const kDofColumns[6] = {"surge_m_per_m",  "sway_m_per_m",    "heave_m_per_m",
                                    "roll_deg_per_m", "pitch_deg_per_m", "yaw_deg_per_m"};

QValueAxis* valueAxis(const QString& title, double lo, double hi) {
  auto* a = new QValueAxis();
  a->setTitleText(title);
  a->setRange(lo, hi > lo ? hi : lo + 1.0);
  a->setLabelFormat(QStringLiteral("%.3g"));
  a->setTickCount(6);
  a->applyNiceNumbers();
  return a;
}

}  // namespace

// ---------------------------------------------------------------- RAOs

bool RaoTable::parse(const QString& csv, QString* error) {
  RaoTable t;
  t.header = CsvTable::headerOf(csv);
  bool ok = t.header.size() >= 3 && t.header[0] == QStringLiteral("omega_rad_s") &&
            t.header[1] == QStringLiteral("omega_e_rad_s") &&
            t.header[2] == QStringLiteral("heading_deg");
  for (const char* c : kDofColumns)
    ok = ok && t.header.contains(QLatin1String(c));
  if (!ok) {
    if (error)
      *error = RaoPanel::tr(
          "line 1: not a RAO table (seaway rao writes omega_rad_s, "
          "omega_e_rad_s, heading_deg and an amplitude per motion)");
    return false;
  }
  CsvTable csvTable;
  if (!csvTable.parse(csv, error))
    return false;
  for (int r = 0; r < csvTable.rows.size(); ++r) {
    std::vector<double> row;
    for (const QString& c : csvTable.rows[r]) {
      bool number = false;
      const double v = c.toDouble(&number);
      if (!number || !std::isfinite(v)) {
        if (error)
          *error =
              RaoPanel::tr("line %1: '%2' is not a number").arg(csvTable.lines[r]).arg(c.left(20));
        return false;
      }
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  *this = std::move(t);
  return true;
}

RaoPanel::RaoPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  m_title = new QLabel(tr("No RAOs yet: Run > Compute RAOs... (a case with "
                          "hydrodynamics.radiation) or File > Open RAO table..."),
                       this);
  m_title->setWordWrap(true);
  layout->addWidget(m_title);
  auto* row = new QHBoxLayout();
  m_dof = new QComboBox(this);
  m_dof->addItems({tr("Surge (m/m)"), tr("Sway (m/m)"), tr("Heave (m/m)"), tr("Roll (deg/m)"),
                   tr("Pitch (deg/m)"), tr("Yaw (deg/m)")});
  m_dof->setCurrentIndex(2);
  m_x = new QComboBox(this);
  m_x->addItems({tr("wave frequency"), tr("encounter frequency")});
  row->addWidget(new QLabel(tr("RAO of"), this));
  row->addWidget(m_dof);
  row->addWidget(new QLabel(tr("against"), this));
  row->addWidget(m_x);
  row->addStretch(1);
  layout->addLayout(row);
  m_chart = new QChart();
  m_chart->legend()->setAlignment(Qt::AlignBottom);
  m_chart->setMargins(QMargins(4, 4, 4, 4));
  m_view = new QChartView(m_chart, this);
  m_view->setRenderHint(QPainter::Antialiasing);
  m_view->setMinimumSize(360, 240);
  layout->addWidget(m_view, 1);
  connect(m_dof, &QComboBox::currentIndexChanged, this, [this] { replot(); });
  connect(m_x, &QComboBox::currentIndexChanged, this, [this] { replot(); });
}

bool RaoPanel::setTable(const QString& csvText, const QString& title, QString* error) {
  RaoTable t;
  if (!t.parse(csvText, error))
    return false;
  m_table = std::move(t);
  m_csv = csvText;
  m_title->setText(title);
  replot();
  return true;
}

void RaoPanel::setPlot(int dof, bool encounter) {
  m_dof->setCurrentIndex(std::clamp(dof, 0, 5));
  m_x->setCurrentIndex(encounter ? 1 : 0);
  replot();
}

void RaoPanel::replot() {
  m_chart->removeAllSeries();
  for (QAbstractAxis* a : m_chart->axes())
    m_chart->removeAxis(a);
  if (m_table.rows.empty())
    return;
  const int dof = m_dof->currentIndex();
  const int yc = m_table.column(QLatin1String(kDofColumns[dof]));
  const int xc = m_x->currentIndex() == 1 ? 1 : 0;
  // One line per heading, in the order the table has them.
  std::vector<double> headings;
  std::map<double, std::vector<std::pair<double, double>>> lines;
  double xMax = 0.0, yMax = 0.0;
  for (const auto& r : m_table.rows) {
    const double h = r[2];
    if (std::find(headings.begin(), headings.end(), h) == headings.end())
      headings.push_back(h);
    lines[h].emplace_back(r[static_cast<std::size_t>(xc)], r[static_cast<std::size_t>(yc)]);
    xMax = std::max(xMax, r[static_cast<std::size_t>(xc)]);
    yMax = std::max(yMax, r[static_cast<std::size_t>(yc)]);
  }
  for (const double h : headings) {
    auto& pts = lines[h];
    std::sort(pts.begin(), pts.end());
    auto* s = new QLineSeries();
    s->setName(tr("heading %1 deg").arg(h));
    for (const auto& [x, y] : pts)
      s->append(x, y);
    m_chart->addSeries(s);
  }
  QValueAxis* x = valueAxis(
      xc == 1 ? tr("encounter frequency (rad/s)") : tr("wave frequency (rad/s)"), 0.0, xMax);
  QValueAxis* y = valueAxis(m_dof->currentText(), 0.0, yMax > 0.0 ? 1.05 * yMax : 1.0);
  m_chart->addAxis(x, Qt::AlignBottom);
  m_chart->addAxis(y, Qt::AlignLeft);
  for (QAbstractSeries* s : m_chart->series()) {
    s->attachAxis(x);
    s->attachAxis(y);
  }
  m_chart->setTitle(tr("RAO of %1").arg(m_dof->currentText()));
}

bool RaoPanel::saveTable(const QString& path, QString* error) const {
  if (m_csv.isEmpty()) {
    if (error)
      *error = tr("there is no RAO table to save");
    return false;
  }
  return writeFileAtomically(path, m_csv.toUtf8(), error);
}

bool RaoPanel::savePlot(const QString& path, QString* error) {
  return saveWidgetPng(m_view, path, error);
}

// ---------------------------------------------------------------- hydrostatics and GZ

StabilityData stabilityData(const geometry::Mesh& hull, double mass, const Vec3& cog, double rho,
                            double g) {
  StabilityData d;
  geometry::FloatOptions fo;
  fo.rho = rho;
  fo.g = g;
  const geometry::Equilibrium eq = geometry::equilibrium(hull, mass, cog, fo);
  d.position = eq.position;
  geometry::HydrostaticsOptions ho;
  ho.rho = rho;
  ho.g = g;
  ho.cog = cog;
  d.hydro = geometry::hydrostatics(hull, eq.position, ho);
  d.mass = mass;
  d.kg = cog.z() - d.hydro.zBaseline;
  std::vector<double> heels;
  for (int k = 0; k <= 16; ++k)
    heels.push_back(deg2rad(5.0 * k));
  d.gz = geometry::gzCurve(hull, mass, cog, heels, fo);
  d.valid = true;
  return d;
}

double gzArea(const std::vector<geometry::GzPoint>& gz, double to) {
  double area = 0.0;
  for (std::size_t i = 1; i < gz.size(); ++i) {
    const double a = gz[i - 1].heel, b = std::min(gz[i].heel, to);
    if (b <= a || !std::isfinite(gz[i - 1].gz) || !std::isfinite(gz[i].gz))
      break;
    // The lever at b on the segment's straight line.
    const double gb = gz[i - 1].gz + (gz[i].gz - gz[i - 1].gz) * (b - a) / (gz[i].heel - a);
    area += 0.5 * (gz[i - 1].gz + gb) * (b - a);
    if (gz[i].heel >= to)
      break;
  }
  return area;
}

HydrostaticsPanel::HydrostaticsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  m_title = new QLabel(tr("The hydrostatics of the case's hull appear with its 3D view"), this);
  m_title->setWordWrap(true);
  layout->addWidget(m_title);
  auto* split = new QSplitter(Qt::Horizontal, this);
  m_table = new QTableWidget(kRowCount, 2, split);
  m_table->setHorizontalHeaderLabels({tr("Quantity"), tr("Value")});
  m_table->verticalHeader()->setVisible(false);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  m_table->horizontalHeader()->setStretchLastSection(true);
  const QStringList names = {tr("Displacement (t)"),
                             tr("Volume (m3)"),
                             tr("Draft at the origin (m)"),
                             tr("Trim, bow down (deg)"),
                             tr("Heel (deg)"),
                             tr("KB (m)"),
                             tr("BMt (m)"),
                             tr("KMt (m)"),
                             tr("KG (m)"),
                             tr("GMt (m)"),
                             tr("GMl (m)"),
                             tr("Block coefficient Cb"),
                             tr("Waterplane coefficient Cw"),
                             tr("Midship coefficient Cm"),
                             tr("Prismatic coefficient Cp"),
                             tr("Waterplane area (m2)"),
                             tr("LCB, body x (m)"),
                             tr("LCF, body x (m)"),
                             tr("Wetted surface (m2)"),
                             tr("Largest GZ (m)"),
                             tr("at heel (deg)"),
                             tr("Area under GZ to 30 deg (m rad)"),
                             tr("Area under GZ to 40 deg (m rad)")};
  for (int r = 0; r < kRowCount; ++r) {
    m_table->setItem(r, 0, new QTableWidgetItem(names[r]));
    auto* v = new QTableWidgetItem(QStringLiteral("-"));
    v->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_table->setItem(r, 1, v);
  }
  m_chart = new QChart();
  m_chart->legend()->setAlignment(Qt::AlignBottom);
  m_chart->setMargins(QMargins(4, 4, 4, 4));
  m_chart->setTitle(tr("GZ curve (free trim, constant displacement)"));
  m_view = new QChartView(m_chart, split);
  m_view->setRenderHint(QPainter::Antialiasing);
  m_view->setMinimumSize(320, 220);
  split->addWidget(m_table);
  split->addWidget(m_view);
  split->setStretchFactor(0, 2);
  split->setStretchFactor(1, 3);
  layout->addWidget(split, 1);
}

void HydrostaticsPanel::setMessage(const QString& message) {
  m_title->setText(message);
}

void HydrostaticsPanel::setData(const StabilityData& d, const QString& title) {
  m_data = d;
  m_title->setText(title);
  const geometry::Hydrostatics& h = d.hydro;
  double maxGz = -std::numeric_limits<double>::infinity(), maxAt = 0.0;
  for (const auto& p : d.gz) {
    if (std::isfinite(p.gz) && p.gz > maxGz) {
      maxGz = p.gz;
      maxAt = p.heel;
    }
  }
  const double values[kRowCount] = {h.displacement / 1000.0,
                                    h.volume,
                                    d.position.draft,
                                    rad2deg(d.position.trim),
                                    rad2deg(d.position.heel),
                                    h.kb,
                                    h.bmt,
                                    h.kmt,
                                    d.kg,
                                    h.gmt,
                                    h.gml,
                                    h.cb,
                                    h.cw,
                                    h.cm,
                                    h.cp,
                                    h.waterplaneArea,
                                    h.lcb,
                                    h.lcf,
                                    h.wettedArea,
                                    maxGz,
                                    rad2deg(maxAt),
                                    gzArea(d.gz, deg2rad(30.0)),
                                    gzArea(d.gz, deg2rad(40.0))};
  for (int r = 0; r < kRowCount; ++r) {
    const double v = values[r];
    m_table->item(r, 1)->setText(std::isfinite(v) ? QString::number(v, 'g', 5)
                                                  : QStringLiteral("-"));
  }
  // The curve, and the tangent GMt x heel at the origin (it reaches GMt at 1 rad).
  m_chart->removeAllSeries();
  for (QAbstractAxis* a : m_chart->axes())
    m_chart->removeAxis(a);
  auto* curve = new QLineSeries();
  curve->setName(tr("GZ (m)"));
  curve->setPointsVisible(true);
  double yMin = 0.0, yMax = 0.0;
  for (const auto& p : d.gz) {
    if (!std::isfinite(p.gz))
      continue;
    curve->append(rad2deg(p.heel), p.gz);
    yMin = std::min(yMin, p.gz);
    yMax = std::max(yMax, p.gz);
  }
  auto* tangent = new QLineSeries();
  tangent->setName(tr("GMt x heel (rad)"));
  QPen dashed = tangent->pen();
  dashed.setStyle(Qt::DashLine);
  tangent->setPen(dashed);
  if (std::isfinite(h.gmt)) {
    const double end = std::min(1.0, std::max(yMax, 0.1) / std::max(std::abs(h.gmt), 1e-9));
    tangent->append(0.0, 0.0);
    tangent->append(rad2deg(end), h.gmt * end);
    yMax = std::max(yMax, h.gmt * end);
    yMin = std::min(yMin, h.gmt * end);
  }
  m_chart->addSeries(curve);
  m_chart->addSeries(tangent);
  QValueAxis* x = valueAxis(tr("heel (deg)"), 0.0, 80.0);
  QValueAxis* y = valueAxis(tr("GZ (m)"), yMin, 1.1 * yMax);
  m_chart->addAxis(x, Qt::AlignBottom);
  m_chart->addAxis(y, Qt::AlignLeft);
  for (QAbstractSeries* s : m_chart->series()) {
    s->attachAxis(x);
    s->attachAxis(y);
  }
}

}  // namespace seaway::studio
