// Sequential packing: no overlaps, inside the container, each sphere on three supports,
// deterministic, complete for NG and WG, layer-wise and discrete measurably different.
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <vector>

#include "common/error.hpp"
#include "gsd/gsd_report.hpp"
#include "packing/packing_measures.hpp"
#include "packing/packing_report.hpp"
#include "packing/sequential_packing.hpp"
#include "scene/scene_reader.hpp"

using namespace soilfabric;

namespace {

struct Case {
  GsdReport gsd;
  Container container;
};

// A study preset in a smaller box (a few thousand particles, fast to check by brute force).
Case preset(const char* file, double edge) {
  Scene scene = loadScene(std::string(SOILFABRIC_SOURCE_DIR) + "/resources/scenes/" + file);
  scene.specimen.container = Container::box(Vec3(edge, edge, edge));
  return {makeGsdReport(scene.gsd, scene.specimen), scene.specimen.container};
}

// The placement rules are checked on the column as grown (densify off); the densified
// specimen has its own test.
PackingResult pack(const Case& c, Arrangement a, PackingFill f, std::uint64_t seed = 1,
                   bool densify = false) {
  PackingOptions o;
  o.arrangement = a;
  o.fill = f;
  o.seed = seed;
  o.densify = densify;
  return packSpecimen(c.gsd.list, c.container, 2650.0, o);
}

// Brute force over all pairs: the largest overlap relative to the smaller radius.
double worstOverlap(const ParticleSet& ps) {
  double worst = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      const double gap = (ps.position[i] - ps.position[j]).norm() - ps.radius[i] - ps.radius[j];
      worst = std::max(worst, -gap / std::min(ps.radius[i], ps.radius[j]));
    }
  }
  return worst;
}

// Supports of particle i at placement: earlier spheres it touches plus container walls.
int supportsWhenPlaced(const ParticleSet& ps, std::size_t i, const Container& c) {
  int supports = 0;
  const double tolerance = 1e-9;
  for (std::size_t j = 0; j < i; ++j) {
    const double gap = (ps.position[i] - ps.position[j]).norm() - ps.radius[i] - ps.radius[j];
    if (std::abs(gap) <= tolerance * (ps.radius[i] + ps.radius[j])) ++supports;
  }
  const Vec3 half = 0.5 * c.extent();
  for (int axis = 0; axis < 2; ++axis) {  // the side walls (complete mode grows between them)
    for (double side : {-1.0, 1.0}) {
      if (std::abs(half[axis] - side * ps.position[i][axis] - ps.radius[i]) <=
          tolerance * ps.radius[i])
        ++supports;
    }
  }
  return supports;
}

}  // namespace

class TestSequentialPacking : public QObject {
  Q_OBJECT
 private slots:
  void geometricRules_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("edge");
    QTest::addColumn<int>("arrangement");
    QTest::addColumn<int>("fill");
    for (const auto& [file, edge] :
         {std::pair{"ng-cu2.0.json", 0.009}, std::pair{"wg-cu3.5.json", 0.0075}}) {
      for (int a : {0, 1}) {
        for (int f : {0, 1}) {
          QTest::newRow(qPrintable(
              QString("%1 %2 %3").arg(file).arg(a ? "DA" : "LA").arg(f ? "original" : "complete")))
              << QString(file) << edge << a << f;
        }
      }
    }
  }
  void geometricRules() {
    QFETCH(QString, file);
    QFETCH(double, edge);
    QFETCH(int, arrangement);
    QFETCH(int, fill);
    const Case c = preset(file.toUtf8().constData(), edge);
    const auto a = arrangement ? Arrangement::Discrete : Arrangement::LayerWise;
    const auto f = fill ? PackingFill::Original : PackingFill::Complete;
    const PackingResult r = pack(c, a, f);
    const ParticleSet& ps = r.particles;
    QVERIFY(ps.size() > 100);
    QVERIFY(ps.consistent());
    // No two spheres overlap beyond the tolerance.
    QVERIFY2(worstOverlap(ps) < 1e-8, qPrintable(QString::number(worstOverlap(ps))));
    // Every sphere inside the container it occupies.
    const Container occupied = specimenContainer(r, c.container);
    for (std::size_t i = 0; i < ps.size(); ++i)
      QVERIFY(occupied.containsSphere(ps.position[i], ps.radius[i], 1e-9 * ps.radius[i]));
    // Every sphere after the first four touched three earlier spheres (or walls) when
    // placed. A stretched column has moved them apart, and a discrete plug in a face's
    // gap touches none by design: those are the only exceptions.
    if (r.column.stretch == 1.0) {
      std::int64_t without_support = 0;
      for (std::size_t i = 4; i < ps.size(); ++i)
        without_support += supportsWhenPlaced(ps, i, c.container) < 3;
      QVERIFY2(without_support <= r.placed_in_constriction,
               qPrintable(QString::number(without_support)));
    }
    // Placement order is coarse to fine within the rules: ids are stable, intervals valid.
    for (std::size_t i = 0; i < ps.size(); ++i) QVERIFY(ps.interval[i] >= 0 && ps.interval[i] < 20);
    // Asked versus placed adds up.
    std::int64_t placed = 0;
    for (const IntervalPlacement& p : r.intervals) {
      QVERIFY(p.placed <= p.asked);
      placed += p.placed;
    }
    QCOMPARE(placed, static_cast<std::int64_t>(ps.size()));
    QCOMPARE(r.unplaced_reasons.empty(), placed == c.gsd.list.total_count);
  }

  void completeModePlacesTheWholeList_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("NG Cu 2.0") << "ng-cu2.0.json";
    QTest::newRow("NG Cu 2.5") << "ng-cu2.5.json";
    QTest::newRow("WG Cu 3.0") << "wg-cu3.0.json";
    QTest::newRow("WG Cu 3.5") << "wg-cu3.5.json";
  }
  void completeModePlacesTheWholeList() {
    QFETCH(QString, file);
    const Case c = preset(file.toUtf8().constData(), 0.012);
    for (Arrangement a : {Arrangement::LayerWise, Arrangement::Discrete}) {
      const PackingResult r = pack(c, a, PackingFill::Complete);
      QCOMPARE(static_cast<std::int64_t>(r.particles.size()), c.gsd.list.total_count);
      QVERIFY(r.unplaced_reasons.empty());
    }
  }

  void discreteFallbackPlacesFinerSizesOnTheFace() {
    // A face that the offered size cannot take tries the finer ones, on the face's side
    // away from its apex: in the published discrete rules that places most of the fines.
    const Case c = preset("ng-cu2.0.json", 0.009);
    for (PackingFill f : {PackingFill::Original, PackingFill::Complete}) {
      const PackingResult r = pack(c, Arrangement::Discrete, f);
      // Measured: 1068 of 1352 (original) and 775 of 1831 (complete); on the apex's side,
      // 0 of 258 and 199 of 1831.
      QVERIFY2(
          4 * r.placed_by_finer_fallback >= static_cast<std::int64_t>(r.particles.size()),
          qPrintable(QString("%1 of %2").arg(r.placed_by_finer_fallback).arg(r.particles.size())));
    }
  }

  void sameSeedSameBytesOtherSeedOtherPacking() {
    const Case c = preset("ng-cu2.0.json", 0.008);
    for (PackingFill f : {PackingFill::Complete, PackingFill::Original}) {
      const PackingResult a = pack(c, Arrangement::Discrete, f, 5);
      const PackingResult b = pack(c, Arrangement::Discrete, f, 5);
      const PackingResult other = pack(c, Arrangement::Discrete, f, 6);
      QVERIFY(a.particles == b.particles);
      QVERIFY(!(a.particles == other.particles));
    }
  }

  void layerWiseAndDiscreteDifferInArrangement() {
    // Boxes at least three coarsest grains wide: in fewer, neither layers nor a mix form.
    for (const auto& [file, edge] :
         {std::pair{"ng-cu2.0.json", 0.012}, std::pair{"wg-cu3.5.json", 0.014}}) {
      const Case c = preset(file, edge);
      PackingOptions la, da;
      la.arrangement = Arrangement::LayerWise;
      da.arrangement = Arrangement::Discrete;
      const PackingReport rl = makePackingReport(
          pack(c, Arrangement::LayerWise, PackingFill::Complete), c.container, 0.35, la);
      const PackingReport rd = makePackingReport(
          pack(c, Arrangement::Discrete, PackingFill::Complete), c.container, 0.35, da);
      // Layer-wise: neighbours of similar size, size falling with distance from the centre.
      QVERIFY2(rl.measures.mean_abs_log_size_ratio < 0.8 * rd.measures.mean_abs_log_size_ratio,
               qPrintable(QString("%1: %2 vs %3")
                              .arg(file)
                              .arg(rl.measures.mean_abs_log_size_ratio)
                              .arg(rd.measures.mean_abs_log_size_ratio)));
      QVERIFY2(rl.measures.size_distance_correlation < rd.measures.size_distance_correlation - 0.1,
               qPrintable(QString("%1: %2 vs %3")
                              .arg(file)
                              .arg(rl.measures.size_distance_correlation)
                              .arg(rd.measures.size_distance_correlation)));
    }
  }

  void discreteCompleteSpreadsTheCoarseGrains() {
    // Complete discrete packing offers no interval ahead of the growth, so every size is
    // spread from the centre to the walls: no size-distance correlation. (Largest first
    // put the coarse grains round the seed: -0.35 here for NG. The evenness of core and
    // shell is measured on the densified presets, docs/packing.md: these boxes are too
    // small for it.)
    for (const auto& [file, edge] :
         {std::pair{"ng-cu2.0.json", 0.012}, std::pair{"wg-cu3.5.json", 0.014}}) {
      const Case c = preset(file, edge);
      PackingOptions o;
      o.arrangement = Arrangement::Discrete;
      const PackingResult r = pack(c, Arrangement::Discrete, PackingFill::Complete);
      const PackingMeasures m = makePackingReport(r, c.container, 0.35, o).measures;
      QVERIFY2(std::abs(m.size_distance_correlation) < 0.1,
               qPrintable(QString("%1: %2").arg(file).arg(m.size_distance_correlation)));
    }
  }

  void completeModeGrowsOutwardsNeighbourAfterNeighbour() {
    // The front is taken by distance from the centre in thin bands, and along a curve
    // through the container within a band (docs/packing.md): the specimen still grows
    // outwards, and each grain is placed next to the one before (by exact distance, the
    // next grain could be anywhere on the front: 5-7 coarse diameters away in a 20 mm box).
    const Case c = preset("ng-cu2.0.json", 0.016);
    for (Arrangement a : {Arrangement::LayerWise, Arrangement::Discrete}) {
      const ParticleSet ps = pack(c, a, PackingFill::Complete).particles;
      const double d_max = 2.0 * *std::max_element(ps.radius.begin(), ps.radius.end());
      std::vector<double> steps;
      double si = 0, su = 0, sii = 0, suu = 0, siu = 0;
      const auto n = static_cast<double>(ps.size());
      for (std::size_t i = 0; i < ps.size(); ++i) {
        if (i > 0) steps.push_back((ps.position[i] - ps.position[i - 1]).norm() / d_max);
        const double u = normalisedDistance(c.container, ps.position[i]);
        const auto x = static_cast<double>(i);
        si += x, su += u, sii += x * x, suu += u * u, siu += x * u;
      }
      const double correlation =
          (siu - si * su / n) / std::sqrt((sii - si * si / n) * (suu - su * su / n));
      std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
      const double median_step = steps[steps.size() / 2];
      const QString what = QString("%1: corr(placement order, distance) %2, median step %3 d_max")
                               .arg(a == Arrangement::LayerWise ? "layer-wise" : "discrete")
                               .arg(correlation)
                               .arg(median_step);
      QVERIFY2(correlation > 0.8, qPrintable(what));
      QVERIFY2(median_step < 2.0, qPrintable(what));
    }
  }

  void densifiedColumnIsDenserAndKeepsItsArrangement_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("edge");
    QTest::newRow("NG Cu 2.0") << "ng-cu2.0.json" << 0.007;
    QTest::newRow("WG Cu 3.5") << "wg-cu3.5.json" << 0.006;
  }
  void densifiedColumnIsDenserAndKeepsItsArrangement() {
    QFETCH(QString, file);
    QFETCH(double, edge);
    const Case c = preset(file.toUtf8().constData(), edge);
    double correlation[2] = {0, 0};
    for (Arrangement a : {Arrangement::LayerWise, Arrangement::Discrete}) {
      const PackingResult grown = pack(c, a, PackingFill::Complete, 1, false);
      const PackingResult dense = pack(c, a, PackingFill::Complete, 1, true);
      PackingOptions o;
      o.arrangement = a;
      const PackingReport before = makePackingReport(grown, c.container, 0.35, o);
      const PackingReport after = makePackingReport(dense, c.container, 0.35, o);
      QCOMPARE(dense.particles.size(), grown.particles.size());
      // Only a column that grew taller than the container is densified.
      QCOMPARE(dense.densification.applied, grown.column.taller_than_container);
      // As grown, the warning names the setting, not a limit of the arrangement; densified,
      // only a jam earns the limit.
      const auto warned = [](const PackingReport& report, const char* words) {
        return std::any_of(
            report.warnings.begin(), report.warnings.end(),
            [&](const std::string& w) { return w.find(words) != std::string::npos; });
      };
      QCOMPARE(warned(before, "specimen.densify is false"), grown.column.taller_than_container);
      QVERIFY(!warned(before, "cannot reach"));
      QCOMPARE(warned(after, "jammed first"), dense.densification.jammed);
      if (!dense.densification.applied) {
        QVERIFY(dense.particles == grown.particles);
        continue;
      }
      const ColumnDensification& d = dense.densification;
      QVERIFY(d.height_after < d.height_before);
      QVERIFY(d.height_after >= c.container.extent().z() * (1 - 1e-9));
      QVERIFY2(after.measures.porosity < before.measures.porosity - 0.01,
               qPrintable(QString("%1 -> %2, jammed %3, %4 -> %5 m")
                              .arg(before.measures.porosity)
                              .arg(after.measures.porosity)
                              .arg(d.jammed)
                              .arg(d.height_before)
                              .arg(d.height_after)));
      // Not jammed: the container height and so the target porosity are reached.
      if (!d.jammed) QVERIFY(std::abs(after.measures.porosity - 0.35) <= 0.01);
      // Jammed: in static equilibrium under the piston before the release (target 0.01;
      // > 0: the ratio was measured, not left at its default).
      if (d.jammed)
        QVERIFY2(d.unbalanced_force > 0.0 && d.unbalanced_force < 0.01,
                 qPrintable(QString::number(d.unbalanced_force)));
      // Released until the springs hold at most a millionth of their pressed energy: the
      // grains are handed over touching, not pressed (> 0: measured, not a default).
      QVERIFY2(d.released_energy > 0.0 && d.released_energy <= 1e-6,
               qPrintable(QString::number(d.released_energy)));
      // Grains end touching or nearly so, well inside the allowed overlap.
      QVERIFY2(worstOverlap(dense.particles) < 1e-3,
               qPrintable(QString::number(worstOverlap(dense.particles))));
      const Container occupied = specimenContainer(dense, c.container);
      for (std::size_t i = 0; i < dense.particles.size(); ++i) {
        QVERIFY(occupied.containsSphere(dense.particles.position[i], dense.particles.radius[i],
                                        1e-9 * dense.particles.radius[i]));
      }
      // Grains move only locally: the size-distance correlation barely changes.
      QVERIFY2(std::abs(after.measures.size_distance_correlation -
                        before.measures.size_distance_correlation) < 0.1,
               qPrintable(QString("%1 -> %2")
                              .arg(before.measures.size_distance_correlation)
                              .arg(after.measures.size_distance_correlation)));
      correlation[a == Arrangement::Discrete] = after.measures.size_distance_correlation;
      // Deterministic.
      if (a == Arrangement::LayerWise)
        QVERIFY(pack(c, a, PackingFill::Complete, 1, true).particles == dense.particles);
    }
    if (correlation[0] != 0 && correlation[1] != 0) QVERIFY(correlation[0] < correlation[1] - 0.1);
  }

  void cancelStopsTheDensification() {
    const Case c = preset("ng-cu2.0.json", 0.008);
    PackingOptions o;
    std::atomic<bool> cancel{false};
    o.cancel = &cancel;
    bool densifying = false;
    o.densifying = [&](double) {
      densifying = true;
      cancel = true;
    };
    const PackingResult r = packSpecimen(c.gsd.list, c.container, 2650, o);
    QVERIFY(densifying);
    QVERIFY(r.cancelled && r.densification.cancelled);
  }

  void progressIsReportedAndCancelStops() {
    const Case c = preset("wg-cu3.5.json", 0.01);
    PackingOptions o;
    std::vector<double> fractions;
    o.progress = [&](double f, std::int64_t) { fractions.push_back(f); };
    const PackingResult full = packSpecimen(c.gsd.list, c.container, 2650, o);
    QVERIFY(fractions.size() > 3);
    QVERIFY(std::is_sorted(fractions.begin(), fractions.end()));
    QCOMPARE(fractions.back(), 1.0);
    std::atomic<bool> cancel{false};
    o.cancel = &cancel;
    o.progress = [&](double f, std::int64_t) {
      if (f > 0.2) cancel = true;
    };
    const PackingResult stopped = packSpecimen(c.gsd.list, c.container, 2650, o);
    QVERIFY(stopped.cancelled);
    QVERIFY(stopped.particles.size() < full.particles.size() / 2);
    QVERIFY(!stopped.unplaced_reasons.empty());
  }

  void unusualSpecimensPackCleanly_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<double>("porosity");
    QTest::newRow("cylinder") << "cylinder" << 0.35;
    QTest::newRow("flat box") << "flat" << 0.35;
    QTest::newRow("a few particles") << "few" << 0.995;
    QTest::newRow("one size only") << "uniform" << 0.35;
  }
  void unusualSpecimensPackCleanly() {
    QFETCH(QString, name);
    QFETCH(double, porosity);
    const GradingCurve curve =
        name == "uniform" ? GradingCurve({{0.99e-3, 0}, {1e-3, 100}})
                          : GradingCurve({{0.6e-3, 0}, {1e-3, 30}, {2e-3, 80}, {3e-3, 100}});
    const Container container = name == "cylinder" ? Container::cylinder(0.012, 0.012)
                                : name == "flat"   ? Container::box(Vec3(0.02, 0.02, 0.006))
                                                   : Container::box(Vec3(0.01, 0.01, 0.01));
    const ParticleList list =
        buildParticleList(splitEqualMass(curve, 5), container, {porosity, 2650});
    for (PackingFill f : {PackingFill::Complete, PackingFill::Original}) {
      for (Arrangement a : {Arrangement::LayerWise, Arrangement::Discrete}) {
        const PackingResult r = pack({makeGsdReport(curve, list), container}, a, f);
        QVERIFY(!r.particles.empty());
        QVERIFY(worstOverlap(r.particles) < 1e-8);
        const Container occupied = specimenContainer(r, container);
        QCOMPARE(occupied.shape(), container.shape());
        for (std::size_t i = 0; i < r.particles.size(); ++i) {
          QVERIFY(occupied.containsSphere(r.particles.position[i], r.particles.radius[i],
                                          1e-9 * r.particles.radius[i]));
        }
        if (f == PackingFill::Complete)
          QCOMPARE(static_cast<std::int64_t>(r.particles.size()), list.total_count);
      }
    }
  }

  void regionsTheWallLayerCoversHaveNoPorosity() {
    // One 3 mm grain at the centre. The wall layer is one largest diameter thick, so a
    // 10 mm box has no shell (u > 0.5 lies within 3 mm of a wall) and a 20 mm box has one,
    // empty of grains: porosity 1, which is not the same as none.
    ParticleSet one;
    one.add(Vec3::Zero(), 1.5e-3, 2650.0, 0);
    const PackingMeasures small = measurePacking(one, Container::box(Vec3::Constant(0.01)), 10, 40);
    QVERIFY(!small.shell_porosity.has_value());
    QVERIFY(small.core_porosity.has_value() && *small.core_porosity < 1.0);
    QCOMPARE(small.wall_layer_porosity.value_or(-1.0), 1.0);
    const PackingMeasures large = measurePacking(one, Container::box(Vec3::Constant(0.02)), 10, 40);
    QCOMPARE(large.shell_porosity.value_or(-1.0), 1.0);
    QVERIFY(large.core_porosity.has_value() && *large.core_porosity < 1.0);
  }

  void equalGrainsDensifyToRandomClosePacking() {
    // Equal frictionless spheres pack randomly no denser than porosity about 0.36 (random
    // close packing). Grown, a column of one size is far looser; densified, its core must
    // reach that limit (a relaxation stopped short reads more) and cannot pass it without
    // overlaps or order. So the column jams above the container height asked for 0.35.
    const GradingCurve curve({{0.99e-3, 0}, {1.01e-3, 100}});
    const Container box = Container::box(Vec3::Constant(12e-3));
    const ParticleList list = buildParticleList(splitEqualMass(curve, 1), box, {0.35, 2650});
    const Case c{makeGsdReport(curve, list), box};
    PackingOptions o;
    o.arrangement = Arrangement::LayerWise;
    const PackingResult grown = pack(c, o.arrangement, PackingFill::Complete, 1, false);
    const PackingResult dense = pack(c, o.arrangement, PackingFill::Complete, 1, true);
    const PackingReport before = makePackingReport(grown, box, 0.35, o);
    const PackingReport after = makePackingReport(dense, box, 0.35, o);
    QVERIFY(dense.densification.jammed);
    QVERIFY(before.measures.core_porosity && after.measures.core_porosity);
    const double core = *after.measures.core_porosity;
    QVERIFY2(*before.measures.core_porosity > 0.39,
             qPrintable(QString::number(*before.measures.core_porosity)));
    QVERIFY2(core > 0.345 && core < 0.38, qPrintable(QString::number(core)));
    QVERIFY2(after.measures.porosity > 0.36, qPrintable(QString::number(after.measures.porosity)));
  }

  void porosityOfALatticeIsMeasuredWithoutAliasing() {
    // Equal touching grains on a simple cubic lattice of 0.5 mm, its cells aligned with the
    // measure's regions: every region's porosity is 1 - pi/6. The measure's grid (0.25 mm)
    // puts each cell's centre within 0.22 mm of a grain centre, so points at the cells'
    // centres would all fall in the solid and read porosity 0.
    const double spacing = 0.5e-3, r = 0.25e-3;
    const int per_axis = 20;
    ParticleSet lattice;
    for (int k = 0; k < per_axis; ++k)
      for (int j = 0; j < per_axis; ++j)
        for (int i = 0; i < per_axis; ++i)
          lattice.add((Vec3(i, j, k) + Vec3::Constant(0.5 - 0.5 * per_axis)) * spacing, r, 2650.0,
                      0);
    const Container box = Container::box(Vec3::Constant(per_axis * spacing));
    const PackingMeasures m = measurePacking(lattice, box, 5, 2 * per_axis);
    const double exact = 1.0 - std::numbers::pi / 6.0;
    QVERIFY(std::abs(m.porosity - exact) < 1e-12);
    QVERIFY(m.core_porosity && m.shell_porosity && m.wall_layer_porosity);
    for (const double n : {*m.core_porosity, *m.shell_porosity, *m.wall_layer_porosity})
      QVERIFY2(std::abs(n - exact) < 0.02, qPrintable(QString::number(n)));
    QVERIFY(std::abs(m.profile.back().porosity - exact) < 0.02);  // 0.8 < u <= 1
  }

  void seedThatDoesNotFitIsAnInputError() {
    // A tetrahedron of four 3 mm grains is at least 1.7 diameters thick in any direction,
    // so it cannot stand in a 3.5 mm slot, though one grain fits the slot's width.
    const GradingCurve curve({{2.9e-3, 0}, {3.0e-3, 100}});
    const Container box = Container::box(Vec3(3.5e-3, 20e-3, 20e-3));
    const ParticleList list = buildParticleList(splitEqualMass(curve, 2), box, {0.35, 2650});
    QVERIFY(list.total_count >= 4);
    bool threw = false;
    try {
      pack({makeGsdReport(curve, list), box}, Arrangement::LayerWise, PackingFill::Original);
    } catch (const InputError& e) {
      threw = QString(e.what()).contains("specimen.container");
    }
    QVERIFY(threw);
  }

  void seedTurnsUntilItFitsANarrowCylinder() {
    // Four 1.835 mm grains in a 4 mm tube: the tetrahedron's centres lie 1.12 mm from
    // their mean, the tube leaves them 1.08 mm from its axis. Turned at random, the seed
    // sticks out in some orientations and not in others (a face down needs 1.06 mm):
    // every seed must find one that fits (the tube is too narrow for the front to grow
    // far; the report says so).
    const GradingCurve curve({{1.83e-3, 0}, {1.84e-3, 100}});
    const Container tube = Container::cylinder(4e-3, 12e-3);
    const ParticleList list = buildParticleList(splitEqualMass(curve, 1), tube, {0.5, 2650});
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      const PackingResult r = pack({makeGsdReport(curve, list), tube}, Arrangement::LayerWise,
                                   PackingFill::Original, seed);
      QVERIFY(r.particles.size() >= 4);
      QVERIFY(worstOverlap(r.particles) < 1e-8);
      for (std::size_t i = 0; i < r.particles.size(); ++i)
        QVERIFY(tube.containsSphere(r.particles.position[i], r.particles.radius[i], 1e-12));
    }
  }
};

QTEST_APPLESS_MAIN(TestSequentialPacking)
#include "test_sequential_packing.moc"
