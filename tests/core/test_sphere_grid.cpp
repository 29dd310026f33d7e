// The multi-level sphere grid: a query sees every sphere it must, once, whatever the size
// ratio, the cell cap or where the spheres lie.
#include <QtTest>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "packing/sphere_grid.hpp"

using namespace soilfabric;

namespace {
struct Ball {
  Vec3 centre;
  double radius;
};

// Spheres of radii 0.01-0.2 m (1:20) with centres in [-1.2, 1.2]^3: some outside the grid.
std::vector<Ball> scattered(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-1.2, 1.2), size(0.0, 1.0);
  std::vector<Ball> balls;
  for (int i = 0; i < count; ++i)
    balls.push_back({Vec3(pos(rng), pos(rng), pos(rng)), 0.01 * std::pow(20.0, size(rng))});
  return balls;
}

// Every query's visits against the spheres that really overlap it.
void checkQueries(const SphereGrid& grid, const std::vector<Ball>& balls, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-1.3, 1.3), size(0.0, 0.3);
  for (int q = 0; q < 300; ++q) {
    const Vec3 p(pos(rng), pos(rng), pos(rng));
    const double r = size(rng);
    std::multiset<std::int32_t> seen;
    int wrong_data = 0;
    grid.forEachNear(p, r, [&](std::int32_t id, const Vec3& c, double rc) {
      const Ball& b = balls[static_cast<std::size_t>(id)];
      if (!(c == b.centre) || rc != b.radius) ++wrong_data;
      seen.insert(id);
      return true;
    });
    QCOMPARE(wrong_data, 0);  // a visit reports its own sphere's centre and radius
    for (std::size_t i = 0; i < balls.size(); ++i) {
      const auto id = static_cast<std::int32_t>(i);
      const bool overlapping = (balls[i].centre - p).norm() < balls[i].radius + r;
      if (overlapping && seen.count(id) != 1)
        QFAIL(qPrintable(QString("query %1 sees overlapping sphere %2 %3 times")
                             .arg(q)
                             .arg(id)
                             .arg(seen.count(id))));
      if (seen.count(id) > 1) QFAIL("a sphere is visited twice");
    }
    // The pair search's variant: the same visits, less those with ids not above `above`.
    const auto above = static_cast<std::int32_t>(rng() % balls.size());
    std::multiset<std::int32_t> seen_above;
    grid.forEachNearAbove(p, r, above, [&](std::int32_t id, const Vec3&, double) {
      seen_above.insert(id);
      return true;
    });
    std::multiset<std::int32_t> expected;
    for (std::int32_t id : seen) {
      if (id > above) expected.insert(id);
    }
    QVERIFY(seen_above == expected);
  }
}
}  // namespace

class TestSphereGrid : public QObject {
  Q_OBJECT
 private slots:
  void everyOverlappingSphereIsVisitedOnce() {
    const std::vector<Ball> balls = scattered(3000, 1);
    SphereGrid grid(Vec3::Constant(-1.0), Vec3::Constant(1.0), 0.01, 0.2);
    QVERIFY(grid.levelCount() >= 5);  // 1:20 spans five factor-2 levels
    for (std::size_t i = 0; i < balls.size(); ++i)
      grid.insert(static_cast<std::int32_t>(i), balls[i].centre, balls[i].radius);
    checkQueries(grid, balls, 2);
  }

  void aPairSearchMeetsEveryPairWithinReachOnce() {
    // Each stored sphere's partners, 1:20 in size: every pair closer than `extra` between
    // surfaces is met exactly once, from one of its two spheres; ids in any order too.
    for (const bool ascending : {true, false}) {
      const std::vector<Ball> balls = scattered(1500, ascending ? 11 : 12);
      SphereGrid grid(Vec3::Constant(-1.0), Vec3::Constant(1.0), 0.01, 0.2, 2000.0);
      for (std::size_t k = 0; k < balls.size(); ++k) {
        const std::size_t i = ascending ? k : balls.size() - 1 - k;
        grid.insert(static_cast<std::int32_t>(i), balls[i].centre, balls[i].radius);
      }
      const double extra = 0.03;
      std::multiset<std::pair<std::int32_t, std::int32_t>> met;
      for (std::size_t i = 0; i < balls.size(); ++i) {
        const auto id = static_cast<std::int32_t>(i);
        grid.forEachPartner(id, extra, [&](std::int32_t j, const Vec3& c, double) {
          QVERIFY(c == balls[static_cast<std::size_t>(j)].centre);
          QVERIFY(j != id);
          met.insert({std::min(id, j), std::max(id, j)});
        });
      }
      int within = 0;
      for (std::size_t i = 0; i < balls.size(); ++i) {
        for (std::size_t j = i + 1; j < balls.size(); ++j) {
          const double gap =
              (balls[i].centre - balls[j].centre).norm() - balls[i].radius - balls[j].radius;
          const auto count =
              met.count({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)});
          if (gap < extra) ++within;
          if (count > 1 || (gap < extra && count != 1)) {
            QFAIL(qPrintable(
                QString("pair %1-%2 (gap %3) met %4 times").arg(i).arg(j).arg(gap).arg(count)));
          }
        }
      }
      QVERIFY(within > 500);  // the case has pairs to find
    }
  }

  void aCappedGridStillSeesEverySphere() {
    // Few cells per level: the cells grow, the queries get slower, never wrong.
    const std::vector<Ball> balls = scattered(2000, 3);
    SphereGrid grid(Vec3::Constant(-1.0), Vec3::Constant(1.0), 0.01, 0.2, 64.0);
    for (std::size_t i = 0; i < balls.size(); ++i)
      grid.insert(static_cast<std::int32_t>(i), balls[i].centre, balls[i].radius);
    checkQueries(grid, balls, 4);
  }

  void idsMayArriveInAnyOrder() {
    const std::vector<Ball> balls = scattered(1000, 5);
    SphereGrid grid(Vec3::Constant(-1.0), Vec3::Constant(1.0), 0.01, 0.2);
    for (std::size_t i = balls.size(); i-- > 0;)
      grid.insert(static_cast<std::int32_t>(i), balls[i].centre, balls[i].radius);
    checkQueries(grid, balls, 6);
  }

  // Queries that stop at their first overlap, among many fines and a few coarse grains:
  // the fine queries learn to visit the finest level first, and every query still sees
  // what it must.
  void aLearnedLevelOrderStillSeesEverySphere() {
    std::vector<Ball> balls = scattered(40, 9);
    std::mt19937_64 rng(10);
    std::uniform_real_distribution<double> pos(-1.0, 1.0);
    for (int i = 0; i < 100000; ++i) balls.push_back({Vec3(pos(rng), pos(rng), pos(rng)), 0.011});
    SphereGrid grid(Vec3::Constant(-1.0), Vec3::Constant(1.0), 0.01, 0.2);
    for (std::size_t i = 0; i < balls.size(); ++i)
      grid.insert(static_cast<std::int32_t>(i), balls[i].centre, balls[i].radius);
    const int finest = static_cast<int>(grid.levelCount()) - 1;
    QCOMPARE(grid.levelOrderFor(0.011).front(), 0);  // before learning: coarsest first
    grid.learnLevelOrder();
    for (int q = 0; q < 50000; ++q) {
      const Vec3 p(pos(rng), pos(rng), pos(rng));
      grid.forEachNear(p, 0.011, [&](std::int32_t, const Vec3& c, double rc) {
        return (c - p).norm() >= rc + 0.011;  // stop at the first overlap
      });
    }
    QCOMPARE(grid.levelOrderFor(0.011).front(), finest);
    std::vector<int> sorted = grid.levelOrderFor(0.011);
    std::sort(sorted.begin(), sorted.end());
    for (int k = 0; k <= finest; ++k) QCOMPARE(sorted[static_cast<std::size_t>(k)], k);
    // The checked queries of up to 0.3 m in the fine level's 0.022 m cells also walk
    // their rows from the centre out, as a learning grid does in wide boxes.
    checkQueries(grid, balls, 11);
  }

  void aQueryStopsWhenItsVisitSaysSo() {
    const std::vector<Ball> balls = scattered(500, 7);
    SphereGrid grid(Vec3::Constant(-1.0), Vec3::Constant(1.0), 0.01, 0.2);
    for (std::size_t i = 0; i < balls.size(); ++i)
      grid.insert(static_cast<std::int32_t>(i), balls[i].centre, balls[i].radius);
    int visits = 0;
    const bool finished = grid.forEachNear(
        Vec3::Zero(), 2.0, [&](std::int32_t, const Vec3&, double) { return ++visits < 3; });
    QVERIFY(!finished);
    QCOMPARE(visits, 3);
    QVERIFY(grid.forEachNear(Vec3::Zero(), 2.0,
                             [](std::int32_t, const Vec3&, double) { return true; }));
  }
};

QTEST_APPLESS_MAIN(TestSphereGrid)
#include "test_sphere_grid.moc"
