#pragma once
/// \file
/// A number that may be missing, written as JSON: the number, or null.

#include <optional>

#include <nlohmann/json.hpp>

namespace soilfabric {

inline nlohmann::json optionalToJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace soilfabric
