#include "plot_panel.h"

#include <QChart>
#include <QChartView>
#include <QFont>
#include <QGridLayout>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>
#include <algorithm>

namespace seaway::studio {

namespace {

// Points per series at most.
constexpr double kMaxPoints = 2000.0;

// The actuator and device states among the columns a run records after the standard ones:
// deflections of rudders and fins (<name>_deg), tank fluid angles and level differences,
// moving-mass positions.
bool isActuatorColumn(const QString& name) {
  static const QStringList standard = [] {
    QStringList out;
    for (const std::string& c : seaway::build::standardColumns())
      out << QString::fromStdString(c);
    return out;
  }();
  if (standard.contains(name))
    return false;
  if (name.endsWith(QStringLiteral("_deg")))
    return !name.contains(QStringLiteral("alpha")) && !name.contains(QStringLiteral("command")) &&
           !name.contains(QStringLiteral("error"));
  return name.endsWith(QStringLiteral("_position_m")) ||
         name.endsWith(QStringLiteral("_level_difference_m"));
}

}  // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  const QStringList titles = {tr("Roll (deg) over time (s)"), tr("Pitch (deg) over time (s)"),
                              tr("Heave (m) over time (s)"), tr("Actuators over time (s)")};
  for (int i = 0; i < kCharts; ++i) {
    auto* chart = new QChart();
    chart->setTitle(titles[i]);
    chart->legend()->setAlignment(Qt::AlignRight);
    chart->setMargins(QMargins(2, 2, 2, 2));
    QFont small = chart->font();
    small.setPointSizeF(7.5);
    auto* x = new QValueAxis();
    x->setLabelsFont(small);
    x->setLabelFormat(QStringLiteral("%g"));
    x->setRange(0.0, 1.0);
    auto* y = new QValueAxis();
    y->setLabelsFont(small);
    y->setLabelFormat(QStringLiteral("%.3g"));
    y->setRange(-1.0, 1.0);
    chart->legend()->setFont(small);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    auto* view = new QChartView(chart, this);
    view->setMinimumSize(240, 160);
    layout->addWidget(view, i / 2, i % 2);
    const auto k = static_cast<std::size_t>(i);
    m_charts[k] = chart;
    m_x[k] = x;
    m_y[k] = y;
    m_yMin[k] = -1.0;
    m_yMax[k] = 1.0;
    m_xMax[k] = 1.0;
  }
}

PlotPanel::Trace PlotPanel::makeTrace(const QString& label, const QStringList& columns,
                                      bool dashed) {
  Trace trace;
  trace.label = label;
  auto add = [&](int column, int chartIndex, const QString& name) {
    auto* series = new QLineSeries();
    series->setName(name);
    if (dashed) {
      QPen pen = series->pen();
      pen.setStyle(Qt::DashLine);
      series->setPen(pen);
    }
    QChart* chart = m_charts[static_cast<std::size_t>(chartIndex)];
    chart->addSeries(series);
    series->attachAxis(m_x[static_cast<std::size_t>(chartIndex)]);
    series->attachAxis(m_y[static_cast<std::size_t>(chartIndex)]);
    trace.columns.push_back(column);
    trace.chartOf.push_back(chartIndex);
    trace.series.push_back(series);
  };
  const QStringList motions = {QStringLiteral("roll_deg"), QStringLiteral("pitch_deg"),
                               QStringLiteral("heave_m")};
  for (int i = 0; i < motions.size(); ++i) {
    const int column = static_cast<int>(columns.indexOf(motions[i]));
    if (column >= 0)
      add(column, i, label);
  }
  // Up to four actuator states.
  int actuators = 0;
  for (int c = 0; c < columns.size() && actuators < 4; ++c) {
    if (isActuatorColumn(columns[c]) && !motions.contains(columns[c])) {
      add(c, 3, label + QStringLiteral(": ") + columns[c]);
      ++actuators;
    }
  }
  return trace;
}

void PlotPanel::grow(int chart, double xMax, double yMin, double yMax) {
  // One range change per batch (each redraws the chart's series).
  const auto k = static_cast<std::size_t>(chart);
  if (xMax <= m_xMax[k] && yMin >= m_yMin[k] && yMax <= m_yMax[k])
    return;
  m_xMax[k] = std::max(m_xMax[k], xMax);
  m_yMin[k] = std::min(m_yMin[k], yMin);
  m_yMax[k] = std::max(m_yMax[k], yMax);
  m_x[k]->setRange(0.0, m_xMax[k]);
  const double pad = 0.05 * (m_yMax[k] - m_yMin[k]);
  m_y[k]->setRange(m_yMin[k] - pad, m_yMax[k] + pad);
}

void PlotPanel::append(Trace& trace, const RowBatch& batch) {
  // The rows to plot: at most one per `every` seconds, so long runs stay light to draw.
  std::vector<const QVector<double>*> rows;
  rows.reserve(static_cast<std::size_t>(batch.size()));
  for (const auto& row : batch) {
    if (!row.isEmpty() && row[0] >= trace.last + trace.every) {
      rows.push_back(&row);
      trace.last = row[0];
    }
  }
  if (rows.empty())
    return;
  std::array<double, kCharts> xMax{}, yMin{}, yMax{};
  std::array<bool, kCharts> any{};
  for (std::size_t s = 0; s < trace.series.size(); ++s) {
    QList<QPointF> points;
    points.reserve(static_cast<qsizetype>(rows.size()));
    const int column = trace.columns[s];
    const auto k = static_cast<std::size_t>(trace.chartOf[s]);
    for (const QVector<double>* row : rows) {
      if (column >= row->size())
        continue;
      const QPointF p((*row)[0], (*row)[column]);
      if (!any[k]) {
        xMax[k] = p.x();
        yMin[k] = yMax[k] = p.y();
        any[k] = true;
      }
      xMax[k] = std::max(xMax[k], p.x());
      yMin[k] = std::min(yMin[k], p.y());
      yMax[k] = std::max(yMax[k], p.y());
      points.append(p);
    }
    trace.series[s]->append(points);
  }
  for (int c = 0; c < kCharts; ++c) {
    const auto k = static_cast<std::size_t>(c);
    if (any[k])
      grow(c, xMax[k], yMin[k], yMax[k]);
  }
}

void PlotPanel::removeTrace(Trace& trace) {
  for (std::size_t s = 0; s < trace.series.size(); ++s) {
    m_charts[static_cast<std::size_t>(trace.chartOf[s])]->removeSeries(trace.series[s]);
    delete trace.series[s];
  }
  trace = Trace();
}

void PlotPanel::beginLive(const QString& label, const QStringList& columns, double duration) {
  removeTrace(m_live);
  for (std::size_t k = 0; k < kCharts; ++k) {
    m_xMax[k] = 1.0;
    m_yMin[k] = -1.0;
    m_yMax[k] = 1.0;
  }
  m_live = makeTrace(label, columns, false);
  m_live.every = duration / kMaxPoints;
}

void PlotPanel::appendLive(const RowBatch& batch) {
  append(m_live, batch);
}

void PlotPanel::setOverlays(const std::vector<RunResultPtr>& runs) {
  for (Trace& t : m_overlays)
    removeTrace(t);
  m_overlays.clear();
  for (const RunResultPtr& run : runs) {
    QStringList columns;
    for (const auto& c : run->columns)
      columns << QString::fromStdString(c);
    Trace trace = makeTrace(run->label, columns, true);
    trace.every = run->rows.empty() ? 0.0 : run->rows.back().front() / kMaxPoints;
    RowBatch batch;
    batch.reserve(static_cast<qsizetype>(run->rows.size()));
    for (const auto& row : run->rows)
      batch.append(QVector<double>(row.begin(), row.end()));
    append(trace, batch);
    m_overlays.push_back(std::move(trace));
  }
}

int PlotPanel::livePointCount(int chart) const {
  int n = 0;
  for (std::size_t s = 0; s < m_live.series.size(); ++s) {
    if (m_live.chartOf[s] == chart)
      n += static_cast<int>(m_live.series[s]->count());
  }
  return n;
}

}  // namespace seaway::studio
