// Reasons that diagnose (issue 11): the dominant cause of an unreached task from its IK evidence,
// the standoff probe, the summary lines with their fixes, and the plan.json round trip.
#include "planner/plan/diagnosis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "planner/common/error.h"
#include "planner/plan/plan_io.h"
#include "planner/robot/kinematics.h"

namespace manitour::plan {
namespace {

using ik::IkResult;
using ik::IkStatus;

const robot::RobotModel& Tiago() {
  static const robot::RobotModel model = robot::RobotModel::FromUrdfFile(
      std::string(MANITOUR_SOURCE_DIR) + "/models/tiago/tiago.urdf");
  return model;
}

IkResult Collided(std::vector<std::pair<CollisionPair, int>> rejected) {
  IkResult r;
  r.status = IkStatus::kInCollision;
  r.collision = rejected.back().first;
  r.rejected = std::move(rejected);
  r.q_rejected = Tiago().Neutral();
  return r;
}

IkResult Missed(IkStatus status = IkStatus::kNotConverged, int pinned_joint = -1) {
  IkResult r;
  r.status = status;
  r.pinned_joint = pinned_joint;
  return r;
}

TEST(DiagnosisTest, CollisionsDominateAndTheMostFrequentPairIsNamedRobotLinkFirst) {
  TaskEvidence e;
  e.AddFailure(Missed(), 2.0);
  e.AddFailure(Collided({{{"part", "gripper_left_finger_link"}, 5}, {{"arm_4_link", "part"}, 2}}),
               0.7);
  e.AddFailure(Collided({{{"gripper_left_finger_link", "part"}, 3}}), 0.6);
  const UnreachedTask dut = Diagnose(7, e, Tiago(), 1.2, 0.01);
  EXPECT_EQ(dut.task, 7);
  EXPECT_EQ(dut.cause, UnreachedCause::kPartCollision);
  EXPECT_EQ(dut.link, "gripper_left_finger_link");
  EXPECT_EQ(dut.other, "part");
  EXPECT_EQ(dut.count, 8);
  EXPECT_EQ(dut.total, 10);
  EXPECT_NE(dut.reason.find("8 of 10"), std::string::npos) << dut.reason;
  EXPECT_NE(dut.reason.find("into the part"), std::string::npos) << dut.reason;
  EXPECT_TRUE(std::isnan(dut.standoff_needed_m));
}

TEST(DiagnosisTest, SelfAndObstacleCollisionsAreToldApartByTheRobotsLinks) {
  TaskEvidence self;
  self.AddFailure(Collided({{{"torso_lift_link", "arm_7_link"}, 4}}), 0.5);
  const UnreachedTask s = Diagnose(0, self, Tiago(), 1.2, 0.01);
  EXPECT_EQ(s.cause, UnreachedCause::kSelfCollision);
  EXPECT_EQ(s.link, "arm_7_link");
  EXPECT_EQ(s.other, "torso_lift_link");
  TaskEvidence obstacle;
  obstacle.AddFailure(Collided({{{"stand_left", "arm_3_link"}, 2}}), 0.5);
  const UnreachedTask o = Diagnose(0, obstacle, Tiago(), 1.2, 0.01);
  EXPECT_EQ(o.cause, UnreachedCause::kObstacleCollision);
  EXPECT_EQ(o.link, "arm_3_link");
  EXPECT_EQ(o.other, "stand_left");
  EXPECT_NE(o.reason.find("obstacle 'stand_left'"), std::string::npos) << o.reason;
}

TEST(DiagnosisTest, NearMissesPinnedAtALimitNameTheJoint) {
  const int arm_6 = Tiago().JointIndex("arm_6_joint");
  TaskEvidence e;
  for (int k = 0; k < 3; ++k) e.AddFailure(Missed(IkStatus::kAtLimits, arm_6), 0.6);
  e.AddFailure(Missed(), 0.9);
  const UnreachedTask dut = Diagnose(0, e, Tiago(), 1.2, 0.01);
  EXPECT_EQ(dut.cause, UnreachedCause::kJointLimits);
  EXPECT_EQ(dut.link, "arm_6_joint");
  EXPECT_EQ(dut.count, 3);
  EXPECT_EQ(dut.total, 4);
}

TEST(DiagnosisTest, OutOfReachGivesTheNearestBaseAgainstTheReach) {
  TaskEvidence far;
  far.AddSkipped(2.3);
  far.AddFailure(Missed(), 1.9);
  far.AddFailure(Missed(IkStatus::kAtLimits, -1), 2.1);  // pinned only at the base region's edge
  const UnreachedTask dut = Diagnose(0, far, Tiago(), 1.2, 0.01);
  EXPECT_EQ(dut.cause, UnreachedCause::kOutOfReach);
  EXPECT_DOUBLE_EQ(dut.distance_m, 1.9);
  EXPECT_DOUBLE_EQ(dut.reach_m, 1.2);
  EXPECT_EQ(dut.total, 3);
  EXPECT_NE(dut.reason.find("1.90 m"), std::string::npos) << dut.reason;
  EXPECT_NE(dut.reason.find("reaches 1.20 m"), std::string::npos) << dut.reason;
  TaskEvidence near;
  near.AddFailure(Missed(), 0.6);
  EXPECT_NE(Diagnose(0, near, Tiago(), 1.2, 0.01).reason.find("approach direction"),
            std::string::npos);
}

// The fingers end 0.10 m past the tool frame: free only when the tool frame is at least that far
// behind the task point along the approach.
class FingertipChecker : public CollisionChecker {
 public:
  FingertipChecker(const Eigen::Isometry3d& X_WTask) : X_WTask_(X_WTask) {}
  bool IsFree(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionPair* pair) const override {
    robot::KinematicsData data(Tiago());
    const Eigen::Vector3d p = robot::ToolPose(Tiago(), q, &data).translation();
    const bool free = (p - X_WTask_.translation()).dot(X_WTask_.linear().col(0)) <= -0.10 + 1e-9;
    if (!free && pair != nullptr) *pair = {"gripper_left_finger_link", "part"};
    return free;
  }

 private:
  Eigen::Isometry3d X_WTask_;
};

TEST(DiagnosisTest, ProbeBacksTheToolOffUntilTheFingersAreFree) {
  const robot::RobotModel& model = Tiago();
  Eigen::VectorXd q = model.Neutral();
  q[model.JointIndex("torso_lift_joint")] = 0.2;
  q[model.JointIndex("arm_1_joint")] = 1.0;
  q[model.JointIndex("arm_2_joint")] = 0.3;
  q[model.JointIndex("arm_4_joint")] = 1.2;
  robot::KinematicsData data(model);
  Eigen::Isometry3d X_WTask = robot::ToolPose(model, q, &data);
  X_WTask.translation() +=
      0.02 * X_WTask.linear().col(0);  // the tool is 0.02 m in front of the task
  const ik::Target target = ik::Target::Axis(X_WTask, 0.02);
  const FingertipChecker fingers(X_WTask);
  ASSERT_FALSE(fingers.IsFree(q, nullptr));
  const double needed = ProbeStandoff(model, fingers, {}, target, q);
  EXPECT_NEAR(needed, 0.10, 1e-9);
  // Nothing frees it within the range: NaN.
  EXPECT_TRUE(std::isnan(ProbeStandoff(model, fingers, {}, target, q, 0.01, 0.05)));
}

Plan PlanWithTasks(int n) {
  Plan p;
  p.joint_names = {"base_x", "base_y", "base_yaw", "j1"};
  for (int i = 0; i < n; ++i) {
    tasks::Task t;
    t.name = "t" + std::to_string(i);
    p.tasks.push_back(t);
  }
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(4);
  p.limits.lower = p.limits.upper = z;
  p.limits.v_max = p.limits.a_max = Eigen::VectorXd::Ones(4);
  p.fold = z;
  p.standoff_m = 0.12;
  p.configurations.push_back({z, -1, -1});  // the start: plan.json always has it
  return p;
}

UnreachedTask FingerInPart(int task, double needed) {
  UnreachedTask u;
  u.task = task;
  u.reason = "fingers";
  u.cause = UnreachedCause::kPartCollision;
  u.link = "gripper_left_finger_link";
  u.other = "part";
  u.count = u.total = 10;
  u.standoff_needed_m = needed;
  return u;
}

TEST(DiagnosisTest, SharedCauseGivesOneLineWithTheStandoffInTheScenesTerms) {
  Plan p = PlanWithTasks(5);
  // Tool frame 0.12 m from the task (scene standoff 0.02 + 0.10 working point); freed at 0.20 m.
  p.unreached = {FingerInPart(0, 0.18), FingerInPart(1, 0.20), FingerInPart(2, 0.19)};
  UnreachedTask far;
  far.task = 3;
  far.distance_m = 2.5;
  far.reach_m = 1.2;
  p.unreached.push_back(far);
  const auto lines = UnreachedSummary(p, 0.02);
  ASSERT_EQ(lines.size(), 1u);  // the out-of-reach task is alone
  EXPECT_EQ(
      lines[0],
      "3 of 5 tasks unreached: every IK solution puts gripper_left_finger_link into the part: "
      "raise tool.standoff to >= 0.10 m");
  const auto with_far = UnreachedSummary(p, 0.02, 1);
  ASSERT_EQ(with_far.size(), 2u);
  EXPECT_NE(with_far[1].find("out of reach: the nearest base tried is >= 2.50 m"),
            std::string::npos)
      << with_far[1];
  p.unreached[1].count = 7;  // not every solution
  EXPECT_NE(UnreachedSummary(p, 0.02)[0].find("most IK solutions put"), std::string::npos);
  // Either finger in the part is one cause with one fix.
  p.unreached[2].link = "gripper_right_finger_link";
  const auto fingers = UnreachedSummary(p, 0.02);
  ASSERT_EQ(fingers.size(), 1u);
  EXPECT_NE(
      fingers[0].find("3 of 5 tasks unreached: most IK solutions put gripper_left_finger_link "
                      "(or 1 other link) into the part: raise tool.standoff to >= 0.10 m"),
      std::string::npos)
      << fingers[0];
}

TEST(DiagnosisTest, ReasonRoundTripsThroughPlanJson) {
  Plan p = PlanWithTasks(3);
  p.unreached = {FingerInPart(0, 0.2)};
  UnreachedTask far;
  far.task = 2;
  far.reason = "out of reach";
  far.count = 4;
  far.total = 5;
  far.distance_m = 2.25;
  far.reach_m = 1.125;
  p.unreached.push_back(far);
  const Plan q = PlanFromJson(PlanToJson(p), "p.json");
  ASSERT_EQ(q.unreached.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const UnreachedTask &a = p.unreached[i], &b = q.unreached[i];
    EXPECT_EQ(b.task, a.task);
    EXPECT_EQ(b.reason, a.reason);
    EXPECT_EQ(b.cause, a.cause);
    EXPECT_EQ(b.link, a.link);
    EXPECT_EQ(b.other, a.other);
    EXPECT_EQ(b.count, a.count);
    EXPECT_EQ(b.total, a.total);
    EXPECT_EQ(std::isnan(b.distance_m), std::isnan(a.distance_m));
    if (!std::isnan(a.distance_m)) {
      EXPECT_EQ(b.distance_m, a.distance_m);
    }
    EXPECT_EQ(std::isnan(b.standoff_needed_m), std::isnan(a.standoff_needed_m));
    if (!std::isnan(a.standoff_needed_m)) {
      EXPECT_EQ(b.standoff_needed_m, a.standoff_needed_m);
    }
  }
  EXPECT_EQ(PlanToJson(q).dump(), PlanToJson(p).dump());
  // A plan written before the diagnosis (task and reason only) still reads.
  nlohmann::json old = PlanToJson(p);
  old["unreached_tasks"] = {{{"task", "t1"}, {"reason", "out of reach from every base candidate"}}};
  EXPECT_EQ(PlanFromJson(old, "old.json").unreached.at(0).task, 1);
  // An unknown cause is named.
  nlohmann::json bad = PlanToJson(p);
  bad["unreached_tasks"][0]["cause"] = "gremlins";
  try {
    PlanFromJson(bad, "bad.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::regex_search(
        e.what(), std::regex("bad.json: field 'unreached_tasks\\[0\\]\\.cause'.*'gremlins'")))
        << e.what();
  }
}

}  // namespace
}  // namespace manitour::plan
