// candela::Exception, Cancelled and version() (candela/error.h, candela/version.h).
#include "render/errors.h"

#include <candela/version.h>

namespace candela {

Exception::Exception(std::string file, int line, std::string message)
    : std::runtime_error(Error{file, line, message}.to_string()),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

Cancelled::Cancelled(std::string stage) : Exception("", 0, "cancelled during " + stage) {}

const char* version() {
  return CANDELA_VERSION_STRING;
}

namespace api {

void raise(const Error& error) {
  throw Exception(error.file, error.line, error.message);
}

void raise(const std::string& message) {
  throw Exception("", 0, message);
}

}  // namespace api
}  // namespace candela
