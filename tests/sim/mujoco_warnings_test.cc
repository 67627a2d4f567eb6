#include "sim/mujoco_warnings.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "tests/support/mujoco_warnings.h"

namespace manitour::sim {
namespace {

constexpr char kPendulum[] = R"(<mujoco><worldbody><body><joint type="hinge"/>
  <geom type="capsule" size="0.05" fromto="0 0 0 0 0 -1"/></body></worldbody></mujoco>)";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::unique_ptr<mjModel, ModelDeleter> Pendulum() {
  mjVFS* vfs = new mjVFS;
  mj_defaultVFS(vfs);
  mj_makeEmptyFileVFS(vfs, "pendulum.xml", sizeof(kPendulum));
  std::memcpy(vfs->filedata[vfs->nfile - 1], kPendulum, sizeof(kPendulum));
  char error[500] = "";
  mjModel* m = mj_loadXML("pendulum.xml", vfs, error, sizeof(error));
  mj_deleteVFS(vfs);
  delete vfs;
  EXPECT_NE(m, nullptr) << error;
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

TEST(MujocoWarningsTest, AStepFromABadStateIsCountedAndReported) {
  const auto m = Pendulum();
  ASSERT_NE(m, nullptr);
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  std::vector<std::string> heard;
  const int id =
      AddMujocoWarningListener([&heard](const std::string& msg) { heard.push_back(msg); });
  {
    testing::ExpectMujocoWarnings expected;
    d->qvel[0] = std::numeric_limits<double>::quiet_NaN();
    mj_step(m.get(), d.get());
  }
  RemoveMujocoWarningListener(id);
  const auto counts = WarningCounts(*d);
  ASSERT_EQ(counts.count("bad_qvel"), 1u) << "counted: " << counts.size() << " kinds";
  EXPECT_GE(counts.at("bad_qvel"), 1);
  ASSERT_FALSE(heard.empty());
  std::string lower = heard.front();
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  EXPECT_NE(lower.find("qvel"), std::string::npos) << heard.front();
}

TEST(MujocoWarningsTest, AGoodStepCountsNothing) {
  const auto m = Pendulum();
  ASSERT_NE(m, nullptr);
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  d->qpos[0] = 0.3;
  for (int i = 0; i < 100; ++i) mj_step(m.get(), d.get());
  EXPECT_TRUE(WarningCounts(*d).empty());
}

TEST(MujocoWarningsTest, ARemovedListenerHearsNothing) {
  const auto m = Pendulum();
  ASSERT_NE(m, nullptr);
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  int calls = 0;
  const int id = AddMujocoWarningListener([&calls](const std::string&) { ++calls; });
  RemoveMujocoWarningListener(id);
  {
    testing::ExpectMujocoWarnings expected;
    d->qpos[0] = std::numeric_limits<double>::infinity();
    mj_step(m.get(), d.get());
  }
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(WarningCounts(*d).count("bad_qpos"), 1u);
}

}  // namespace
}  // namespace manitour::sim
