#pragma once
// A run's time series as `seaway run` writes it (timeseries.csv: a header naming the columns,
// time_s first, then one row of numbers per record), read back for plots and statistics.

#include <string>
#include <vector>

namespace seaway::analysis {

struct TimeSeriesTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // one per name, all of the same length
  // The column named `name`; throws InputError naming the file and listing the columns.
  const std::vector<double>& column(const std::string& name, const std::string& path) const;
};

// Throws InputError naming the file and line for anything malformed: no header, time_s not
// first, a cell that is not a whole finite number, a row with more or fewer values than names,
// no rows.
TimeSeriesTable readTimeSeriesCsv(const std::string& path);

}  // namespace seaway::analysis
