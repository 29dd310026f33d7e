// Scene file: defaults, every section read, write-read round trip, error messages.
#include <QtTest>

#include <cmath>

#include "common/error.hpp"
#include "scene/scene_reader.hpp"
#include "scene/scene_writer.hpp"

using namespace soilfabric;

namespace {
QString errorOf(const std::string& text) {
  try {
    parseScene(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}
}  // namespace

class TestSceneReader : public QObject {
  Q_OBJECT
 private slots:
  void emptyObjectIsTheDefaultScene() {
    const Scene s = parseScene("{}");
    QCOMPARE(s, Scene{});
    QCOMPARE(s.contact.kn, 2.0e7);
    QCOMPARE(s.contact.gn, 1.6e4);
    QCOMPARE(s.specimen.porosity, 0.35);
    QCOMPARE(s.gsd.intervals, 20);
    QCOMPARE(s.time.t_end, 0.012);
    QVERIFY(!s.time.dt.has_value());
    QCOMPARE(s.fabric.min_contacts, 4);
    QVERIFY(!s.oedometer.has_value());
    QVERIFY(s.specimen.densify);
    QCOMPARE(s.stop.unbalanced_force.value_or(-1), 0.01);
  }

  void readsEverySection() {
    const Scene s = parseScene(R"({
      "format": "soilfabric-scene/1",
      "gsd": {"points_mm_percent": [[0.5, 0], [1.5, 100]], "intervals": 10},
      "specimen": {"container": {"cylinder": {"diameter": 0.03, "height": 0.02}},
                   "porosity": 0.4, "density": 2600, "arrangement": "discrete",
                   "fill": "original", "seed": 7, "densify": false},
      "particles": [{"x": [0, 0, 0.01], "radius": 0.001, "v": [0, 0, -1], "fixed": true}],
      "walls": [{"point": [0, 0, 0], "normal": [0, 0, 2]}],
      "contact": {"kn": 1e6, "restitution": 0.5, "tension": true, "mu": 0.3,
                  "wall": {"kn": 2e6, "mu": 0.1}},
      "gravity": [0, 0, -9.81],
      "time": {"dt": 1e-7, "steps": 1000, "output_every": 1e-5, "dt_check": "warn"},
      "oedometer": {"mode": "velocity", "velocity": 0.01},
      "stop": {"kinetic_energy": 0, "unbalanced_force": null},
      "fabric": {"min_contacts": 3, "relative_threshold": 0.5}
    })");
    QCOMPARE(s.gsd.points[1].diameter, 1.5e-3);
    QCOMPARE(s.gsd.intervals, 10);
    QCOMPARE(s.specimen.container.shape(), Container::Shape::Cylinder);
    QCOMPARE(s.specimen.container.extent().z(), 0.02);
    QCOMPARE(s.specimen.arrangement, Arrangement::Discrete);
    QCOMPARE(s.specimen.fill, PackingFill::Original);
    QCOMPARE(s.specimen.seed, std::uint64_t{7});
    QVERIFY(!s.specimen.densify);
    QVERIFY(!s.stop.unbalanced_force.has_value());  // null: the kinetic energy alone
    QCOMPARE(s.particles.size(), std::size_t{1});
    QCOMPARE(s.particles[0].fixed, true);
    QCOMPARE(s.particles[0].density, 2650.0);
    QCOMPARE(s.walls->at(0).normal[2], 1.0);  // normalised
    QCOMPARE(s.contact.restitution.value(), 0.5);
    QCOMPARE(s.contact.wall.kn.value(), 2e6);
    QVERIFY(!s.contact.wall.gn.has_value());
    QCOMPARE(s.gravity[2], -9.81);
    QCOMPARE(s.time.steps.value(), std::int64_t{1000});
    QCOMPARE(s.time.dt_check_warn, true);
    QCOMPARE(s.oedometer->mode, PistonMode::Velocity);
    QCOMPARE(s.fabric.relative_threshold.value(), 0.5);
  }

  void writtenSceneReadsBackEqual() {
    Scene s;
    s.specimen.container = Container::cylinder(0.025, 0.03);
    s.particles.push_back({{0.001, 0.002, 0.003}, 0.0005, 2500, {1, 2, 3}, {4, 5, 6}, true});
    s.walls = std::vector<WallSpec>{{{0, 0, 0}, {0, 0, 1}, {0, 0, 0.1}}};
    s.oedometer = OedometerSection{};
    s.oedometer->loading = Loading::QuasiStatic;
    s.contact.wall.mu = 0.2;
    s.time.dt = 3e-8;
    s.specimen.densify = false;
    s.stop.unbalanced_force.reset();
    const Scene back = parseScene(dumpScene(s));
    // Grading diameters go through mm in the file: compare those to rounding.
    QCOMPARE(back.gsd.points.size(), s.gsd.points.size());
    for (std::size_t i = 0; i < s.gsd.points.size(); ++i) {
      QVERIFY(std::abs(back.gsd.points[i].diameter - s.gsd.points[i].diameter) <=
              1e-15 * s.gsd.points[i].diameter);
    }
    Scene back_same_gsd = back;
    back_same_gsd.gsd = s.gsd;
    QVERIFY(back_same_gsd == s);
  }

  void messagesNameTheKeyTheValueAndTheRange() {
    const QString m = errorOf(R"({"contact": {"kn": -5}})");
    QVERIFY2(m.contains("contact.kn") && m.contains("-5") && m.contains("> 0") && m.contains("N/m"),
             qPrintable(m));
    const QString unknown = errorOf(R"({"contact": {"kn": 1, "kappa": 2}})");
    QVERIFY2(unknown.contains("contact.kappa") && unknown.contains("unknown key"),
             qPrintable(unknown));
    const QString syntax = errorOf("{\n  \"gsd\": {,}\n}");
    QVERIFY2(syntax.contains("line 2"), qPrintable(syntax));
    const QString point =
        errorOf(R"({"gsd": {"points_mm_percent": [[1, 0], [2, 50], [3, 40], [4, 100]]}})");
    QVERIFY2(point.contains("gsd.points_mm_percent[2]"), qPrintable(point));
    // The servo gain of the densification's old top wall is gone with it (its piston has
    // none): a scene that still sets it is told so, not silently run another way.
    const QString gain = errorOf(R"({"specimen": {"densify_gain": 0.2}})");
    QVERIFY2(gain.contains("specimen.densify_gain") && gain.contains("unknown key"),
             qPrintable(gain));
    const QString loading = errorOf(R"({"oedometer": {"loading": "slow"}})");
    QVERIFY2(loading.contains("oedometer.loading") && loading.contains("slow") &&
                 loading.contains("quasi-static"),
             qPrintable(loading));
    // A velocity-driven piston has no stress to minimise onto.
    const QString velocity = errorOf(
        R"({"oedometer": {"mode": "velocity", "velocity": 0.01, "loading": "quasi-static"}})");
    QVERIFY2(velocity.contains("oedometer.loading") && velocity.contains("velocity"),
             qPrintable(velocity));
  }
};

QTEST_APPLESS_MAIN(TestSceneReader)
#include "test_scene_reader.moc"
