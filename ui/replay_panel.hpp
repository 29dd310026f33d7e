#pragma once
/// \file
/// Teaching mode: replay how the specimen was built and loaded. "Packing order" shows the
/// packed specimen growing particle by particle in the order it was placed (the ids are the
/// placement order); "compaction" steps through the frames the view showed during the last
/// compaction. A slider, a play button and the frame's time.

#include <QWidget>

#include <memory>
#include <vector>

#include "io/result_file.hpp"
#include "model/frame.hpp"

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace soilfabric::ui {

class ReplayPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ReplayPanel(QWidget* parent = nullptr);

  /// The packed specimen whose placement order "packing order" replays (null clears it).
  void setSpecimen(std::shared_ptr<const ResultFile> specimen);
  /// Forgets the recorded compaction frames.
  void clearRecording();
  /// Keeps `frame` for the compaction replay. Past kMaxFrames every other frame is dropped,
  /// so a long run stays replayable in bounded memory.
  void record(std::shared_ptr<const Frame> frame);
  std::size_t recordedFrames() const { return recorded_.size(); }
  static constexpr std::size_t kMaxFrames = 400;

  QSlider* slider() const { return slider_; }
  QComboBox* mode() const { return mode_; }

 signals:
  /// The frame the slider points at.
  void frameChosen(std::shared_ptr<const soilfabric::Frame> frame);

 private:
  void modeChanged();
  void sliderMoved(int value);
  void step();

  QComboBox* mode_ = nullptr;
  QSlider* slider_ = nullptr;
  QPushButton* play_ = nullptr;
  QLabel* label_ = nullptr;
  QTimer* timer_ = nullptr;
  std::shared_ptr<const ResultFile> specimen_;
  std::vector<double> diameters_;
  std::vector<std::shared_ptr<const Frame>> recorded_;
  std::size_t record_stride_ = 1, record_seen_ = 0;
};

}  // namespace soilfabric::ui
