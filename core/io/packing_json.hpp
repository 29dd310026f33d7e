#pragma once
/// \file
/// The packing report as JSON (printed by `pack --json`, stored in specimen files).

#include <nlohmann/json.hpp>

#include "packing/packing_report.hpp"

namespace soilfabric {

nlohmann::json packingReportToJson(const PackingReport& report);

}  // namespace soilfabric
