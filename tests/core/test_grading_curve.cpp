// Grading curve: interpolation in log(d), characteristic sizes, validation.
#include <QtTest>

#include <cmath>

#include "common/error.hpp"
#include "gsd/equal_mass_intervals.hpp"
#include "gsd/grading_curve.hpp"

using namespace soilfabric;

class TestGradingCurve : public QObject {
  Q_OBJECT
 private slots:
  void interpolatesLinearlyInLogDiameter() {
    const GradingCurve c({{1e-3, 0.0}, {4e-3, 100.0}});
    // Half way in log(d) between 1 and 4 mm is 2 mm.
    QCOMPARE(c.percentPassing(2e-3), 50.0);
    QVERIFY(std::abs(c.diameterAt(50.0) - 2e-3) < 1e-15);
    QCOMPARE(c.percentPassing(0.5e-3), 0.0);
    QCOMPARE(c.percentPassing(5e-3), 100.0);
  }

  void inverseIsConsistentAtEveryLevel() {
    const GradingCurve c({{0.6e-3, 0}, {1e-3, 30}, {2e-3, 80}, {3e-3, 100}});
    for (double p = 1.0; p < 100.0; p += 3.7) {
      QVERIFY2(std::abs(c.percentPassing(c.diameterAt(p)) - p) < 1e-9,
               qPrintable(QString::number(p)));
    }
  }

  void characteristicSizesOfAUniformInLogCurve() {
    // P = 100 ln(d/dmin)/ln(R): D_p = dmin R^(p/100), so Cu = R^0.5, Cc = R^-0.1.
    const double r = 9.0;
    const GradingCurve c({{1e-3, 0.0}, {r * 1e-3, 100.0}});
    QVERIFY(std::abs(c.uniformity() - 3.0) < 1e-12);
    QVERIFY(std::abs(c.curvature() - std::pow(r, -0.1)) < 1e-12);
    QCOMPARE(c.gradingClass(), GradingClass::WideGraded);
    const GradingCurve narrow({{1e-3, 0.0}, {4e-3, 100.0}});
    QVERIFY(std::abs(narrow.uniformity() - 2.0) < 1e-12);
    QCOMPARE(narrow.gradingClass(), GradingClass::NarrowGraded);
  }

  void flatStretchIsAGap() {
    // Gap-graded: nothing between 1 and 2 mm.
    const GradingCurve c({{0.5e-3, 0}, {1e-3, 40}, {2e-3, 40}, {4e-3, 100}});
    QCOMPARE(c.percentPassing(1.5e-3), 40.0);
    QVERIFY(std::abs(c.diameterAt(40.0) - 1e-3) < 1e-15);
    QVERIFY(c.diameterAt(40.0001) > 2e-3);
  }

  void gapsAreTheFlatStretchesBetweenZeroAndHundred() {
    // Flat at 0 % (no grains yet) and at 100 % (no grains left) are no gaps; two flat
    // segments in a row are one gap.
    const GradingCurve c({{0.2e-3, 0},
                          {0.3e-3, 0},
                          {0.5e-3, 20},
                          {0.8e-3, 20},
                          {1e-3, 20},
                          {2e-3, 60},
                          {3e-3, 60},
                          {4e-3, 100},
                          {5e-3, 100}});
    const auto gaps = c.gaps();
    QCOMPARE(gaps.size(), std::size_t{2});
    QCOMPARE(gaps[0].d_lo, 0.5e-3);
    QCOMPARE(gaps[0].d_hi, 1e-3);
    QCOMPARE(gaps[0].percent, 20.0);
    QCOMPARE(gaps[1].d_lo, 2e-3);
    QCOMPARE(gaps[1].d_hi, 3e-3);
    QCOMPARE(c.coarsestDiameterAt(20.0), 1e-3);  // the grains above the gap start here
    QCOMPARE(c.diameterAt(20.0), 0.5e-3);        // the ones below end here
    QCOMPARE(c.coarsestDiameterAt(40.0), c.diameterAt(40.0));
  }

  void gapOnAnIntervalBoundaryBelongsToNeitherNeighbour() {
    // Gap-graded: nothing between 0.4 and 2 mm, at 25 % passing, a boundary of 20
    // intervals (and, within rounding, at 30 % for 10: 100 (1 - 7/10) is 30.000000000000004).
    for (const auto& [level, count] : {std::pair{25.0, 20}, std::pair{30.0, 10}}) {
      const GradingCurve c({{0.3e-3, 0}, {0.4e-3, level}, {2e-3, level}, {3e-3, 100}});
      const std::vector<SizeInterval> intervals = splitEqualMass(c, count);
      for (const SizeInterval& s : intervals) {
        // Every representative size is one the soil has: none falls in the gap.
        QVERIFY2(!(s.d > 0.4e-3 && s.d < 2e-3), qPrintable(QString::number(s.d)));
        QVERIFY(s.d_begin >= 2e-3 || s.d_end <= 0.4e-3);
      }
      QVERIFY(gapWarnings(c, intervals).empty());
    }
  }

  void gapInsideAnIntervalIsReported() {
    // The gap at 27 % lies inside the interval of 25-30 % passing (index 14 of 20): its
    // mass sits on both sides of the gap, and its grains get a size in between.
    const GradingCurve c({{0.3e-3, 0}, {0.4e-3, 27}, {2e-3, 27}, {3e-3, 100}});
    const std::vector<SizeInterval> intervals = splitEqualMass(c, 20);
    const std::vector<std::string> warnings = gapWarnings(c, intervals);
    QCOMPARE(warnings.size(), std::size_t{1});
    QVERIFY2(warnings[0].find("interval 14 ") == 0, warnings[0].c_str());
    QVERIFY(warnings[0].find("27 %") != std::string::npos);
    QVERIFY(warnings[0].find("gsd.intervals") != std::string::npos);
    // With 100 intervals 27 % is a boundary: no warning.
    QVERIFY(gapWarnings(c, splitEqualMass(c, 100)).empty());
  }

  void firstPointAbovePercentZeroHoldsTheFines() {
    const GradingCurve c({{1e-3, 10}, {2e-3, 100}});
    QCOMPARE(c.diameterAt(5.0), 1e-3);
    QCOMPARE(c.percentPassing(0.9e-3), 0.0);
  }

  void rejectsInvalidCurves_data() {
    QTest::addColumn<QVector<double>>("flat");  // d0, p0, d1, p1, ...
    QTest::addColumn<QString>("expected");
    QTest::newRow("one point") << QVector<double>{1e-3, 100} << "at least 2 points";
    QTest::newRow("decreasing percent")
        << QVector<double>{1e-3, 0, 2e-3, 60, 3e-3, 50, 4e-3, 100} << "not monotonic";
    QTest::newRow("equal diameters") << QVector<double>{1e-3, 0, 1e-3, 100} << "increase strictly";
    QTest::newRow("decreasing diameter")
        << QVector<double>{2e-3, 0, 1e-3, 100} << "increase strictly";
    QTest::newRow("zero diameter") << QVector<double>{0.0, 0, 1e-3, 100} << "> 0";
    QTest::newRow("negative diameter") << QVector<double>{-1e-3, 0, 1e-3, 100} << "> 0";
    QTest::newRow("percent above 100") << QVector<double>{1e-3, 0, 2e-3, 120} << "0..100";
    QTest::newRow("percent below 0") << QVector<double>{1e-3, -5, 2e-3, 100} << "0..100";
    QTest::newRow("never reaches 100") << QVector<double>{1e-3, 0, 2e-3, 90} << "reach 100";
    QTest::newRow("nan") << QVector<double>{1e-3, 0, std::nan(""), 100} << "> 0";
  }
  void rejectsInvalidCurves() {
    QFETCH(QVector<double>, flat);
    QFETCH(QString, expected);
    std::vector<GradingPoint> points;
    for (int i = 0; i + 1 < flat.size(); i += 2) points.push_back({flat[i], flat[i + 1]});
    try {
      GradingCurve c(points, "gsd.points_mm_percent");
      QFAIL("accepted an invalid curve");
    } catch (const InputError& e) {
      const QString message = e.what();
      QVERIFY2(message.contains("gsd.points_mm_percent"), qPrintable(message));
      QVERIFY2(message.contains(expected), qPrintable(message));
    }
  }
};

QTEST_APPLESS_MAIN(TestGradingCurve)
#include "test_grading_curve.moc"
