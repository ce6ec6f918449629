#include "seaway/analysis/time_series_csv.h"

#include <fstream>

#include "../common/text_fields.h"
#include "seaway/error.h"

namespace seaway::analysis {

const std::vector<double>& TimeSeriesTable::column(const std::string& name,
                                                   const std::string& path) const {
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name)
      return columns[k];
  }
  std::string list;
  for (const auto& n : names)
    list += (list.empty() ? "" : ", ") + n;
  throw InputError("no column '" + name + "' (the columns: " + list + ")", path);
}

TimeSeriesTable readTimeSeriesCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("cannot open the time series", path);
  TimeSeriesTable table;
  std::string line;
  if (!std::getline(in, line))
    throw InputError("the file is empty", path);
  table.names = text::splitFields(line);
  if (table.names.size() < 2 || table.names.front() != "time_s")
    throw InputError("the first line must name the columns, time_s first", path, 1);
  table.columns.resize(table.names.size());
  int lineNumber = 1;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (text::trim(line).empty())
      continue;
    const std::vector<std::string> cells = text::splitFields(line);
    if (cells.size() > table.columns.size())
      throw InputError("more values than column names", path, lineNumber);
    if (cells.size() < table.columns.size())
      throw InputError("fewer values than column names", path, lineNumber);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      double v = 0.0;
      if (!text::parseNumber(cells[k], v))
        throw InputError("not a number: '" + cells[k] + "'", path, lineNumber, table.names[k]);
      table.columns[k].push_back(v);
    }
  }
  if (table.columns.front().empty())
    throw InputError("the time series has no rows", path);
  return table;
}

}  // namespace seaway::analysis
