#include "common/error.hpp"

namespace soilfabric {

InputError InputError::field(std::string_view field, std::string_view value,
                             std::string_view allowed) {
  std::string message(field);
  message += " = ";
  message += value;
  message += ": ";
  message += allowed;
  return InputError(message);
}

}  // namespace soilfabric
