#pragma once
/// \file
/// Progress on stderr: a redrawn bar with ETA on a terminal, plain lines otherwise (logs).

#include <chrono>
#include <string>

#include "common/eta_estimate.hpp"

namespace soilfabric::cli {

class Progress {
 public:
  /// `stage` names what is running, e.g. "pack".
  explicit Progress(std::string stage);
  /// Reports `fraction` (0..1) done, with `detail` (e.g. "12000 placed").
  void update(double fraction, const std::string& detail);
  /// Ends the bar line (terminal) and prints the elapsed time.
  void finish(const std::string& detail);

 private:
  std::string stage_;
  bool terminal_ = false;
  std::chrono::steady_clock::time_point start_, last_;
  int last_percent_ = -1;
  EtaEstimate eta_;
};

}  // namespace soilfabric::cli
