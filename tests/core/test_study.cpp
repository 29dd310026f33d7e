// The study's plan and summaries: the cases it runs, the spread over seeds, the
// per-interval contributions, and the tables.
#include <QtTest>

#include <cmath>

#include "common/error.hpp"
#include "study/study.hpp"

using namespace soilfabric;
using namespace soilfabric::study;

namespace {

// A run of `c` with the PF taking `pf_mass` kg of each interval's `mass` kg.
StudyRun fakeRun(const StudyCase& c, double pf_number, const std::vector<double>& mass,
                 const std::vector<double>& pf_mass) {
  StudyRun r;
  r.study_case = c;
  r.pf_fraction_number = pf_number;
  r.compaction_end = "settled";
  r.asked = r.particles = 100;
  for (std::size_t i = 0; i < mass.size(); ++i) {
    analysis::IntervalFabric f;
    f.interval.index = static_cast<int>(i);
    f.interval.d = 1e-3 * (mass.size() - i);
    f.mass = mass[i];
    f.pf_mass = pf_mass[i];
    r.intervals.push_back(f);
  }
  return r;
}

}  // namespace

class TestStudy : public QObject {
  Q_OBJECT
 private slots:
  void planCoversEveryCombination() {
    StudyPlan plan;
    plan.presets = {"ng-cu2.0", "wg-cu3.5"};
    plan.last_seed = 2;
    plan.scale = 0.5;
    const auto cases = planStudy(plan);
    QCOMPARE(cases.size(), std::size_t(2 * 2 * 2 * 2));
    QCOMPARE(QString::fromStdString(cases.front().runName()),
             QString("ng-cu2.0_layer-wise_original_seed-1"));
    QCOMPARE(QString::fromStdString(cases.back().runName()),
             QString("wg-cu3.5_discrete_complete_seed-2"));
    QCOMPARE(cases.front().scene.specimen.container.extent().x(), 0.01);  // 20 mm x 0.5
    QVERIFY(std::abs(cases.front().cu - 2.0) < 0.05);
    QCOMPARE(QString::fromStdString(cases.back().grading), QString("WG"));
  }

  void aSeedRangeTakesOnlyItsSeeds() {
    StudyPlan plan;
    plan.presets = {"ng-cu2.0"};
    plan.arrangements = {Arrangement::Discrete};
    plan.fills = {PackingFill::Original};
    plan.first_seed = 2;
    plan.last_seed = 3;
    const auto cases = planStudy(plan);
    QCOMPARE(cases.size(), std::size_t(2));
    QCOMPARE(QString::fromStdString(cases.front().runName()),
             QString("ng-cu2.0_discrete_original_seed-2"));
    QCOMPARE(cases.back().scene.specimen.seed, std::uint64_t(3));
  }

  void badPlansAreRefused() {
    StudyPlan plan;
    plan.presets = {"ng-cu9"};
    QVERIFY_THROWS_EXCEPTION(InputError, planStudy(plan));
    plan.presets = {"ng-cu2.0"};
    plan.scale = 0;
    QVERIFY_THROWS_EXCEPTION(InputError, planStudy(plan));
    plan.scale = 1;
    for (const auto& [first, last] : {std::pair{0, 2}, std::pair{3, 2}, std::pair{1, 101}}) {
      plan.first_seed = first;
      plan.last_seed = last;
      QVERIFY_THROWS_EXCEPTION(InputError, planStudy(plan));
    }
  }

  void spreadIsMeanAndSampleDeviation() {
    const Spread s = spreadOf({1.0, 2.0, 3.0});
    QCOMPARE(s.mean, 2.0);
    QCOMPARE(s.sd, 1.0);
    QCOMPARE(s.n, 3);
    QCOMPARE(spreadOf({5.0}).sd, 0.0);
  }

  void summaryGroupsSeedsAndSharesAddUp() {
    StudyPlan plan;
    plan.presets = {"ng-cu2.0"};
    plan.last_seed = 2;
    plan.arrangements = {Arrangement::Discrete};
    plan.fills = {PackingFill::Complete};
    const auto cases = planStudy(plan);
    const std::vector<StudyRun> runs = {fakeRun(cases[0], 0.1, {2, 1, 1}, {2, 0, 0}),
                                        fakeRun(cases[1], 0.3, {2, 1, 1}, {1, 1, 0})};
    const auto summary = summarise(runs);
    QCOMPARE(summary.size(), std::size_t(1));
    const CaseSummary& c = summary.front();
    QCOMPARE(c.pf_number.mean, 0.2);
    QVERIFY(std::abs(c.pf_number.sd - std::sqrt(0.02)) < 1e-12);
    QCOMPARE(c.settled, 2);
    double pf = 0, lp = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      pf += c.pf_mass_share[i];
      lp += c.lp_mass_share[i];
    }
    QVERIFY(std::abs(pf - 1.0) < 1e-12);
    QVERIFY(std::abs(lp - 1.0) < 1e-12);
    QCOMPARE(c.pf_mass_share[0], 0.75);  // (2/2 + 1/2) / 2
    const std::string md = summaryMarkdown(summary);
    QVERIFY(QString::fromStdString(md).contains("20.0 ± 14.1"));
    QCOMPARE(QString::fromStdString(runsCsv(runs)).count('\n'), 3);
  }
};

QTEST_APPLESS_MAIN(TestStudy)
#include "test_study.moc"
