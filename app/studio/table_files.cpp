#include "table_files.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QPixmap>
#include <QSaveFile>
#include <QWidget>

namespace seaway::studio {

namespace {

QStringList splitCells(const QString& line) {
  QStringList cells;
  QString cell;
  bool quoted = false;
  for (const QChar c : line) {
    if (c == QLatin1Char('"')) {
      quoted = !quoted;
    } else if (c == QLatin1Char(',') && !quoted) {
      cells << cell;
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells << cell;
  return cells;
}

}  // namespace

bool CsvTable::parse(const QString& text, QString* error) {
  CsvTable t;
  int lineNo = 0;
  for (QString line : text.split(QLatin1Char('\n'))) {
    ++lineNo;
    if (line.endsWith(QLatin1Char('\r')))
      line.chop(1);
    if (line.trimmed().isEmpty())
      continue;
    const QStringList cells = splitCells(line);
    if (t.header.isEmpty()) {
      t.header = cells;
      continue;
    }
    if (cells.size() != t.header.size()) {
      if (error)
        *error =
            QCoreApplication::translate("TableFiles", "line %1: %2 cells where the header has %3")
                .arg(lineNo)
                .arg(cells.size())
                .arg(t.header.size());
      return false;
    }
    t.rows << cells;
    t.lines << lineNo;
  }
  if (t.rows.isEmpty()) {
    if (error)
      *error = QCoreApplication::translate("TableFiles", "the table has no rows");
    return false;
  }
  *this = std::move(t);
  return true;
}

QStringList CsvTable::headerOf(const QString& text) {
  for (QString line : text.split(QLatin1Char('\n'))) {
    if (line.endsWith(QLatin1Char('\r')))
      line.chop(1);
    if (!line.trimmed().isEmpty())
      return splitCells(line);
  }
  return {};
}

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
    if (error)
      *error = QCoreApplication::translate("TableFiles", "cannot write %1: %2")
                   .arg(path, f.errorString());
    return false;
  }
  return true;
}

bool saveWidgetPng(QWidget* widget, const QString& path, QString* error) {
  const QPixmap pixels = widget->grab();
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (pixels.isNull() || !pixels.save(&buffer, "PNG")) {
    if (error)
      *error = QCoreApplication::translate("TableFiles", "the picture could not be drawn");
    return false;
  }
  return writeFileAtomically(path, bytes, error);
}

}  // namespace seaway::studio
