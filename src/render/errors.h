// Internal errors (Result<T>, core/result.h) to the API's exceptions (candela/error.h): the
// one place where the library's error values become thrown candela::Exception.
#pragma once
#include <candela/error.h>

#include <utility>

#include "core/result.h"

namespace candela::api {

[[noreturn]] void raise(const Error& error);
[[noreturn]] void raise(const std::string& message);

template <class T>
T take(Result<T> result) {
  if (!result) raise(result.error());
  return std::move(result).value();
}
inline void take(const Status& status) {
  if (!status) raise(status.error());
}

}  // namespace candela::api
