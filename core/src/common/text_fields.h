#pragma once
// Field-level helpers of the project's CSV readers (private to core).

#include <string>
#include <vector>

namespace seaway::text {

// Removes leading and trailing blanks (and a trailing carriage return).
std::string trim(const std::string& s);
// Splits a CSV line at commas, trimming each field and dropping surrounding quotes.
std::vector<std::string> splitFields(const std::string& line);
// Parses a whole field as a finite number ('.' decimals whatever the locale).
bool parseNumber(const std::string& field, double& value);

}  // namespace seaway::text
