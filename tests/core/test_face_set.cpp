// The packing front's set of closed faces: a face is found whatever the order of its ids,
// and only the faces added are found, across the table's growth.

#include <QtTest>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <set>

#include "packing/face_set.hpp"

using namespace soilfabric;

class TestFaceSet : public QObject {
  Q_OBJECT

 private slots:
  void faceIsFoundInAnyOrder() {
    FaceSet set;
    QVERIFY(!set.contains({1, 2, 3}));
    set.insert({3, 1, 2});
    for (const FaceSet::Face& f : {FaceSet::Face{1, 2, 3}, FaceSet::Face{2, 3, 1},
                                   FaceSet::Face{3, 2, 1}, FaceSet::Face{1, 3, 2}})
      QVERIFY(set.contains(f));
    QVERIFY(!set.contains({1, 2, 4}));
    set.insert({2, 1, 3});  // the same face again
    QCOMPARE(set.size(), std::size_t{1});
  }

  void wallIdsAreOrdinaryMembers() {
    // Walls are negative ids (-1 - wall index).
    FaceSet set;
    set.insert({-1, 7, -3});
    QVERIFY(set.contains({7, -3, -1}));
    QVERIFY(!set.contains({7, -3, -2}));
  }

  void matchesAnOrderedSetThroughGrowth() {
    FaceSet set;
    std::set<std::array<std::int32_t, 3>> reference;
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::int32_t> id(-6, 3000);
    const auto key = [](std::array<std::int32_t, 3> v) {
      std::sort(v.begin(), v.end());
      return v;
    };
    for (int i = 0; i < 20000; ++i) {
      const FaceSet::Face f = {id(rng), id(rng), id(rng)};
      if (i % 2 == 0) {
        set.insert(f);
        reference.insert(key(f));
      } else {
        QCOMPARE(set.contains(f), reference.count(key(f)) == 1);
      }
    }
    QCOMPARE(set.size(), reference.size());
    for (const auto& f : reference) QVERIFY(set.contains({f[2], f[0], f[1]}));
  }
};

QTEST_GUILESS_MAIN(TestFaceSet)
#include "test_face_set.moc"
