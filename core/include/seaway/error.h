#pragma once
// Seaway's exception hierarchy. Bad user input throws InputError (exit status 2 at the
// command line); a run that fails numerically is reported as a run result, not thrown.

#include <stdexcept>
#include <string>

namespace seaway {

// Base of every exception Seaway throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad user input: a malformed file, an unknown key, a nonsense value. Carries the file,
// the line (1-based, 0 when unknown) and the key where they are known.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message, std::string file = {}, int line = 0,
                      std::string key = {});

  const std::string& file() const { return m_file; }
  int line() const { return m_line; }
  const std::string& key() const { return m_key; }
  // The bare message without the location prefix.
  const std::string& detail() const { return m_detail; }

 private:
  std::string m_file;
  int m_line = 0;
  std::string m_key;
  std::string m_detail;
};

// A model that cannot go on during a run (a controller's FMU reported an error, its process
// died): the run stops there with the record so far, as a run result ("failed").
class ModelFailure : public Error {
 public:
  using Error::Error;
};

}  // namespace seaway
