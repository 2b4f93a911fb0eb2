// ridgedem/core/error.hpp — the error types. Physics throws these; only the CLI prints them.
#pragma once
#include <stdexcept>
#include <string>

namespace ridgedem {

/// Base of every ridgedem error; what() is a complete one-line message for the user.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Bad user input: names the key, the offending value and what was expected.
struct InputError : Error {
  std::string key, value, reason;
  InputError(std::string key_, std::string value_, std::string reason_)
      : Error(key_ + " = " + value_ + ": " + reason_), key(std::move(key_)), value(std::move(value_)),
        reason(std::move(reason_)) {}
};

/// Geometry that cannot be repaired (open mesh, non-convex beyond tolerance, zero volume, capacity exceeded).
struct GeometryError : Error {
  using Error::Error;
};

/// A run whose state went non-finite or whose energy grew without a source.
struct InstabilityError : Error {
  using Error::Error;
};

}  // namespace ridgedem
