#pragma once
// The ship's linear responses and its stability in the studio: RAO plots (the table of
// `seaway rao`, computed here or opened from a file) and the hydrostatics of the current hull
// at its equilibrium with its GZ curve.

#include <QList>
#include <QStringList>
#include <QWidget>
#include <vector>

#include "seaway/geometry/hydrostatics.h"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QComboBox;
class QLabel;
class QTableWidget;
QT_END_NAMESPACE

namespace seaway::studio {

// A RAO table as `seaway rao` writes it (omega_rad_s, omega_e_rad_s, heading_deg, amplitude
// and phase per degree of freedom, roll_damping_nms).
struct RaoTable {
  QStringList header;
  std::vector<std::vector<double>> rows;
  bool parse(const QString& csv, QString* error);
  int column(const QString& name) const { return static_cast<int>(header.indexOf(name)); }
};

class RaoPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RaoPanel(QWidget* parent = nullptr);
  // Shows a RAO table; false with the reason when the text is not one.
  bool setTable(const QString& csvText, const QString& title, QString* error = nullptr);
  // The degree of freedom plotted (0 surge ... 5 yaw) and the frequency on x (false: wave
  // frequency, true: encounter frequency).
  void setPlot(int dof, bool encounter);
  bool saveTable(const QString& path, QString* error) const;
  bool savePlot(const QString& path, QString* error);

  const RaoTable& table() const { return m_table; }
  QChart* chart() { return m_chart; }

 private:
  void replot();

  RaoTable m_table;
  QString m_csv;
  QLabel* m_title = nullptr;
  QComboBox* m_dof = nullptr;
  QComboBox* m_x = nullptr;
  QChart* m_chart = nullptr;
  QChartView* m_view = nullptr;
};

// The hydrostatics of a case's hull at its free-floating equilibrium and its GZ curve (free
// trim, constant displacement), computed off the GUI thread with the 3D preview.
struct StabilityData {
  bool valid = false;
  geometry::Hydrostatics hydro;  // at equilibrium, with the case's centre of gravity
  geometry::FloatingPosition position;
  double mass = 0.0;  // kg
  double kg = 0.0;    // m above the baseline
  std::vector<geometry::GzPoint> gz;
};

// Computes it for a hull (body frame), mass and centre of gravity. Throws InputError as the
// core does (a hull that cannot float).
StabilityData stabilityData(const geometry::Mesh& hull, double mass, const Vec3& cog, double rho,
                            double g);

// The area under a GZ curve from 0 to `to` (rad), m rad (trapezoids over the points).
double gzArea(const std::vector<geometry::GzPoint>& gz, double to);

class HydrostaticsPanel : public QWidget {
  Q_OBJECT

 public:
  // Rows of the table, for tests.
  enum Row {
    kDisplacement,
    kVolume,
    kDraft,
    kTrim,
    kHeel,
    kKb,
    kBmt,
    kKmt,
    kKg,
    kGmt,
    kGml,
    kCb,
    kCw,
    kCm,
    kCp,
    kWaterplane,
    kLcb,
    kLcf,
    kWetted,
    kMaxGz,
    kMaxGzAngle,
    kArea30,
    kArea40,
    kRowCount
  };

  explicit HydrostaticsPanel(QWidget* parent = nullptr);
  void setData(const StabilityData& data, const QString& title);
  void setMessage(const QString& message);
  const StabilityData& data() const { return m_data; }
  QTableWidget* tableWidget() { return m_table; }
  QChart* chart() { return m_chart; }

 private:
  StabilityData m_data;
  QLabel* m_title = nullptr;
  QTableWidget* m_table = nullptr;
  QChart* m_chart = nullptr;
  QChartView* m_view = nullptr;
};

}  // namespace seaway::studio
