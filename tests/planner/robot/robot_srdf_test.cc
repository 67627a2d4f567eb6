// The one disabled-pairs reader: MoveIt SRDF elements or manitour's YAML (planner/robot/srdf.h).
#include <gtest/gtest.h>

#include <filesystem>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/robot/srdf.h"

namespace manitour::robot {
namespace {

namespace fs = std::filesystem;

fs::path Write(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / ("manitour_srdf_test_" + name);
  WriteFileAtomic(path, text);
  return path;
}

TEST(DisabledPairsReaderTest, ReadsSrdfElementsWithTheirReasons) {
  const fs::path path =
      Write("a.srdf",
            "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n"
            "  <group name=\"arm\"/>\n"
            "  <disable_collisions link1=\"a\" link2=\"b\" reason=\"Adjacent\"/>\n"
            "  <disable_collisions reason='Never' link2='d' link1='c'/>\n</robot>\n");
  const auto pairs = ReadDisabledCollisions(path);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].link_a, "a");
  EXPECT_EQ(pairs[0].link_b, "b");
  EXPECT_EQ(pairs[0].reason, "adjacent");
  EXPECT_EQ(pairs[1].link_a, "c");
  EXPECT_EQ(pairs[1].link_b, "d");
  EXPECT_TRUE(IsDisabled(pairs, "d", "c"));
  fs::remove(path);
}

TEST(DisabledPairsReaderTest, ReadsManitoursYaml) {
  const fs::path path =
      Write("b.yaml", "robot: r\ndisabled_collisions:\n  - [a, b, adjacent]\n  - [c, d]\n");
  const auto pairs = ReadDisabledCollisions(path);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].reason, "adjacent");
  EXPECT_TRUE(IsDisabled(pairs, "c", "d"));
  fs::remove(path);
}

TEST(DisabledPairsReaderTest, AnSrdfElementWithoutLink2NamesFileAndLine) {
  try {
    ParseSrdfDisabledCollisions("<robot>\n\n<disable_collisions link1=\"a\"/></robot>", "r.srdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "r.srdf:3: disable_collisions needs attributes link1 and link2", 0),
              0u)
        << e.what();
  }
}

TEST(DisabledPairsReaderTest, MalformedYamlIsAnInputError) {
  const fs::path path = Write("c.yaml", "disabled_collisions:\n  - [a, b]\n  - just_one\n");
  EXPECT_THROW(ReadDisabledCollisions(path), InputError);
  fs::remove(path);
}

}  // namespace
}  // namespace manitour::robot
