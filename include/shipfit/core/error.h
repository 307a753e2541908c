// Three error channels (docs/architecture.md):
//  - SHIPFIT_CHECK(cond): a broken internal invariant; aborts with file and line.
//  - shipfit::InputError: bad user input (XML, CSV, command line); the message names the file,
//    line or element and the offending value. Commands turn it into a one-line message and a
//    non-zero exit code.
//  - a numerical failure inside a cost functor returns false (see identification/).
#ifndef SHIPFIT_CORE_ERROR_H_
#define SHIPFIT_CORE_ERROR_H_

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace shipfit {

// Bad input from a user: a file, a line, a value. what() is a complete one-line message.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// Builds "file:line: message" (line omitted when <= 0).
std::string Where(const std::string& file, int line, const std::string& message);

[[noreturn]] inline void CheckFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "shipfit: internal check failed: %s at %s:%d\n", condition, file, line);
  std::abort();
}

}  // namespace shipfit

#define SHIPFIT_CHECK(condition) \
  ((condition) ? static_cast<void>(0) : ::shipfit::CheckFailed(#condition, __FILE__, __LINE__))

#endif  // SHIPFIT_CORE_ERROR_H_
