// Equal-mass intervals and integer particle counts (method.md, section 1).
#include <QtTest>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "gsd/equal_mass_intervals.hpp"
#include "gsd/particle_list.hpp"

using namespace soilfabric;

namespace {
GradingCurve sand() { return GradingCurve({{0.6e-3, 0}, {1e-3, 30}, {2e-3, 80}, {3e-3, 100}}); }
}  // namespace

class TestParticleList : public QObject {
  Q_OBJECT
 private slots:
  void intervalsHaveEqualMassAndGeometricMeanDiameter() {
    const GradingCurve c = sand();
    const auto intervals = splitEqualMass(c, 20);
    QCOMPARE(intervals.size(), std::size_t{20});
    double fractions = 0.0;
    for (std::size_t i = 0; i < intervals.size(); ++i) {
      const SizeInterval& s = intervals[i];
      QCOMPARE(s.index, static_cast<int>(i));
      fractions += s.mass_fraction;
      QVERIFY(s.d_begin < s.d_end);
      QVERIFY(std::abs(s.d - std::sqrt(s.d_begin * s.d_end)) < 1e-18);
      // Each interval holds 5 % of the mass by the curve itself.
      QVERIFY(std::abs(c.percentPassing(s.d_end) - c.percentPassing(s.d_begin) - 5.0) < 1e-9);
      if (i > 0) QCOMPARE(s.d_end, intervals[i - 1].d_begin);  // contiguous, coarse to fine
    }
    QVERIFY(std::abs(fractions - 1.0) < 1e-12);
    QCOMPARE(intervals.front().d_end, 3e-3);
    QCOMPARE(intervals.back().d_begin, 0.6e-3);
  }

  void intervalCountIsAParameter() {
    QCOMPARE(splitEqualMass(sand(), 7).size(), std::size_t{7});
    QVERIFY_THROWS_EXCEPTION(InputError, splitEqualMass(sand(), 0));
    QVERIFY_THROWS_EXCEPTION(InputError, splitEqualMass(sand(), 1001));
  }

  void countsWalkCoarseToFineWithCarry() {
    const Container box = Container::box(Vec3(0.01, 0.012, 0.015));
    const SpecimenMaterial material{0.35, 2650.0};
    const ParticleList list = buildParticleList(splitEqualMass(sand(), 20), box, material);
    const double solid = box.volume() * 2650.0 * 0.65;
    QVERIFY(std::abs(list.solid_mass - solid) < 1e-15 * solid);

    double asked = 0.0, realised = 0.0, carry = 0.0;
    std::int64_t total = 0;
    for (const IntervalCount& c : list.intervals) {
      asked += c.mass_asked;
      realised += c.mass_realised;
      total += c.count;
      const double m = 2650.0 * std::numbers::pi / 6.0 * std::pow(c.interval.d, 3);
      QVERIFY(std::abs(c.particle_mass - m) < 1e-12 * m);
      QVERIFY(c.count >= 0);
      QVERIFY(std::abs(c.mass_realised - static_cast<double>(c.count) * m) <
              1e-12 * m * (c.count + 1));
      // The count is the largest integer that fits the asked mass plus the carry.
      const double available = c.mass_asked + carry;
      QVERIFY(c.mass_realised <= available * (1 + 1e-12));
      QVERIFY(available - c.mass_realised < m);
      carry = available - c.mass_realised;
    }
    QVERIFY(std::abs(asked - solid) < 1e-12 * solid);  // interval masses sum to the total
    QCOMPARE(total, list.total_count);
    QVERIFY(std::abs(list.realised_mass - realised) < 1e-12 * solid);
    QVERIFY(std::abs(list.realised_mass + list.unrealised_mass - solid) < 1e-12 * solid);
    QVERIFY(list.unrealised_mass >= -1e-15 * solid);
    QVERIFY(list.unrealised_mass < list.intervals.back().particle_mass);
    QCOMPARE(static_cast<std::int64_t>(list.radii().size()), list.total_count);
    QCOMPARE(list.radii().front(), 0.5 * list.intervals.front().interval.d);
    QCOMPARE(list.intervalOfEach().back(), 19);
  }

  void rejectsImpossibleSpecimens() {
    const auto intervals = splitEqualMass(sand(), 20);
    const Container box = Container::box(Vec3(0.02, 0.02, 0.02));
    const auto message = [&](const Container& c, SpecimenMaterial m) -> QString {
      try {
        buildParticleList(intervals, c, m);
      } catch (const InputError& e) {
        return e.what();
      }
      return {};
    };
    QVERIFY(message(box, {0.0, 2650}).contains("specimen.porosity"));
    QVERIFY(message(box, {1.0, 2650}).contains("specimen.porosity"));
    QVERIFY(message(box, {0.35, -1}).contains("specimen.density"));
    QVERIFY(message(Container::box(Vec3(0.002, 0.02, 0.02)), {0.35, 2650})
                .contains("specimen.container"));
    QVERIFY(message(Container::box(Vec3(2, 2, 2)), {0.35, 2650}).contains("at most"));
    QVERIFY_THROWS_EXCEPTION(InputError, Container::box(Vec3(0.01, 0.0, 0.01)));
    QVERIFY_THROWS_EXCEPTION(InputError, Container::cylinder(0.01, -1));
  }

  void cylinderVolume() {
    const Container c = Container::cylinder(0.02, 0.03);
    QVERIFY(std::abs(c.volume() - std::numbers::pi * 0.01 * 0.01 * 0.03) < 1e-18);
    QVERIFY(c.containsSphere(Vec3(0.009, 0, 0), 0.001));
    QVERIFY(!c.containsSphere(Vec3(0.0095, 0, 0), 0.001));
    QVERIFY(!c.containsSphere(Vec3(0, 0, 0.0145), 0.001));
  }
};

QTEST_APPLESS_MAIN(TestParticleList)
#include "test_particle_list.moc"
