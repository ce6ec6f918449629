#pragma once
// Time histories of runs (Qt Charts): roll, pitch, heave and the actuator states, one chart
// each; the live run grows as its rows arrive, finished runs can be overlaid.

#include <QStringList>
#include <QVector>
#include <QWidget>
#include <array>
#include <vector>

#include "run_worker.h"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace seaway::studio {

class PlotPanel : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kCharts = 4;  // roll, pitch, heave, actuators

  explicit PlotPanel(QWidget* parent = nullptr);

  // Starts the live trace of a run with these columns (clears the previous live trace).
  void beginLive(const QString& label, const QStringList& columns, double duration);
  void appendLive(const RowBatch& batch);
  // The finished runs drawn beside the live trace.
  void setOverlays(const std::vector<RunResultPtr>& runs);
  // Points in the live trace of a chart (tests).
  int livePointCount(int chart) const;
  QChart* chart(int i) const { return m_charts[static_cast<std::size_t>(i)]; }

 private:
  struct Trace {
    QString label;
    double every = 0.0;  // plotted rows at least this far apart in time (a bounded count)
    double last = -1e300;
    std::vector<int> columns;  // per series: the column it plots
    std::vector<int> chartOf;  // per series: its chart
    std::vector<QLineSeries*> series;
  };
  Trace makeTrace(const QString& label, const QStringList& columns, bool dashed);
  void append(Trace& trace, const RowBatch& batch);
  void removeTrace(Trace& trace);
  void grow(int chart, double xMax, double yMin, double yMax);

  std::array<QChart*, kCharts> m_charts{};
  std::array<QValueAxis*, kCharts> m_x{};
  std::array<QValueAxis*, kCharts> m_y{};
  std::array<double, kCharts> m_yMin{}, m_yMax{};
  std::array<double, kCharts> m_xMax{};
  Trace m_live;
  std::vector<Trace> m_overlays;
};

}  // namespace seaway::studio
