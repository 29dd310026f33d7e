// The static split of particles between threads that follows their measured speed.
#include <QtTest>

#include "dem/thread_shares.hpp"

using soilfabric::dem::ThreadShares;

class TestThreadShares : public QObject {
  Q_OBJECT
 private slots:
  void runsCoverEveryItemOnce() {
    ThreadShares shares;
    shares.use(3);
    for (std::size_t n : {0u, 1u, 2u, 10u, 10001u}) {
      QCOMPARE(shares.bound(0, n), std::size_t{0});
      QCOMPARE(shares.bound(3, n), n);
      for (int t = 0; t < 3; ++t) QVERIFY(shares.bound(t, n) <= shares.bound(t + 1, n));
    }
    QCOMPARE(shares.bound(1, 9000), std::size_t{3000});  // equal to start with
  }

  void aSlowerThreadGetsLess() {
    // Thread 1 runs at a third of thread 0's speed: the split that makes them finish
    // together gives thread 0 three quarters of the items.
    ThreadShares shares;
    shares.use(2);
    const std::size_t n = 100000;
    for (int call = 0; call < 16 * 20; ++call) {
      const double items0 = static_cast<double>(shares.bound(1, n));
      shares.record(0, items0 / 3.0);
      shares.record(1, static_cast<double>(n) - items0);
      shares.rebalance();
    }
    QVERIFY2(std::abs(static_cast<double>(shares.bound(1, n)) - 0.75 * n) < 0.01 * n,
             qPrintable(QString::number(shares.bound(1, n))));
    shares.use(2);  // the same team: the split is kept
    QVERIFY(shares.bound(1, n) > 0.7 * n);
    shares.use(4);  // another team size starts even
    QCOMPARE(shares.bound(1, n), n / 4);
  }

  void nothingMovesBeforeAWholeWindow() {
    ThreadShares shares;
    shares.use(2);
    for (int call = 0; call < 15; ++call) {
      shares.record(0, 1.0);
      shares.record(1, 100.0);
      shares.rebalance();
    }
    QCOMPARE(shares.bound(1, 1000), std::size_t{500});
  }
};

QTEST_APPLESS_MAIN(TestThreadShares)
#include "test_thread_shares.moc"
