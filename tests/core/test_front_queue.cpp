// The complete fill's front queue: it gives back the entries in the order of an exact
// priority queue, ties in priority broken by the face index, through any mix of pushes
// and pops.

#include <QtTest>

#include <cstdint>
#include <functional>
#include <queue>
#include <random>
#include <utility>
#include <vector>

#include "packing/front_queue.hpp"

using namespace soilfabric;

class TestFrontQueue : public QObject {
  Q_OBJECT

 private slots:
  void startsEmpty() {
    FrontQueue q;
    QVERIFY(q.empty());
    QCOMPARE(q.size(), std::size_t{0});
    q.push({1.0, 7});
    QVERIFY(!q.empty());
    QCOMPARE(q.top().face, 7);
    q.pop();
    QVERIFY(q.empty());
  }

  void equalPrioritiesGoByFaceIndex() {
    FrontQueue q;
    for (std::int32_t face : {5, 2, 9, 0, 3}) q.push({2.5, face});
    q.push({2.0, 11});
    QCOMPARE(q.top().face, 11);
    q.pop();
    for (std::int32_t expected : {0, 2, 3, 5, 9}) {
      QCOMPARE(q.top().face, expected);
      q.pop();
    }
    QVERIFY(q.empty());
  }

  // 200,000 random operations, pushes twice as likely as pops, priorities from a few
  // hundred values (many ties, as the front's bands give): the same entry on top as
  // std::priority_queue's after every operation.
  void matchesStdPriorityQueue() {
    std::mt19937_64 rng(42);
    FrontQueue q;
    std::priority_queue<std::pair<double, std::int32_t>,
                        std::vector<std::pair<double, std::int32_t>>, std::greater<>>
        reference;
    std::int32_t next_face = 0;
    std::size_t largest = 0;
    for (int op = 0; op < 200000; ++op) {
      if (reference.empty() || rng() % 3 != 0) {
        const double priority = static_cast<double>(rng() % 300) + 0.25 * (rng() % 4);
        q.push({priority, next_face});
        reference.push({priority, next_face});
        ++next_face;
      } else {
        q.pop();
        reference.pop();
      }
      QCOMPARE(q.size(), reference.size());
      largest = std::max(largest, q.size());
      if (!reference.empty()) {
        QCOMPARE(q.top().priority, reference.top().first);
        QCOMPARE(q.top().face, reference.top().second);
      }
    }
    QVERIFY(largest > 50000);  // deep enough for several levels of four
    while (!reference.empty()) {
      QCOMPARE(q.top().face, reference.top().second);
      q.pop();
      reference.pop();
    }
    QVERIFY(q.empty());
  }
};

QTEST_APPLESS_MAIN(TestFrontQueue)
#include "test_front_queue.moc"
