// A list made in parallel part by part, and the storage kept between list builds.
#include <omp.h>

#include <QtTest>
#include <numeric>
#include <vector>

#include "dem/ordered_parts.hpp"

using soilfabric::dem::OrderedParts;
using soilfabric::dem::resizeStorage;
using soilfabric::dem::trimStorage;

namespace {
// The multiples of 3 and 7 below `items`, made on `threads` threads and joined.
std::vector<int> multiples(OrderedParts<int>& parts, int items, int threads) {
  omp_set_num_threads(threads);
  parts.make(static_cast<std::size_t>(items), threads > 1,
             [](std::size_t first, std::size_t end, std::vector<int>& out) {
               for (std::size_t k = first; k < end; ++k) {
                 if (k % 3 == 0 || k % 7 == 0) out.push_back(static_cast<int>(k));
               }
             });
  std::vector<int> joined;
  parts.joinInto(joined);
  return joined;
}
}  // namespace

class TestOrderedParts : public QObject {
  Q_OBJECT
 private slots:
  void theJoinedListIsTheSameForAnyThreadCount() {
    std::vector<int> expected;
    for (int k = 0; k < 100000; ++k) {
      if (k % 3 == 0 || k % 7 == 0) expected.push_back(k);
    }
    OrderedParts<int> parts;
    for (int threads : {1, 2, 3, 4, 1}) {
      QCOMPARE(multiples(parts, 100000, threads), expected);
      QCOMPARE(parts.size(), expected.size());
      QCOMPARE(parts.parts(), static_cast<std::size_t>(threads));
      // Each part starts in the joined list where its first item's multiples start.
      for (std::size_t p = 0; p < parts.parts(); ++p) {
        const auto at = std::lower_bound(expected.begin(), expected.end(),
                                         static_cast<int>(parts.firstItem(p)));
        QCOMPARE(parts.offset(p), static_cast<std::size_t>(at - expected.begin()));
      }
    }
    QCOMPARE(multiples(parts, 0, 2), std::vector<int>{});
  }

  void partsKeepNoMoreThanHalfAgainTheirSize() {
    OrderedParts<int> parts;
    multiples(parts, 1000000, 2);
    const std::size_t big = parts.capacityBytes();
    QVERIFY(big <= (parts.size() + parts.size() / 2 + 2 * 256) * sizeof(int));
    multiples(parts, 1000, 2);  // the list shrank for good: its storage goes back
    QVERIFY2(parts.capacityBytes() < big / 100, qPrintable(QString::number(parts.capacityBytes())));
  }

  void resizedStorageGrowsByLessThanDoubling() {
    std::vector<double> v;
    resizeStorage(v, 1000);
    QCOMPARE(v.size(), std::size_t{1000});
    const double* storage = v.data();
    resizeStorage(v, 1050);  // within the sixteenth kept in hand: the same storage
    QCOMPARE(v.data(), storage);
    resizeStorage(v, 2000);  // beyond it: grown to 2000 and a sixteenth, not doubled
    QCOMPARE(v.size(), std::size_t{2000});
    QCOMPARE(v.capacity(), std::size_t{2125});
    resizeStorage(v, 100);  // far less needed: given back
    QVERIFY(v.capacity() < 1000);
  }

  void trimmedStorageKeepsItsContents() {
    std::vector<int> v(10000);
    std::iota(v.begin(), v.end(), 0);
    v.resize(500);
    trimStorage(v);
    QVERIFY(v.capacity() < 1000);
    QCOMPARE(v.size(), std::size_t{500});
    for (int k = 0; k < 500; ++k) QCOMPARE(v[static_cast<std::size_t>(k)], k);
  }
};

QTEST_APPLESS_MAIN(TestOrderedParts)
#include "test_ordered_parts.moc"
