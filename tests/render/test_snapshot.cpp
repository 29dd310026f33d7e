// Off-screen pictures through OSMesa (no display): baselines at 300 x 300 for the three
// views users rely on, properties any correct picture has, and the layer-skipping of the
// scene between frames.
#include <QtTest>

#include <vtkRenderWindow.h>

#include "colour_maps.hpp"
#include "common/error.hpp"
#include "fabric_scene.hpp"
#include "image_compare.hpp"
#include "offscreen/offscreen_renderer.hpp"
#include "offscreen/snapshot.hpp"
#include "synthetic_frame.hpp"

using namespace soilfabric;
using namespace soilfabric::render;

namespace {

// Pixels within `tolerance` of colour `c` in every channel.
std::size_t pixelsNear(const Image& image, const Rgb& c, int tolerance) {
  const auto target = toBytes(c);
  std::size_t count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      bool near = true;
      for (int k = 0; k < 3; ++k) near = near && std::abs(int(p[k]) - int(target[k])) <= tolerance;
      count += near ? 1 : 0;
    }
  }
  return count;
}

RenderOptions plain() {
  RenderOptions o;
  o.legend = false;  // baselines of the 3D content; legends have their own test
  o.axes = false;
  return o;
}

}  // namespace

class TestSnapshot : public QObject {
  Q_OBJECT
 private slots:
  void intervalColouringMatchesBaseline() {
    RenderOptions o = plain();
    o.colouring = ParticleColouring::Interval;
    o.chains = false;
    const Image image = renderSnapshot(test::syntheticFrame(), o, 300, 300);
    const QString diff = test::compareWithBaseline(image, "intervals");
    QVERIFY2(diff.isEmpty(), qPrintable(diff));
  }

  void fabricWithChainsMatchesBaseline() {
    RenderOptions o = plain();
    o.colouring = ParticleColouring::Fabric;
    o.loose = LooseDisplay::Fade;
    const Image image = renderSnapshot(test::syntheticFrame(), o, 300, 300);
    const QString diff = test::compareWithBaseline(image, "fabric_chains");
    QVERIFY2(diff.isEmpty(), qPrintable(diff));
  }

  void clipViewMatchesBaseline() {
    RenderOptions o = plain();
    o.camera.preset = CameraPreset::Front;
    o.clip = {ClipSettings::Mode::Slab, 1, 0.0, 0.002};
    o.chain_threshold = {ChainThreshold::Kind::Absolute, 0.0};
    const Image image = renderSnapshot(test::syntheticFrame(), o, 300, 300);
    const QString diff = test::compareWithBaseline(image, "clip_slab");
    QVERIFY2(diff.isEmpty(), qPrintable(diff));
  }

  void legendAndAxesAreDrawn() {
    RenderOptions with = plain(), without = plain();
    with.legend = true;
    with.axes = true;
    const Image a = renderSnapshot(test::syntheticFrame(), with, 300, 300);
    const Image b = renderSnapshot(test::syntheticFrame(), without, 300, 300);
    QVERIFY(test::differingPixelShare(a, b, 32) > 0.005);
    const QString diff = test::compareWithBaseline(a, "legend_axes");
    QVERIFY2(diff.isEmpty(), qPrintable(diff));
  }

  void pictureShowsWhatWasAskedFor() {
    RenderOptions o = plain();
    o.colouring = ParticleColouring::Fabric;
    o.chains = false;
    o.particle_scale = 1.0;
    const Image both = renderSnapshot(test::syntheticFrame(), o, 300, 300);
    // Lit spheres: count pixels near the flat colour with a generous tolerance.
    const std::size_t pf = pixelsNear(both, kPrimaryFabricColour, 60);
    const std::size_t lp = pixelsNear(both, kLooseColour, 60);
    QVERIFY2(pf > 2000 && lp > 500, qPrintable(QString("PF %1 px, LP %2 px").arg(pf).arg(lp)));
    o.loose = LooseDisplay::Hide;
    const Image pf_only = renderSnapshot(test::syntheticFrame(), o, 300, 300);
    QCOMPARE(pixelsNear(pf_only, kLooseColour, 30), std::size_t(0));
    QVERIFY(pixelsNear(pf_only, kPrimaryFabricColour, 60) > 2000);
  }

  void emptyFrameRendersBackground() {
    auto frame = std::make_shared<Frame>();
    const Image image = renderSnapshot(frame, plain(), 64, 48);
    QCOMPARE(image.width, 64);
    QCOMPARE(pixelsNear(image, kBackgroundColour, 0), std::size_t(64 * 48));
  }

  void badSizeIsRefused() {
    QVERIFY_THROWS_EXCEPTION(InputError, OffscreenRenderer(0, 100));
    QVERIFY_THROWS_EXCEPTION(InputError, OffscreenRenderer(100, 20000));
  }

  void pngRoundTrips() {
    const Image image = renderSnapshot(test::syntheticFrame(), plain(), 120, 90);
    const std::string path = QDir::tempPath().toStdString() + "/soilfabric-roundtrip.png";
    writePng(path, image);
    const Image back = readPng(path);
    QCOMPARE(back.width, 120);
    QCOMPARE(back.height, 90);
    QVERIFY(back.rgb == image.rgb);
    QVERIFY_THROWS_EXCEPTION(InputError, readPng(path + ".missing"));
  }

  void onlyChangedLayersAreRebuilt() {
    OffscreenRenderer renderer(100, 100);
    FabricScene scene;
    scene.addTo(renderer.window());
    auto frame = test::syntheticFrame();
    RenderOptions o = plain();
    scene.show(frame, o);
    renderer.render();
    const auto first = scene.rebuildCounts();
    QCOMPARE(first.particle_geometry, 1);
    QCOMPARE(first.chains, 1);
    QCOMPARE(first.walls, 1);

    scene.show(frame, o);  // the same frame again: nothing to do
    QCOMPARE(scene.rebuildCounts().particle_geometry, 1);
    QCOMPARE(scene.rebuildCounts().particle_colours, first.particle_colours);
    QCOMPARE(scene.rebuildCounts().chains, 1);

    o.colouring = ParticleColouring::Interval;  // colours only
    scene.show(frame, o);
    QCOMPARE(scene.rebuildCounts().particle_geometry, 1);
    QCOMPARE(scene.rebuildCounts().particle_colours, first.particle_colours + 1);
    QCOMPARE(scene.rebuildCounts().chains, 1);

    auto moved = std::make_shared<Frame>(*frame);  // particles move, walls stay
    moved->particles.position[0].z() += 1e-5;
    scene.show(moved, o);
    QCOMPARE(scene.rebuildCounts().particle_geometry, 2);
    QCOMPARE(scene.rebuildCounts().chains, 2);
    QCOMPARE(scene.rebuildCounts().walls, 1);

    o.chains = false;  // hidden chains cost nothing when contacts change
    auto loaded = std::make_shared<Frame>(*moved);
    loaded->contacts[0].fn *= 2;
    scene.show(loaded, o);
    QCOMPARE(scene.rebuildCounts().chains, 2);
    QCOMPARE(scene.shown().chains, std::size_t(0));
    renderer.render();
  }
};

QTEST_APPLESS_MAIN(TestSnapshot)
#include "test_snapshot.moc"
