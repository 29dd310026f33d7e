#include "common/error.hpp"

namespace soilfabric {

InputError InputError::field(std::string_view field, std::string_view value,
                             std::string_view allowed) {
  // Built from parts of known size: GCC 12 warns falsely (-Wrestrict) on += chains here.
  const std::string_view parts[] = {field, " = ", value, ": ", allowed};
  std::size_t size = 0;
  for (std::string_view p : parts) size += p.size();
  std::string message(size, ' ');
  std::size_t at = 0;
  for (std::string_view p : parts) {
    message.replace(at, p.size(), p);
    at += p.size();
  }
  return InputError(message);
}

}  // namespace soilfabric
