#pragma once
// Subcommand registry and argument parsing for the seaway command line. Each subcommand lives
// in its own cmd_*.cpp and registers itself with SEAWAY_COMMAND.

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "seaway/geometry/wave_hydrostatics.h"

namespace seaway::cli {

// Command-line arguments of one subcommand: options "--key value", "--key=value", flags
// "--flag", and positionals. Options are consumed as they are read; finish() rejects the
// ones nobody asked for (InputError, exit status 2).
class Args {
 public:
  Args(std::vector<std::string> tokens, std::string command);

  // Value of --name (empty optional when absent); the option may repeat for values().
  std::optional<std::string> value(const std::string& name);
  std::string valueOr(const std::string& name, const std::string& fallback);
  std::string required(const std::string& name);
  std::vector<std::string> values(const std::string& name);
  // Number with an optional unit (see seaway/units.h); InputError names the option.
  std::optional<double> number(const std::string& name, int quantity = 0);
  // Whole number of --name within [lo, hi], or the fallback when absent; InputError otherwise.
  int integer(const std::string& name, int fallback, int lo, int hi);
  bool flag(const std::string& name);
  // Positionals in order (all of them count as read).
  const std::vector<std::string>& positionals() const;
  std::string positional(std::size_t i, const std::string& what) const;
  // Throws InputError for any option that was given but not read, and for positionals beyond
  // those read.
  void finish() const;
  const std::string& command() const { return m_command; }

 private:
  std::string m_command;
  std::multimap<std::string, std::optional<std::string>> m_options;
  std::set<std::string> m_used;
  std::vector<std::string> m_positionals;
  mutable std::size_t m_positionalsRead = 0;
};

struct Command {
  std::string name;
  std::string summary;
  std::string help;  // full usage text
  std::function<int(Args&)> run;
};

// Comma-separated numbers ("0.5,1,2"); InputError names the option `key`.
std::vector<double> parseNumberList(const std::string& text, const std::string& key);
// Comma-separated values with optional units of the quantity (seaway/units.h: "100 m,2 ft");
// every item must be one, an empty one included. InputError names the option `key`.
std::vector<double> parseQuantityList(const std::string& text, int quantity,
                                      const std::string& key);

// A static wave along the ship, LENGTH,HEIGHT[,CREST] (lengths, with units or bare metres; the
// crest at x = 0 unless given): a positive length and a height from 0 to a seventh of it (the
// steepest wave there is), or InputError naming `key`.
geometry::StaticWave parseStaticWave(const std::string& text, const std::string& key);

// Registry of subcommands, filled by static registration.
std::map<std::string, Command>& registry();

struct Registrar {
  explicit Registrar(Command c) { registry()[c.name] = std::move(c); }
};

}  // namespace seaway::cli

#define SEAWAY_CLI_CONCAT2(a, b) a##b
#define SEAWAY_CLI_CONCAT(a, b) SEAWAY_CLI_CONCAT2(a, b)
#define SEAWAY_COMMAND(...)                                                          \
  static const ::seaway::cli::Registrar SEAWAY_CLI_CONCAT(seawayCommand, __LINE__) { \
    __VA_ARGS__                                                                      \
  }
