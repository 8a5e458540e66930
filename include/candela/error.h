// Errors of the candela API: every call that can fail on its input throws candela::Exception,
// whose what() is "file:line: problem" (as a compiler prints it) and whose parts are kept apart.
// Cancelled (a progress callback answered false) derives from it. Programming errors inside
// the library are assertions, never exceptions.
#pragma once
#include <candela/export.h>

#include <stdexcept>
#include <string>

namespace candela {

class CANDELA_API Exception : public std::runtime_error {
 public:
  // file: the file (or other input) at fault, "" when there is none; line: 0 when unknown.
  Exception(std::string file, int line, std::string message);
  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  const std::string& message() const noexcept { return message_; }

 private:
  std::string file_;
  int line_ = 0;
  std::string message_;
};

class CANDELA_API Cancelled : public Exception {
 public:
  explicit Cancelled(std::string stage);
};

}  // namespace candela
