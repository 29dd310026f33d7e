// The time left shown beside progress bars: extrapolated at the rate so far, withdrawn
// once a stalled fraction has outlived its own estimate, and written as a person reads it.
#include <QtTest>

#include "common/eta_estimate.hpp"

using namespace soilfabric;

class TestEtaEstimate : public QObject {
  Q_OBJECT

 private slots:
  void extrapolatesAtTheRateSoFar() {
    EtaEstimate eta;
    QCOMPARE(eta.update(0.25, 10.0).value(), 30.0);
    QCOMPARE(eta.update(0.5, 20.0).value(), 20.0);
    QCOMPARE(eta.update(1.0, 40.0).value(), 0.0);
  }

  void underOnePercentIsUnknown() {
    EtaEstimate eta;
    QVERIFY(!eta.update(0.0, 1.0).has_value());
    QVERIFY(!eta.update(0.005, 2.0).has_value());
    QVERIFY(eta.update(0.02, 2.0).has_value());
  }

  void aStalledFractionCountsDownThenIsUnknown() {
    EtaEstimate eta;
    QCOMPARE(eta.update(0.99, 99.0).value(), 1.0);
    QCOMPARE(eta.update(0.99, 99.5).value(), 0.5);
    // The estimate has passed with no progress: it was wrong, so none is shown.
    QVERIFY(!eta.update(0.99, 101.0).has_value());
    QVERIFY(!eta.update(0.99, 500.0).has_value());
    // Progress again gives an estimate again.
    QVERIFY(eta.update(0.995, 600.0).has_value());
  }

  void aFallingFractionBeginsANewPhase() {
    // The packing: placement to 100 %, then the densification from 0 %.
    EtaEstimate eta;
    QCOMPARE(eta.update(0.5, 10.0).value(), 10.0);
    QCOMPARE(eta.update(1.0, 20.0).value(), 0.0);
    QVERIFY(!eta.update(0.0, 21.0).has_value());
    QCOMPARE(eta.update(0.2, 31.0).value(), 40.0);  // 10 s for 20 % of the new phase
    QCOMPARE(eta.update(0.5, 46.0).value(), 25.0);
  }

  void durationsReadAsTimesLeft() {
    QCOMPARE(formatDuration(0.0), std::string("0 s"));
    QCOMPARE(formatDuration(45.4), std::string("45 s"));
    QCOMPARE(formatDuration(99.0), std::string("99 s"));
    QCOMPARE(formatDuration(613.0), std::string("10 min"));
    QCOMPARE(formatDuration(2400.0), std::string("40 min"));
    QCOMPARE(formatDuration(9000.0), std::string("2.5 h"));
    QCOMPARE(formatDuration(-3.0), std::string("0 s"));
  }
};

QTEST_APPLESS_MAIN(TestEtaEstimate)
#include "test_eta_estimate.moc"
