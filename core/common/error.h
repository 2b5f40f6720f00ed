#pragma once
// Error types shared by every module. The command line maps them to exit
// codes: InputError -> 2 (the user's input or environment is at fault),
// CancelledError -> 130, anything else -> 1 (a bug in OpenFab).
#include <stdexcept>
#include <string>

namespace openfab {

// Bad input: malformed files, unknown references, absurd sizes, unwritable
// output. `where` names the file with line and column, or the object and
// field, so the user can find the problem without reading our code.
class InputError : public std::runtime_error {
 public:
  InputError(std::string where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what),
        where_(std::move(where)), what_(what) {}
  const std::string& where() const { return where_; }
  const std::string& problem() const { return what_; }

 private:
  std::string where_;
  std::string what_;
};

// The user (or a signal) asked the work to stop.
class CancelledError : public std::runtime_error {
 public:
  CancelledError() : std::runtime_error("cancelled") {}
};

}  // namespace openfab
