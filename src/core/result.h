// Result<T>: a value, or an Error that names the file, the line (0 when there is none) and what is
// wrong. Parsing and I/O return it; the CLI prints the error and exits 1. Status (Result<void>)
// is success or an Error, for operations that produce nothing but may fail (writing a file,
// checking a value); a default-constructed Status is success (`return {};`).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace candela {

struct Error {
  std::string file;
  int line = 0;
  std::string message;
  // Set when a resource limit (core/limits.h) refused the input rather than its being malformed:
  // loaders that replace a bad texture by a placeholder still fail the load on such an error.
  bool limit = false;

  // "file:line: message", "file: message" or "message", as compilers print them.
  // Built by appends: GCC 12 at -O3 warns falsely (-Wrestrict, GCC bug 105329) on the
  // concatenation of a temporary with a string literal here.
  std::string to_string() const {
    std::string s;
    if (!file.empty()) {
      s.append(file);
      if (line > 0) s.append(":").append(std::to_string(line));
      s.append(": ");
    }
    return s.append(message);
  }
};

template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}
  Result(Error error) : v_(std::move(error)) {}

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  const T& value() const& { return std::get<0>(v_); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

template <>
class Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)) {}

  bool ok() const { return !error_; }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return *error_; }

 private:
  std::optional<Error> error_;
};
using Status = Result<void>;

}  // namespace candela
