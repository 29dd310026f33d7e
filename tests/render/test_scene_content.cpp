// What the pictures contain, checked without OpenGL: visibility under clip, slab and hidden
// loose particles; force-chain selection, end points and thickness; colours; wall
// rectangles; camera placement.
#include <QtTest>

#include <cmath>

#include "camera_placement.hpp"
#include "common/error.hpp"
#include "scene_content.hpp"
#include "synthetic_frame.hpp"

using namespace soilfabric;
using namespace soilfabric::render;

class TestSceneContent : public QObject {
  Q_OBJECT
 private slots:
  void allParticlesVisibleByDefault() {
    const auto frame = test::syntheticFrame();
    QCOMPARE(visibleParticles(*frame, RenderOptions{}).size(), std::size_t(125));
  }

  void halfSpaceAndSlabKeepTheRightCentres() {
    const auto frame = test::syntheticFrame();
    RenderOptions o;
    o.clip = {ClipSettings::Mode::HalfSpace, 1, 0.0, 0.0};
    for (std::int32_t id : visibleParticles(*frame, o))
      QVERIFY(frame->particles.position[static_cast<std::size_t>(id)].y() <= 0.0);
    QCOMPARE(visibleParticles(*frame, o).size(), std::size_t(75));  // y layers -2, -1, 0
    o.clip = {ClipSettings::Mode::Slab, 0, 0.002, 0.001};           // the layer x = 0.002
    QCOMPARE(visibleParticles(*frame, o).size(), std::size_t(25));
  }

  void hiddenLooseParticlesAreNotDrawn() {
    const auto frame = test::syntheticFrame();
    RenderOptions o;
    o.loose = LooseDisplay::Hide;
    const auto ids = visibleParticles(*frame, o);
    QCOMPARE(ids.size(), std::size_t(63));  // (i + j + k) even
    for (std::int32_t id : ids)
      QCOMPARE(frame->particles.fabric[static_cast<std::size_t>(id)], FabricClass::PrimaryFabric);
  }

  void chainsAboveTheMeanOnly() {
    const auto frame = test::syntheticFrame();
    RenderOptions o;
    const ForceChains chains = forceChains(*frame, o);
    double sum = 0;
    for (const ContactRow& c : frame->contacts) sum += c.fn;
    QCOMPARE(chains.mean_force, sum / frame->contacts.size());
    QCOMPARE(chains.threshold, chains.mean_force);
    std::size_t above = 0;
    for (const ContactRow& c : frame->contacts) above += c.fn > chains.mean_force ? 1 : 0;
    QCOMPARE(chains.segments.size(), above);
    for (const ChainSegment& s : chains.segments) QVERIFY(s.fn > chains.threshold);
    QCOMPARE(chains.max_force, 6.0);
  }

  void absoluteThresholdAndClipSelectChains() {
    const auto frame = test::syntheticFrame();
    RenderOptions o;
    o.chain_threshold = {ChainThreshold::Kind::Absolute, 4.5};
    // fn > 4.5: the 25 vertical contacts of the bottom layer and the 25 wall contacts.
    QCOMPARE(forceChains(*frame, o).segments.size(), std::size_t(50));
    o.clip = {ClipSettings::Mode::HalfSpace, 0, -0.003, 0.0};  // the layer x = -0.004 only
    QCOMPARE(forceChains(*frame, o).segments.size(), std::size_t(10));
  }

  void wallChainsEndOnTheWall() {
    const auto frame = test::syntheticFrame();
    RenderOptions o;
    o.chain_threshold = {ChainThreshold::Kind::Absolute, 5.5};  // only the wall contacts
    const ForceChains chains = forceChains(*frame, o);
    QCOMPARE(chains.segments.size(), std::size_t(25));
    for (const ChainSegment& s : chains.segments) {
      QCOMPARE(s.to.z(), frame->walls[4].point.z());
      QCOMPARE(s.to.x(), s.from.x());
      QCOMPARE(s.to.y(), s.from.y());
    }
  }

  void chainThicknessFollowsForceWithAFloor() {
    const auto frame = test::syntheticFrame();
    RenderOptions o;
    o.chain_threshold = {ChainThreshold::Kind::Absolute, 0.0};
    const ForceChains chains = forceChains(*frame, o);
    QCOMPARE(chains.max_radius, o.chain_radius_factor * 0.001);  // median of the chain grains
    QCOMPARE(chainRadius(6.0, chains), chains.max_radius);
    QCOMPARE(chainRadius(3.0, chains), 0.5 * chains.max_radius);
    QCOMPARE(chainRadius(0.01, chains), kMinChainRadiusFraction * chains.max_radius);
    QVERIFY(chainColour(6.0, chains).r < chainColour(0.3, chains).r);  // strong is darker
  }

  void fabricColoursAndFading() {
    const auto frame = test::syntheticFrame();
    RenderOptions o;
    o.colouring = ParticleColouring::Fabric;
    const std::vector<std::int32_t> ids{0, 1};  // PF, LP
    const auto legend = particleLegend(*frame, o);
    QCOMPARE(legend.categories.size(), std::size_t(2));
    auto bytes = particleColours(*frame, ids, o, legend);
    const auto pf = toBytes(kPrimaryFabricColour), lp = toBytes(kLooseColour);
    QCOMPARE(bytes[0], pf[0]);
    QCOMPARE(bytes[3], lp[0]);
    o.loose = LooseDisplay::Fade;
    bytes = particleColours(*frame, ids, o, legend);
    QCOMPARE(bytes[0], pf[0]);  // PF unchanged
    QCOMPARE(bytes[3], toBytes(blend(kLooseColour, kBackgroundColour, 0.7))[0]);
  }

  void intervalLegendNamesEachInterval() {
    const auto frame = test::syntheticFrame();
    RenderOptions o;
    o.colouring = ParticleColouring::Interval;
    const auto legend = particleLegend(*frame, o);
    QCOMPARE(legend.categories.size(), std::size_t(2));
    QCOMPARE(QString::fromStdString(legend.categories[0].first), QString("0: 2 mm"));
    QCOMPARE(QString::fromStdString(legend.categories[1].first), QString("1: 1.4 mm"));
  }

  void coordinationCountsWallsToo() {
    const auto frame = test::syntheticFrame();
    const auto counts = contactCounts(*frame);
    QCOMPARE(counts[0], 4.0);   // corner of the base: +x, +y, +z neighbours and the base
    QCOMPARE(counts[62], 6.0);  // the centre (2, 2, 2)
  }

  void wallRectanglesSpanTheCell() {
    const auto frame = test::syntheticFrame();
    const auto quads = wallQuads(*frame);
    QCOMPARE(quads.size(), std::size_t(6));
    for (const Vec3& c : quads[4].corners) {  // the base
      QCOMPARE(c.z(), -0.005);
      QCOMPARE(std::abs(c.x()), 0.005);
      QCOMPARE(std::abs(c.y()), 0.005);
    }
    const Bounds b = frameBounds(*frame);
    QCOMPARE(b.lo.x(), -0.005);
    QCOMPARE(b.hi.z(), 0.005);
  }

  void cylinderWallIsFacetsAroundItsAxis() {
    // A cylinder cell (curved side, base, top): the side is 48 facets on its radius over
    // the base-to-top height, the base a disc of 48 wedges out to the radius, chains end
    // on the curved wall.
    auto frame = std::make_shared<Frame>(*test::syntheticFrame());
    const double radius = 0.008;
    WallState side;
    side.radius = radius;
    WallState base = frame->walls[4], top = frame->walls[5];
    frame->walls = {side, base, top};
    const auto quads = wallQuads(*frame);
    QCOMPARE(quads.size(), std::size_t(3 * 48));
    for (std::size_t k = 0; k < 48; ++k) {
      for (const Vec3& c : quads[k].corners) {
        QVERIFY(std::abs(std::hypot(c.x(), c.y()) - radius) < 1e-12);
        QVERIFY(std::abs(std::abs(c.z()) - 0.005) < 1e-12);
      }
    }
    for (std::size_t k = 48; k < 96; ++k) {  // the base
      for (const Vec3& c : quads[k].corners) {
        QVERIFY(std::hypot(c.x(), c.y()) <= radius * (1 + 1e-12));
        QCOMPARE(c.z(), -0.005);
      }
      QVERIFY(std::abs(std::hypot(quads[k].corners[1].x(), quads[k].corners[1].y()) - radius) <
              1e-12);
    }
    const Bounds b = frameBounds(*frame);
    QVERIFY(std::abs(b.hi.x() - radius) < 1e-12);
    const Vec3 x(0.003, 0.004, 0.001);
    const Vec3 touch = side.nearestPoint(x);
    QVERIFY((touch - Vec3(0.6 * radius, 0.8 * radius, 0.001)).norm() < 1e-15);
  }

  void presetCameraFitsTheBoundingSphere() {
    Bounds b{Vec3(-1, -1, -1), Vec3(1, 1, 1)};
    for (CameraPreset p :
         {CameraPreset::Iso, CameraPreset::Front, CameraPreset::Side, CameraPreset::Top}) {
      CameraSettings s;
      s.preset = p;
      const CameraPlacement c = placeCamera(b, s, 1.0);
      const double distance = (c.position - c.focal_point).norm();
      QVERIFY(std::abs(distance - std::sqrt(3.0) / std::sin(15.0 * M_PI / 180.0)) < 1e-9);
      QVERIFY(std::abs(c.view_up.dot(c.position - c.focal_point)) < 1e-9 * distance ||
              p == CameraPreset::Iso);
    }
    CameraSettings wide;
    wide.zoom = 2.0;
    QVERIFY((placeCamera(b, wide, 1.0).position).norm() <
            (placeCamera(b, {}, 1.0).position).norm());
    CameraSettings explicitEye;
    explicitEye.position = Vec3(0, 0, 10);
    explicitEye.view_up = Vec3(0, 2, 0);
    const CameraPlacement c = placeCamera(b, explicitEye, 1.0);
    QCOMPARE(c.position, Vec3(0, 0, 10));
    QCOMPARE(c.view_up, Vec3(0, 1, 0));
  }

  void pickingFindsTheFirstSphereOnTheRay() {
    const auto frame = test::syntheticFrame();
    std::vector<std::int32_t> all(125);
    for (int i = 0; i < 125; ++i) all[static_cast<std::size_t>(i)] = i;
    const Vec3 row(0.0, -0.004, -0.004);  // the bottom front row, ids 0..4 along +x
    QCOMPARE(pickParticle(*frame, all, 1.0, row - Vec3(1, 0, 0), Vec3(1, 0, 0)).value_or(-1), 0);
    QCOMPARE(pickParticle(*frame, all, 1.0, row + Vec3(1, 0, 0), Vec3(-2, 0, 0)).value_or(-1), 4);
    QVERIFY(
        !pickParticle(*frame, all, 1.0, Vec3(0, -0.0049, -0.0049) - Vec3(1, 0, 0), Vec3(1, 0, 0)));
    const std::vector<std::int32_t> without_first{1, 2, 3, 4};  // hidden ones are not picked
    QCOMPARE(
        pickParticle(*frame, without_first, 1.0, row - Vec3(1, 0, 0), Vec3(1, 0, 0)).value_or(-1),
        1);
  }

  void optionNamesRoundTripAndBadNamesAreRefused() {
    for (auto c : {ParticleColouring::Interval, ParticleColouring::Fabric,
                   ParticleColouring::Coordination, ParticleColouring::Force})
      QCOMPARE(parseColouring(colouringName(c), "f"), c);
    try {
      parseColouring("pink", "--colour");
      QFAIL("accepted a bad name");
    } catch (const InputError& e) {
      QVERIFY(QString(e.what()).contains("--colour"));
      QVERIFY(QString(e.what()).contains("interval"));
    }
  }
};

QTEST_APPLESS_MAIN(TestSceneContent)
#include "test_scene_content.moc"
