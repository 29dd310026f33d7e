// The desktop application's responsiveness under Xvfb with software rendering
// (docs/benchmarks.md, "GUI"): frames per second of the live view with a new frame every
// time (as while a run is watched), the GUI event-loop latency while a compaction runs on
// the worker, and the time from Stop to the end of the job.
//
// usage: xvfb-run -a -s "-screen 0 1600x1000x24" bench_gui SPECIMEN.h5 [SPECIMEN2.h5 ...]
#include <QApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "fabric_scene.hpp"
#include "io/result_file.hpp"
#include "io/result_frame.hpp"
#include "main_window.hpp"
#include "stand_in_contacts.hpp"
#include "vtk_view.hpp"

using namespace soilfabric;

namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

// Frames per second of `view` over about 3 s, each frame with moved particles.
void measureLiveView(ui::MainWindow& window, const std::string& path) {
  auto base = std::make_shared<Frame>(frameFromResult(readResultFile(path)));
  if (base->contacts.empty()) bench::addTouchingContacts(*base);  // chains drawn too
  ui::VtkView* view = window.view();
  view->showFrame(base, view->options());
  QTest::qWait(500);
  const int before = view->framesDrawn();
  QElapsedTimer clock;
  clock.start();
  int shown = 0;
  std::vector<double> paint, total;
  while (clock.elapsed() < 3000) {
    QElapsedTimer frame_clock;
    frame_clock.start();
    auto next = std::make_shared<Frame>(*base);
    for (Vec3& x : next->particles.position) x.z() -= 1e-7 * ++shown;
    view->showFrame(next, view->options());
    view->repaint();  // draw now, as fast as the renderer can
    QCoreApplication::processEvents();
    paint.push_back(view->lastPaintMs());
    total.push_back(static_cast<double>(frame_clock.nsecsElapsed()) * 1e-6);
  }
  // A drawn picture has many colours; a failed one has one or two.
  const QImage picture = view->grabFramebuffer();
  QSet<QRgb> colours;
  for (int y = 0; y < picture.height(); y += 4)
    for (int x = 0; x < picture.width(); x += 4) colours.insert(picture.pixel(x, y));
  std::printf("  per frame: paintGL (VTK render + blit) median %.0f ms of %.0f ms in all\n",
              percentile(paint, 0.5), percentile(total, 0.5));
  std::printf("  (last picture: %lld distinct colours, %zu chains drawn)\n",
              static_cast<long long>(colours.size()), view->scene().shown().chains);
  const double seconds = clock.elapsed() / 1000.0;
  std::printf("live view, %zu particles, %zu contacts, %dx%d px: %.1f frames/s (%d frames)\n",
              base->particles.size(), base->contacts.size(), view->width(), view->height(),
              (view->framesDrawn() - before) / seconds, view->framesDrawn() - before);
}

}  // namespace

int main(int argc, char** argv) {
  ui::VtkView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QCoreApplication::setOrganizationName("SoilFabricBench");
  QSettings().clear();  // the default layout, not one a previous run left
  ui::MainWindow window;
  window.resize(1400, 900);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) {
    std::fprintf(stderr, "bench_gui: the window was never shown (no display?)\n");
    return 1;
  }
  for (int i = 1; i < argc; ++i) measureLiveView(window, argv[i]);

  // Event-loop latency while the default scene compacts: a 10 ms timer's lateness.
  QSignalSpy finished(&window, &ui::MainWindow::jobFinished);
  window.startJob(ui::PipelineJob::RunAll);
  QElapsedTimer wait;
  wait.start();
  while (window.stageLabel()->text() != "compaction" && wait.elapsed() < 120000) QTest::qWait(20);
  std::vector<double> late;
  QElapsedTimer clock;
  clock.start();
  qint64 last = clock.elapsed();
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, [&] {
    const qint64 now = clock.elapsed();
    late.push_back(static_cast<double>(now - last - 10));
    last = now;
  });
  tick.start(10);
  QTest::qWait(8000);
  tick.stop();
  std::printf(
      "event loop during compaction (%zu ticks of 10 ms over 8 s, live view updating): "
      "lateness median %.0f ms, 95th percentile %.0f ms, max %.0f ms\n",
      late.size(), percentile(late, 0.5), percentile(late, 0.95), percentile(late, 1.0));

  std::vector<double> stops;
  for (int k = 0; k < 3; ++k) {
    if (k > 0) {
      window.startJob(ui::PipelineJob::Compact);
      QTest::qWait(1500);
    }
    QElapsedTimer stop_clock;
    stop_clock.start();
    window.stop();
    finished.clear();
    finished.wait(10000);
    stops.push_back(static_cast<double>(stop_clock.elapsed()));
  }
  std::printf("stop latency (3 stops during compaction): %.0f, %.0f, %.0f ms\n", stops[0], stops[1],
              stops[2]);
  return 0;
}
