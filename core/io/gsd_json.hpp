#pragma once
/// \file
/// The `gsd --json` document (shared/design/interfaces.md): sizes in m, masses in kg.

#include <nlohmann/json.hpp>

#include "gsd/gsd_report.hpp"

namespace soilfabric {

nlohmann::json gsdReportToJson(const GsdReport& report);

}  // namespace soilfabric
