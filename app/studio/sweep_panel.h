#pragma once
// A sweep's results in the studio: the table (the command line's sweep.csv, from a sweep run
// here or opened from a file) and a plot of a metric against a grid key, one line per value of
// another key (the paper's Figure 3: the largest roll against the wave frequency, one line per
// tank size).

#include <QList>
#include <QStringList>
#include <QWidget>

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QComboBox;
class QLabel;
class QTableWidget;
QT_END_NAMESPACE

namespace seaway::studio {

// A sweep table as `seaway sweep` writes it: the grid keys first (quoted values), then
// wave_frequency_rad_s, encounter_frequency_rad_s, the metrics (and their reductions) and
// stop_reason.
struct SweepTable {
  QStringList header;
  QList<QStringList> rows;
  int gridKeys = 0;  // the first gridKeys columns are the swept keys

  // Reads the CSV text; false with the reason (naming the line) when it is not a sweep table.
  bool parse(const QString& csv, QString* error);
  int column(const QString& name) const { return static_cast<int>(header.indexOf(name)); }
  // The columns a plot can take as x (grid keys and the two frequencies) and as y (metrics).
  QStringList xColumns() const;
  QStringList yColumns() const;
};

// The number a cell starts with ("0.45 rad/s" -> 0.45, unit "rad/s"); false when it does not
// start with one.
bool leadingNumber(const QString& cell, double* value, QString* unit = nullptr);

class SweepPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SweepPanel(QWidget* parent = nullptr);

  // Shows a sweep table; false with the reason when the text is not one (the panel keeps what
  // it showed).
  bool setTable(const QString& csvText, const QString& title, QString* error = nullptr);
  // Chooses the plot by column names (group empty: one line); false when a name is not there.
  bool setPlot(const QString& x, const QString& y, const QString& group);
  // Writes the table (as sweep.csv) or the plot (PNG); false with the reason.
  bool saveTable(const QString& path, QString* error) const;
  bool savePlot(const QString& path, QString* error);

  const SweepTable& table() const { return m_table; }
  QString csvText() const { return m_csv; }
  QTableWidget* tableWidget() { return m_view; }
  QChart* chart() { return m_chart; }
  QChartView* chartView() { return m_chartView; }
  QComboBox* xBox() { return m_x; }
  QComboBox* yBox() { return m_y; }
  QComboBox* groupBox() { return m_group; }

 private:
  void replot();
  void fillTable();

  SweepTable m_table;
  QString m_csv;
  QLabel* m_title = nullptr;
  QComboBox* m_x = nullptr;
  QComboBox* m_y = nullptr;
  QComboBox* m_group = nullptr;
  QTableWidget* m_view = nullptr;
  QChart* m_chart = nullptr;
  QChartView* m_chartView = nullptr;
  bool m_updating = false;
};

}  // namespace seaway::studio
