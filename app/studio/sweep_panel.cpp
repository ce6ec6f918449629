#include "sweep_panel.h"

#include <QBarCategoryAxis>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QScatterSeries>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "table_files.h"

namespace seaway::studio {

namespace {

const QString kWave = QStringLiteral("wave_frequency_rad_s");
const QString kEncounter = QStringLiteral("encounter_frequency_rad_s");
const QString kStop = QStringLiteral("stop_reason");

}  // namespace

bool leadingNumber(const QString& cell, double* value, QString* unit) {
  const QByteArray bytes = cell.trimmed().toUtf8();
  const char* begin = bytes.constData();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(v))
    return false;
  *value = v;
  if (unit)
    *unit = QString::fromUtf8(end).trimmed();
  return true;
}

bool SweepTable::parse(const QString& csv, QString* error) {
  SweepTable t;
  t.header = CsvTable::headerOf(csv);
  t.gridKeys = static_cast<int>(t.header.indexOf(kWave));
  if (t.gridKeys < 0 || t.header.indexOf(kEncounter) != t.gridKeys + 1 ||
      t.header.last() != kStop) {
    if (error)
      *error = SweepPanel::tr(
                   "line 1: not a sweep table (seaway sweep's sweep.csv has "
                   "the grid keys, %1, %2, the metrics and %3)")
                   .arg(kWave, kEncounter, kStop);
    return false;
  }
  CsvTable csvTable;
  if (!csvTable.parse(csv, error))
    return false;
  t.rows = csvTable.rows;
  *this = t;
  return true;
}

QStringList SweepTable::xColumns() const {
  QStringList out = header.mid(0, gridKeys);
  out << kWave << kEncounter;
  return out;
}

QStringList SweepTable::yColumns() const {
  return header.mid(gridKeys + 2, header.size() - gridKeys - 3);
}

SweepPanel::SweepPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  m_title = new QLabel(tr("No sweep yet: Run > Run sweep... or File > Open sweep table..."), this);
  m_title->setWordWrap(true);
  layout->addWidget(m_title);
  auto* choices = new QHBoxLayout();
  m_y = new QComboBox(this);
  m_x = new QComboBox(this);
  m_group = new QComboBox(this);
  for (QComboBox* box : {m_y, m_x, m_group})
    box->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  choices->addWidget(new QLabel(tr("Plot"), this));
  choices->addWidget(m_y);
  choices->addWidget(new QLabel(tr("against"), this));
  choices->addWidget(m_x);
  choices->addWidget(new QLabel(tr("one line per"), this));
  choices->addWidget(m_group);
  choices->addStretch(1);
  layout->addLayout(choices);
  auto* split = new QSplitter(Qt::Horizontal, this);
  m_chart = new QChart();
  m_chart->legend()->setAlignment(Qt::AlignBottom);
  m_chart->setMargins(QMargins(4, 4, 4, 4));
  m_chartView = new QChartView(m_chart, split);
  m_chartView->setRenderHint(QPainter::Antialiasing);
  m_chartView->setMinimumSize(360, 240);
  m_view = new QTableWidget(split);
  m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  split->addWidget(m_chartView);
  split->addWidget(m_view);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->setSizes({640, 360});
  layout->addWidget(split, 1);
  for (QComboBox* box : {m_y, m_x, m_group}) {
    connect(box, &QComboBox::currentIndexChanged, this, [this] {
      if (!m_updating)
        replot();
    });
  }
}

bool SweepPanel::setTable(const QString& csvText, const QString& title, QString* error) {
  SweepTable t;
  if (!t.parse(csvText, error))
    return false;
  m_table = t;
  m_csv = csvText;
  m_title->setText(title);
  fillTable();
  // The choices: x a grid key (the last one, which varies fastest, when its values are
  // numbers), one line per value of another grid key, y the first metric.
  m_updating = true;
  m_x->clear();
  m_y->clear();
  m_group->clear();
  m_x->addItems(m_table.xColumns());
  m_y->addItems(m_table.yColumns());
  m_group->addItem(tr("(one line)"), QString());
  for (int k = 0; k < m_table.gridKeys; ++k)
    m_group->addItem(m_table.header[k], m_table.header[k]);
  m_updating = false;
  QString x = m_table.gridKeys > 0 ? m_table.header[m_table.gridKeys - 1] : kWave;
  double v = 0.0;
  if (m_table.gridKeys > 1 && !leadingNumber(m_table.rows.first()[m_table.gridKeys - 1], &v))
    x = m_table.header[0];
  QString group;
  for (int k = 0; k < m_table.gridKeys; ++k) {
    if (m_table.header[k] != x) {
      group = m_table.header[k];
      break;
    }
  }
  const QStringList ys = m_table.yColumns();
  setPlot(x, ys.isEmpty() ? QString() : ys.first(), group);
  return true;
}

void SweepPanel::fillTable() {
  m_view->clear();
  m_view->setColumnCount(static_cast<int>(m_table.header.size()));
  m_view->setRowCount(static_cast<int>(m_table.rows.size()));
  m_view->setHorizontalHeaderLabels(m_table.header);
  for (int r = 0; r < m_table.rows.size(); ++r) {
    for (int c = 0; c < m_table.rows[r].size(); ++c) {
      QString cell = m_table.rows[r][c];
      double v = 0.0;
      // Numbers with four significant digits in the view; the file keeps them all.
      if (c >= m_table.gridKeys && c + 1 < m_table.header.size() && leadingNumber(cell, &v))
        cell = QString::number(v, 'g', 4);
      auto* item = new QTableWidgetItem(cell);
      if (c >= m_table.gridKeys)
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      m_view->setItem(r, c, item);
    }
  }
}

bool SweepPanel::setPlot(const QString& x, const QString& y, const QString& group) {
  const int xi = m_x->findText(x), yi = m_y->findText(y);
  const int gi = m_group->findData(group);
  if (xi < 0 || yi < 0 || gi < 0)
    return false;
  m_updating = true;
  m_x->setCurrentIndex(xi);
  m_y->setCurrentIndex(yi);
  m_group->setCurrentIndex(gi);
  m_updating = false;
  replot();
  return true;
}

void SweepPanel::replot() {
  m_chart->removeAllSeries();
  for (QAbstractAxis* a : m_chart->axes())
    m_chart->removeAxis(a);
  const int xc = m_table.column(m_x->currentText());
  const int yc = m_table.column(m_y->currentText());
  const QString groupName = m_group->currentData().toString();
  const int gc = groupName.isEmpty() ? -1 : m_table.column(groupName);
  if (xc < 0 || yc < 0)
    return;
  // x: numbers (with the unit of the first cell for the title) or categories in their order.
  bool numeric = true;
  QString unit;
  for (const QStringList& row : m_table.rows) {
    double v = 0.0;
    QString u;
    if (!leadingNumber(row[xc], &v, &u)) {
      numeric = false;
      break;
    }
    if (unit.isEmpty())
      unit = u;
  }
  QStringList categories;
  if (!numeric) {
    for (const QStringList& row : m_table.rows) {
      if (!categories.contains(row[xc]))
        categories << row[xc];
    }
  }
  // One series per group value, in the order the values first appear.
  QStringList groups;
  std::map<QString, std::vector<std::pair<double, double>>> points;
  for (const QStringList& row : m_table.rows) {
    const QString g = gc >= 0 ? row[gc] : QString();
    if (!groups.contains(g))
      groups << g;
    double xv = 0.0, yv = 0.0;
    if (numeric)
      leadingNumber(row[xc], &xv);
    else
      xv = static_cast<double>(categories.indexOf(row[xc]));
    if (!leadingNumber(row[yc], &yv))
      continue;  // a failed or cancelled point: a gap
    points[g].emplace_back(xv, yv);
  }
  double xMin = std::numeric_limits<double>::infinity(), xMax = -xMin;
  double yMin = xMin, yMax = -xMin;
  for (const QString& g : groups) {
    auto& pts = points[g];
    std::sort(pts.begin(), pts.end());
    auto* s = new QLineSeries();
    s->setName(gc >= 0 ? QStringLiteral("%1 = %2").arg(groupName, g) : m_y->currentText());
    s->setPointsVisible(true);
    for (const auto& [xv, yv] : pts) {
      s->append(xv, yv);
      xMin = std::min(xMin, xv);
      xMax = std::max(xMax, xv);
      yMin = std::min(yMin, yv);
      yMax = std::max(yMax, yv);
    }
    m_chart->addSeries(s);
  }
  if (!std::isfinite(yMin)) {
    yMin = 0.0;
    yMax = 1.0;
  }
  // A constant series gets an axis around its value.
  const double pad = yMax > yMin ? 0.05 * (yMax - yMin) : std::max(1.0, 0.1 * std::abs(yMax));
  QAbstractAxis* xAxis = nullptr;
  if (numeric) {
    auto* a = new QValueAxis();
    if (std::isfinite(xMin))
      a->setRange(xMin, xMax > xMin ? xMax : xMin + 1.0);
    a->setLabelFormat(QStringLiteral("%.3g"));
    a->setTickCount(6);
    a->applyNiceNumbers();
    a->setTitleText(unit.isEmpty() ? m_x->currentText()
                                   : QStringLiteral("%1 (%2)").arg(m_x->currentText(), unit));
    xAxis = a;
  } else {
    auto* a = new QBarCategoryAxis();
    a->append(categories);
    a->setTitleText(m_x->currentText());
    xAxis = a;
  }
  auto* yAxis = new QValueAxis();
  // A metric that is never negative (a largest amplitude, an RMS) keeps its axis at zero.
  yAxis->setRange(yMin >= 0.0 ? std::max(0.0, yMin - pad) : yMin - pad, yMax + pad);
  yAxis->setLabelFormat(QStringLiteral("%.3g"));
  yAxis->setTickCount(6);
  yAxis->applyNiceNumbers();
  yAxis->setTitleText(m_y->currentText());
  m_chart->addAxis(xAxis, Qt::AlignBottom);
  m_chart->addAxis(yAxis, Qt::AlignLeft);
  for (QAbstractSeries* s : m_chart->series()) {
    s->attachAxis(xAxis);
    s->attachAxis(yAxis);
  }
  m_chart->legend()->setVisible(gc >= 0);
  m_chart->setTitle(tr("%1 against %2").arg(m_y->currentText(), m_x->currentText()));
}

bool SweepPanel::saveTable(const QString& path, QString* error) const {
  if (m_csv.isEmpty()) {
    if (error)
      *error = tr("there is no sweep table to save");
    return false;
  }
  return writeFileAtomically(path, m_csv.toUtf8(), error);
}

bool SweepPanel::savePlot(const QString& path, QString* error) {
  return saveWidgetPng(m_chartView, path, error);
}

}  // namespace seaway::studio
