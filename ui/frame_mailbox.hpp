#pragma once
/// \file
/// Hands the newest Frame from the worker thread to the GUI thread. The worker publishes,
/// the GUI takes on a timer; the mutex is held only for a pointer swap, so neither side
/// ever waits for the other's work, and frames the GUI had no time for are simply dropped.

#include <memory>
#include <mutex>

#include "model/frame.hpp"

namespace soilfabric::ui {

class FrameMailbox {
 public:
  /// Replaces any frame not yet taken.
  void publish(std::shared_ptr<const Frame> frame) {
    std::lock_guard<std::mutex> lock(mutex_);
    frame_ = std::move(frame);
  }
  /// The newest frame since the last take, or null.
  std::shared_ptr<const Frame> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(frame_, nullptr);
  }

 private:
  std::mutex mutex_;
  std::shared_ptr<const Frame> frame_;
};

}  // namespace soilfabric::ui
