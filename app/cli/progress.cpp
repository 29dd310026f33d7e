#include "cli/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace soilfabric::cli {

Progress::Progress(std::string stage)
    : stage_(std::move(stage)),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(double fraction, const std::string& detail) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
  char eta[32] = "ETA unknown";
  if (const std::optional<double> left = eta_.update(fraction, elapsed))
    std::snprintf(eta, sizeof eta, "ETA %.1f s", *left);
  if (terminal_) {
    if (std::chrono::duration<double>(now - last_).count() < 0.1 && percent < 100) return;
    const int filled = percent * 30 / 100;
    std::fprintf(stderr, "\r%s [%-30s] %3d%% %s, %s   ", stage_.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(), percent,
                 detail.c_str(), eta);
    std::fflush(stderr);
  } else {
    // Plain lines every 10 % (or every 10 s on a slow stage) keep logs short.
    if (percent / 10 == last_percent_ / 10 &&
        std::chrono::duration<double>(now - last_).count() < 10.0)
      return;
    std::fprintf(stderr, "%s: %d%% %s, elapsed %.1f s, %s\n", stage_.c_str(), percent,
                 detail.c_str(), elapsed, eta);
  }
  last_percent_ = percent;
  last_ = now;
}

void Progress::finish(const std::string& detail) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (terminal_) std::fprintf(stderr, "\n");
  std::fprintf(stderr, "%s: done in %.2f s, %s\n", stage_.c_str(), elapsed, detail.c_str());
}

}  // namespace soilfabric::cli
