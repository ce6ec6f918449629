#pragma once
// An operability assessment in the studio (Run > Run assessment...): the limiting significant
// wave height over speed and heading as polar diagrams, one per ship variant side by side, at
// the zero-crossing period chosen, and the table of the share of the scatter diagram operable
// per speed and heading (overall and per criterion), as seaway assess computes them.

#include <QString>
#include <QStringList>
#include <QWidget>
#include <vector>

#include "seaway/analysis/operability.h"

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QTableWidget;
QT_END_NAMESPACE

namespace seaway::studio {

struct AssessmentResults {
  QString path;          // the assessment file
  QStringList criteria;  // the criteria's names
  std::vector<double> speedsKn, headingsDeg, tz;
  double top = 0.0;  // m: the scatter diagram's highest Hs class's top
  struct Variant {
    QString name;
    std::vector<analysis::OperabilityCase> cases;  // speeds x headings, headings fastest
  };
  std::vector<Variant> variants;
};

// The polar diagrams drawn with QPainter (render's layout: polarSectorBounds, viridis).
class PolarView : public QWidget {
  Q_OBJECT

 public:
  explicit PolarView(QWidget* parent = nullptr);
  // The overall limiting Hs of each variant at the Tz of index tz.
  void show(const AssessmentResults* results, int tz);
  QSize sizeHint() const override { return {900, 420}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  const AssessmentResults* m_results = nullptr;
  int m_tz = 0;
};

class AssessmentPanel : public QWidget {
  Q_OBJECT

 public:
  explicit AssessmentPanel(QWidget* parent = nullptr);

  void setResults(AssessmentResults results);
  const AssessmentResults& results() const { return m_results; }
  QComboBox* tzBox() { return m_tz; }
  QTableWidget* table() { return m_table; }
  PolarView* polar() { return m_polar; }

 private:
  void fillTable();

  AssessmentResults m_results;
  QLabel* m_title = nullptr;
  QComboBox* m_tz = nullptr;
  PolarView* m_polar = nullptr;
  QTableWidget* m_table = nullptr;
};

}  // namespace seaway::studio
