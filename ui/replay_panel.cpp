#include "replay_panel.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTimer>

#include "io/result_frame.hpp"

namespace soilfabric::ui {

namespace {
constexpr int kPlayIntervalMs = 50;
constexpr int kPlaySteps = 200;  // a replay plays in about 10 s whatever its length
}  // namespace

ReplayPanel::ReplayPanel(QWidget* parent) : QWidget(parent) {
  mode_ = new QComboBox(this);
  mode_->addItems({tr("packing order"), tr("compaction")});
  mode_->setToolTip(
      tr("Replay the placement order of the packed specimen, or the frames of "
         "the last compaction"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("replaySlider");
  play_ = new QPushButton(tr("Play"), this);
  play_->setCheckable(true);
  label_ = new QLabel(this);
  label_->setMinimumWidth(220);
  timer_ = new QTimer(this);
  timer_->setInterval(kPlayIntervalMs);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(mode_);
  layout->addWidget(play_);
  layout->addWidget(slider_, 1);
  layout->addWidget(label_);
  connect(mode_, &QComboBox::currentIndexChanged, this, &ReplayPanel::modeChanged);
  connect(slider_, &QSlider::valueChanged, this, &ReplayPanel::sliderMoved);
  connect(play_, &QPushButton::toggled, this, [this](bool on) {
    if (on && slider_->value() >= slider_->maximum()) slider_->setValue(0);
    on ? timer_->start() : timer_->stop();
  });
  connect(timer_, &QTimer::timeout, this, &ReplayPanel::step);
  modeChanged();
}

void ReplayPanel::setSpecimen(std::shared_ptr<const ResultFile> specimen) {
  specimen_ = std::move(specimen);
  diameters_ = specimen_ ? intervalDiameters(*specimen_) : std::vector<double>{};
  modeChanged();
}

void ReplayPanel::clearRecording() {
  recorded_.clear();
  record_stride_ = 1;
  record_seen_ = 0;
  modeChanged();
}

void ReplayPanel::record(std::shared_ptr<const Frame> frame) {
  if (record_seen_++ % record_stride_ != 0) return;
  recorded_.push_back(std::move(frame));
  if (recorded_.size() >= kMaxFrames) {  // keep every other frame, record half as often
    std::vector<std::shared_ptr<const Frame>> kept;
    for (std::size_t i = 0; i < recorded_.size(); i += 2) kept.push_back(recorded_[i]);
    recorded_ = std::move(kept);
    record_stride_ *= 2;
  }
  if (mode_->currentIndex() == 1) slider_->setMaximum(static_cast<int>(recorded_.size()) - 1);
}

void ReplayPanel::modeChanged() {
  const bool packing = mode_->currentIndex() == 0;
  // Packing replays 0..N particles; compaction the recorded frames 0..size-1.
  const int available = packing ? (specimen_ ? static_cast<int>(specimen_->particles.size()) : 0)
                                : static_cast<int>(recorded_.size());
  const QSignalBlocker block(slider_);
  slider_->setRange(0, std::max(packing ? available : available - 1, 0));
  slider_->setValue(slider_->maximum());
  slider_->setEnabled(available > 0);
  play_->setEnabled(available > 0);
  label_->setText(available > 0 ? QString()
                  : packing     ? tr("pack a specimen first")
                                : tr("run a compaction first"));
  if (available > 0) sliderMoved(slider_->value());  // show where the new mode stands
}

void ReplayPanel::sliderMoved(int value) {
  if (mode_->currentIndex() == 0) {
    if (!specimen_) return;
    auto frame = std::make_shared<Frame>();
    frame->stage = "packing";
    const ParticleSet& all = specimen_->particles;
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(value), all.size());
    ParticleSet& p = frame->particles;
    p.resize(n);
    std::copy_n(all.position.begin(), n, p.position.begin());
    std::copy_n(all.radius.begin(), n, p.radius.begin());
    std::copy_n(all.density.begin(), n, p.density.begin());
    std::copy_n(all.interval.begin(), n, p.interval.begin());
    frame->interval_diameters = diameters_;
    label_->setText(tr("%1 of %2 particles placed").arg(n).arg(all.size()));
    emit frameChosen(frame);
  } else {
    if (value < 0 || static_cast<std::size_t>(value) >= recorded_.size()) return;
    const std::shared_ptr<const Frame>& frame = recorded_[static_cast<std::size_t>(value)];
    label_->setText(tr("t = %1 ms (frame %2 of %3)")
                        .arg(frame->time * 1e3, 0, 'g', 4)
                        .arg(value + 1)
                        .arg(recorded_.size()));
    emit frameChosen(frame);
  }
}

void ReplayPanel::step() {
  const int stride = std::max(1, (slider_->maximum() + kPlaySteps - 1) / kPlaySteps);
  const int next = std::min(slider_->value() + stride, slider_->maximum());
  slider_->setValue(next);
  if (next >= slider_->maximum()) play_->setChecked(false);
}

}  // namespace soilfabric::ui
