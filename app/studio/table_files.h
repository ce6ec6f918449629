#pragma once
// What the studio's table panels (sweeps, RAOs) share: reading a CSV table the command line
// wrote, and writing a file or a widget's picture atomically.

#include <QByteArray>
#include <QList>
#include <QString>
#include <QStringList>

QT_BEGIN_NAMESPACE
class QWidget;
QT_END_NAMESPACE

namespace seaway::studio {

// A CSV table: the header's names and the rows' cells (double quotes around a cell are
// removed; commas inside them do not split). Blank lines are skipped. False with the reason
// (naming the line) when a row has another number of cells than the header, or there are no
// rows; lines[i] is the 1-based line of rows[i].
struct CsvTable {
  QStringList header;
  QList<QStringList> rows;
  QList<int> lines;
  bool parse(const QString& text, QString* error);
  // The first non-blank line's cells (to check what the table is before reading its rows).
  static QStringList headerOf(const QString& text);
};

// Writes bytes to path through a temporary file; false with the reason.
bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error);
// Writes a PNG of what the widget shows; false with the reason.
bool saveWidgetPng(QWidget* widget, const QString& path, QString* error);

}  // namespace seaway::studio
