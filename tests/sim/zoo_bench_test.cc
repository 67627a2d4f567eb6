// The zoo bench's summary and table: the goals' figures from the rows (median and worst motion ÷
// tour over the scenes that have a tour, contacts, convergence), the reasons printed with counts.
#include "sim/zoo_bench.h"

#include <gtest/gtest.h>

#include "planner/common/error.h"

namespace manitour::sim {
namespace {

ZooRow Row(const std::string& scene, int tasks, int reached, double ratio, int contacts,
           int last_new_arcs) {
  ZooRow r;
  r.scene = scene;
  r.tasks = tasks;
  r.reached = reached;
  if (reached < tasks) r.unreached["out of reach from every base candidate"] = tasks - reached;
  r.motion_over_tour = ratio;
  r.contacts = contacts;
  r.replayed = reached > 0;
  r.feedback_last_new_arcs = last_new_arcs;
  r.plan_s = tasks / 10.0;
  return r;
}

TEST(ZooBenchTest, SummaryTakesMedianAndWorstOverScenesWithATour) {
  const std::vector<ZooRow> rows = {Row("a-s1", 30, 30, 1.2, 0, 0), Row("b-s1", 40, 0, 0.0, 0, 0),
                                    Row("c-s1", 50, 45, 1.0, 3, 2), Row("d-s1", 20, 20, 1.5, 1, 0),
                                    Row("e-s1", 25, 25, 1.1, 0, 1)};
  const ZooSummary dut = Summarize(rows);
  EXPECT_EQ(dut.scenes, 5);
  EXPECT_EQ(dut.tasks, 165);
  EXPECT_EQ(dut.reached, 120);
  EXPECT_EQ(dut.unreached, 45);
  EXPECT_EQ(dut.contacts, 4);
  EXPECT_EQ(dut.scenes_with_contacts, 2);
  EXPECT_EQ(dut.converged, 3);
  // Ratios 1.0, 1.1, 1.2, 1.5 (b has no tour): median of an even count is the mean of the middle.
  EXPECT_DOUBLE_EQ(dut.median_motion_over_tour, 1.15);
  EXPECT_DOUBLE_EQ(dut.worst_motion_over_tour, 1.5);
  EXPECT_DOUBLE_EQ(dut.max_plan_s, 5.0);
}

TEST(ZooBenchTest, TableListsEverySceneWithItsReasonCounts) {
  const std::vector<ZooRow> rows = {Row("a-s1", 30, 30, 1.2, 0, 0), Row("b-s2", 40, 12, 1.3, 2, 4)};
  const std::string dut = FormatZooTable(rows);
  EXPECT_NE(dut.find("a-s1"), std::string::npos) << dut;
  EXPECT_NE(dut.find("12/40"), std::string::npos) << dut;
  EXPECT_NE(dut.find("28 out of reach from every base candidate"), std::string::npos) << dut;
  EXPECT_NE(dut.find("no(0,4)"), std::string::npos) << dut;
  const std::string summary = FormatZooSummary(Summarize(rows));
  EXPECT_NE(summary.find("42/70 tasks reached"), std::string::npos) << summary;
  EXPECT_NE(summary.find("contacts 2"), std::string::npos) << summary;
}

TEST(ZooBenchTest, EveryRowIsOneLineHoweverLongItsReasons) {
  std::vector<ZooRow> rows = {Row("a-s1", 30, 20, 1.2, 0, 0), Row("b-s2", 40, 40, 1.3, 0, 0)};
  for (int i = 0; i < 10; ++i) rows[0].unreached[std::string(90, 'x') + std::to_string(i)] = 1;
  const std::string dut = FormatZooTable(rows);
  const size_t b = dut.find("b-s2");
  ASSERT_NE(b, std::string::npos) << dut;
  EXPECT_EQ(dut[b - 1], '\n') << "the row after long reasons starts a line of its own";
  EXPECT_NE(dut.find(std::string(90, 'x') + "9"), std::string::npos) << "no reason cut off";
}

TEST(ZooBenchTest, UnknownFamilyIsAnInputError) {
  ZooBenchOptions options;
  options.families = {"cylinder", "teapot"};
  options.urdf = "robot.urdf";
  EXPECT_THROW(RunZooBench(options), InputError);
  options.families = {"cylinder"};
  options.seeds = 0;
  EXPECT_THROW(RunZooBench(options), InputError);
}

}  // namespace
}  // namespace manitour::sim
