#pragma once
/// \file
/// The exception types of SoilFabric. Set-up, configuration and I/O throw these; the hot
/// loops never do (they return a status instead).

#include <stdexcept>
#include <string>
#include <string_view>

namespace soilfabric {

/// Any failure SoilFabric reports. A run that fails for a reason other than its input
/// (a full disk, a diverging simulation) throws this; the CLI exits with code 1.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Input that cannot be used: a malformed or impossible scene, a corrupt result file.
/// The message names the field, the value and what is allowed; the CLI exits with code 2.
class InputError : public Error {
 public:
  using Error::Error;

  /// Builds "FIELD = VALUE: ALLOWED", the shape every input message takes.
  static InputError field(std::string_view field, std::string_view value, std::string_view allowed);
};

}  // namespace soilfabric
