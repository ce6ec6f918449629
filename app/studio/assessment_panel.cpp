#include "assessment_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "seaway/render/plot.h"

namespace seaway::studio {

namespace {

constexpr double kPi = 3.14159265358979323846;

QColor scaleColour(double value, double top) {
  const auto c = render::viridisColour(top > 0.0 ? value / top : 0.0);
  return QColor::fromRgbF(static_cast<float>(c[0]), static_cast<float>(c[1]),
                          static_cast<float>(c[2]));
}

}  // namespace

PolarView::PolarView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 240);
  setObjectName(QStringLiteral("assessmentPolar"));
}

void PolarView::show(const AssessmentResults* results, int tz) {
  m_results = results;
  m_tz = tz;
  update();
}

void PolarView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), Qt::white);
  if (!m_results || m_results->variants.empty() || m_results->tz.empty())
    return;
  const AssessmentResults& r = *m_results;
  const double top = r.top > 0.0 ? r.top : 1.0;
  const int n = static_cast<int>(r.variants.size());
  const QFontMetrics fm(font());
  const double f = fm.height();
  const double barWidth = 4.0 * f;
  const double cell = (width() - barWidth) / n;
  const double radius = std::max(10.0, 0.5 * std::min(cell - 6.0 * f, height() - 5.0 * f));
  const auto bounds = render::polarSectorBounds(r.headingsDeg);
  const bool mirror = render::polarMirrored(r.headingsDeg);
  const std::size_t rings = r.speedsKn.size();
  for (int v = 0; v < n; ++v) {
    const QPointF c((v + 0.5) * cell, 0.5 * height() + 0.5 * f);
    // Heading h: 0 deg at the bottom, 90 to the right, 180 at the top (QPainter's y down).
    auto at = [&](double hDeg, double rad) {
      const double a = hDeg * kPi / 180.0;
      return QPointF(c.x() + rad * std::sin(a), c.y() + rad * std::cos(a));
    };
    const auto& cases = r.variants[static_cast<std::size_t>(v)].cases;
    for (std::size_t i = 0; i < rings; ++i) {
      const double r0 = radius * static_cast<double>(i) / static_cast<double>(rings);
      const double r1 = radius * static_cast<double>(i + 1) / static_cast<double>(rings);
      for (std::size_t k = 0; k < bounds.size(); ++k) {
        const std::size_t index = i * r.headingsDeg.size() + k;
        if (index >= cases.size())
          continue;
        double hs = HUGE_VAL;
        for (const double h : cases[index].limitingHs[static_cast<std::size_t>(m_tz)])
          hs = std::min(hs, h);
        const QColor colour = scaleColour(std::isfinite(hs) ? hs : top, top);
        for (const double side : {1.0, -1.0}) {
          if (side < 0.0 && !mirror)
            continue;
          const double lo = side * bounds[k].first, hi = side * bounds[k].second;
          QPainterPath path;
          const int steps = std::max(2, static_cast<int>(std::ceil(std::abs(hi - lo) / 2.0)));
          path.moveTo(at(lo, r0));
          for (int j = 0; j <= steps; ++j)
            path.lineTo(at(lo + (hi - lo) * j / steps, r1));
          for (int j = steps; j >= 0; --j)
            path.lineTo(at(lo + (hi - lo) * j / steps, r0));
          path.closeSubpath();
          p.fillPath(path, colour);
        }
      }
      p.setPen(QPen(QColor(64, 64, 72), 1.0));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(c, r1, r1);
      const QString label = QString::number(r.speedsKn[i]) + tr(" kn");
      const QRectF box(c.x() - 0.5 * (r0 + r1) - 2.0 * f, c.y() - 0.6 * f, 4.0 * f, 1.2 * f);
      p.fillRect(box, QColor(255, 255, 255, 190));
      p.drawText(box, Qt::AlignCenter, label);
    }
    for (const double h : r.headingsDeg) {
      for (const double side : {1.0, -1.0}) {
        if (side < 0.0 && (!mirror || h == 0.0 || h == 180.0))
          continue;
        p.drawLine(c, at(side * h, radius));
        const QPointF l = at(side * h, radius + 1.3 * f);
        p.drawText(QRectF(l.x() - 2.5 * f, l.y() - 0.6 * f, 5.0 * f, 1.2 * f), Qt::AlignCenter,
                   tr("%1 deg").arg(h));
      }
    }
    p.drawText(QRectF(c.x() - 0.5 * cell, c.y() - radius - 3.2 * f, cell, 1.2 * f), Qt::AlignCenter,
               r.variants[static_cast<std::size_t>(v)].name);
  }
  // The colour scale at the right: 0 to the diagram's top.
  const QRectF strip(width() - 2.5 * f, 0.2 * height(), 1.0 * f, 0.6 * height());
  for (int j = 0; j < 64; ++j) {
    const double t0 = j / 64.0;
    p.fillRect(QRectF(strip.left(), strip.bottom() - (j + 1) * strip.height() / 64.0, strip.width(),
                      strip.height() / 64.0 + 0.5),
               scaleColour(t0 * top, top));
  }
  p.setPen(Qt::black);
  p.drawRect(strip);
  p.drawText(QRectF(strip.left() - 3.0 * f, strip.top() - 1.8 * f, 5.0 * f, 1.2 * f),
             Qt::AlignCenter, tr("Hs (m)"));
  p.drawText(QRectF(strip.left() - 3.2 * f, strip.top() - 0.6 * f, 3.0 * f, 1.2 * f),
             Qt::AlignRight | Qt::AlignVCenter, QString::number(top, 'g', 3));
  p.drawText(QRectF(strip.left() - 3.2 * f, strip.bottom() - 0.6 * f, 3.0 * f, 1.2 * f),
             Qt::AlignRight | Qt::AlignVCenter, QStringLiteral("0"));
}

AssessmentPanel::AssessmentPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  m_title = new QLabel(tr("No assessment yet: Run > Run assessment..."), this);
  m_title->setWordWrap(true);
  row->addWidget(m_title, 1);
  row->addWidget(new QLabel(tr("Tz"), this));
  m_tz = new QComboBox(this);
  m_tz->setObjectName(QStringLiteral("assessmentTz"));
  row->addWidget(m_tz);
  layout->addLayout(row);
  auto* split = new QSplitter(Qt::Horizontal, this);
  m_polar = new PolarView(split);
  m_table = new QTableWidget(split);
  m_table->setObjectName(QStringLiteral("assessmentTable"));
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  split->addWidget(m_polar);
  split->addWidget(m_table);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  layout->addWidget(split, 1);
  connect(m_tz, &QComboBox::currentIndexChanged, this, [this](int i) {
    if (i >= 0)
      m_polar->show(&m_results, i);
  });
}

void AssessmentPanel::setResults(AssessmentResults results) {
  m_results = std::move(results);
  m_title->setText(tr("%1: limiting Hs, all criteria (polar: speed radial, heading angular, "
                      "180 deg head seas at the top); the share of the scatter diagram operable "
                      "(%)")
                       .arg(m_results.path));
  m_tz->blockSignals(true);
  m_tz->clear();
  for (const double t : m_results.tz)
    m_tz->addItem(tr("%1 s").arg(t));
  m_tz->blockSignals(false);
  m_tz->setCurrentIndex(m_results.tz.empty() ? -1 : 0);
  m_polar->show(&m_results, 0);
  fillTable();
}

void AssessmentPanel::fillTable() {
  QStringList header{tr("variant"), tr("speed (kn)"), tr("heading (deg)"), tr("all (%)")};
  for (const QString& c : m_results.criteria)
    header << tr("%1 (%)").arg(c);
  m_table->clear();
  m_table->setColumnCount(static_cast<int>(header.size()));
  m_table->setHorizontalHeaderLabels(header);
  int rows = 0;
  for (const auto& v : m_results.variants)
    rows += static_cast<int>(v.cases.size());
  m_table->setRowCount(rows);
  const double knot = 1852.0 / 3600.0;
  int row = 0;
  for (const auto& v : m_results.variants) {
    for (const auto& c : v.cases) {
      QStringList cells{v.name, QString::number(c.speed / knot, 'g', 4),
                        QString::number(c.heading * 180.0 / kPi, 'g', 4),
                        QString::number(100.0 * c.overall, 'f', 1)};
      for (const double share : c.operable)
        cells << QString::number(100.0 * share, 'f', 1);
      for (int k = 0; k < cells.size(); ++k)
        m_table->setItem(row, k, new QTableWidgetItem(cells[k]));
      ++row;
    }
  }
  m_table->resizeColumnsToContents();
}

}  // namespace seaway::studio
