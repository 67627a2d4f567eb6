#include "planner/tasks/task_io.h"

#include <gtest/gtest.h>
#include <regex.h>

#include <cmath>
#include <filesystem>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "tests/support/regex.h"

namespace manitour::tasks {
namespace {

namespace fs = std::filesystem;

// Expects an InputError whose message matches `pattern`.
using manitour::testing::ExpectInputError;

TEST(TaskIoTest, ParsesCsvAndNormalisesQuaternions) {
  const auto dut = ParseTasksCsv(
      "name,x,y,z,qw,qx,qy,qz\n"
      "# a comment\n"
      "h1, 0.1, 0.2, 0.3, 2, 0, 0, 0\n"
      "\n"
      "h2,1,2,3,0,0,0,-3\n",
      "t.csv");
  ASSERT_EQ(dut.size(), 2u);
  EXPECT_EQ(dut[0].name, "h1");
  EXPECT_DOUBLE_EQ(dut[0].p.y(), 0.2);
  EXPECT_DOUBLE_EQ(dut[0].q.w(), 1.0);
  EXPECT_DOUBLE_EQ(dut[1].q.z(), -1.0);
  EXPECT_NEAR(dut[1].q.norm(), 1.0, 1e-15);
}

TEST(TaskIoTest, AcceptsColumnsInAnyOrder) {
  const auto dut = ParseTasksCsv("qw,qx,qy,qz,x,y,z,name\n1,0,0,0,4,5,6,a\n", "t.csv");
  ASSERT_EQ(dut.size(), 1u);
  EXPECT_EQ(dut[0].name, "a");
  EXPECT_DOUBLE_EQ(dut[0].p.x(), 4.0);
}

TEST(TaskIoTest, CsvErrorsNameTheLine) {
  const std::string header = "name,x,y,z,qw,qx,qy,qz\n";
  ExpectInputError([&] { ParseTasksCsv(header + "a,0,0,nan,1,0,0,0\n", "t.csv"); },
                   "^t.csv:2: column 'z': expected a finite number, found 'nan'");
  ExpectInputError([&] { ParseTasksCsv(header + "a,0,0,inf,1,0,0,0\n", "t.csv"); }, "^t.csv:2:");
  ExpectInputError([&] { ParseTasksCsv(header + "a,0,0,1e999,1,0,0,0\n", "t.csv"); }, "^t.csv:2:");
  ExpectInputError([&] { ParseTasksCsv(header + "a,0,0,x,1,0,0,0\n", "t.csv"); }, "found 'x'");
  ExpectInputError([&] { ParseTasksCsv(header + "a,0,0,0,0,0,0,0\n", "t.csv"); },
                   "^t.csv:2: task 'a': expected a nonzero quaternion");
  ExpectInputError([&] { ParseTasksCsv(header + "a,0,0,0,1,0,0,0\n\na,1,0,0,1,0,0,0\n", "t.csv"); },
                   "^t.csv:4: duplicate task name 'a' \\(first on line 2\\)");
  ExpectInputError([&] { ParseTasksCsv(header + "a,0,0,0,1,0,0\n", "t.csv"); },
                   "^t.csv:2: expected 8 columns, found 7");
  ExpectInputError([&] { ParseTasksCsv(header + "a,0,0,0,1,0,0,0,9\n", "t.csv"); },
                   "^t.csv:2: expected 8 columns, found 9");
  ExpectInputError([&] { ParseTasksCsv(header + ",0,0,0,1,0,0,0\n", "t.csv"); },
                   "^t.csv:2: task name");
  ExpectInputError([&] { ParseTasksCsv("name,x,y,z,qw,qx,qy\n", "t.csv"); },
                   "^t.csv:1: header: missing column 'qz'");
  ExpectInputError([&] { ParseTasksCsv("name,x,y,z,qw,qx,qy,qz,w\n", "t.csv"); },
                   "^t.csv:1: header: .*unknown column 'w'");
  ExpectInputError([&] { ParseTasksCsv("", "t.csv"); }, "^t.csv: empty task file");
  ExpectInputError([&] { ParseTasksCsv("\n# only a comment\n", "t.csv"); },
                   "^t.csv: empty task file");
  ExpectInputError([&] { ParseTasksCsv(header, "t.csv"); }, "^t.csv: expected at least one task");
}

TEST(TaskIoTest, ParsesYamlListAndTasksMap) {
  const std::string list =
      "- {name: a, xyz: [1, 2, 3], quat: [0, 0, 2, 0]}\n"
      "- name: b\n"
      "  xyz: [0, 0, 0]\n"
      "  quat: [1, 0, 0, 0]\n";
  const auto dut = ParseTasksYaml(list, "t.yaml");
  ASSERT_EQ(dut.size(), 2u);
  EXPECT_DOUBLE_EQ(dut[0].q.y(), 1.0);
  EXPECT_DOUBLE_EQ(dut[0].p.z(), 3.0);
  EXPECT_EQ(dut[1].name, "b");
  const auto in_map =
      ParseTasksYaml("tasks:\n  - {name: a, xyz: [1, 2, 3], quat: [1, 0, 0, 0]}\n", "t.yaml");
  EXPECT_EQ(in_map.size(), 1u);
}

TEST(TaskIoTest, YamlErrorsNameTheLine) {
  ExpectInputError(
      [] { ParseTasksYaml("- {name: a, xyz: [1, 2, 3], quat: [0, 0, 0, 0]}\n", "t.yaml"); },
      "^t.yaml:1: task 'a': expected a nonzero quaternion");
  ExpectInputError(
      [] {
        ParseTasksYaml(
            "- {name: a, xyz: [1, 2, 3], quat: [1, 0, 0, 0]}\n"
            "- {name: a, xyz: [1, 2, 3], quat: [1, 0, 0, 0]}\n",
            "t.yaml");
      },
      "^t.yaml:2: duplicate task name 'a'");
  ExpectInputError(
      [] { ParseTasksYaml("- {name: a, xyz: [1, .nan, 3], quat: [1, 0, 0, 0]}\n", "t.yaml"); },
      "^t.yaml:1: field 'tasks\\[0\\]\\.xyz\\[1\\]': expected a finite number");
  ExpectInputError(
      [] { ParseTasksYaml("- {name: a, xyz: [1, 3], quat: [1, 0, 0, 0]}\n", "t.yaml"); },
      "^t.yaml:1: field 'tasks\\[0\\]\\.xyz': expected a list of 3 numbers");
  ExpectInputError([] { ParseTasksYaml("- {name: a, xyz: [1, 2, 3]}\n", "t.yaml"); },
                   "^t.yaml:1: missing required key 'tasks\\[0\\]\\.quat'");
  ExpectInputError(
      [] { ParseTasksYaml("- {name: a, xyz: [1, 2, 3], quat: [1, 0, 0, 0], r: 1}\n", "t.yaml"); },
      "^t.yaml:1: unknown key 'tasks\\[0\\]\\.r'");
  ExpectInputError([] { ParseTasksYaml("", "t.yaml"); }, "^t.yaml: empty task file");
  ExpectInputError([] { ParseTasksYaml("- [1, 2\n", "t.yaml"); }, "^t.yaml:[0-9]+: invalid YAML");
}

TEST(TaskIoTest, MoreTasksThanTheLimitAreRefusedAtTheFirstOneOver) {
  const std::string csv =
      "name,x,y,z,qw,qx,qy,qz\na,0,0,0,1,0,0,0\nb,0,0,0,1,0,0,0\n"
      "c,0,0,0,1,0,0,0\n";
  EXPECT_EQ(ParseTasksCsv(csv, "t.csv", 3).size(), 3u);
  ExpectInputError([&] { ParseTasksCsv(csv, "t.csv", 2); },
                   "^t\\.csv:4: more than 2 tasks, the scene's tasks\\.max_count$");
  const std::string yaml =
      "- {name: a, xyz: [0, 0, 0], quat: [1, 0, 0, 0]}\n"
      "- {name: b, xyz: [0, 0, 0], quat: [1, 0, 0, 0]}\n";
  EXPECT_EQ(ParseTasksYaml(yaml, "t.yaml", 2).size(), 2u);
  ExpectInputError([&] { ParseTasksYaml(yaml, "t.yaml", 1); }, "^t\\.yaml:2: more than 1 tasks");
  EXPECT_EQ(kDefaultMaxTasks, 10000u);
}

TEST(TaskIoTest, CsvRoundTripsExactlyThroughAFile) {
  std::vector<Task> tasks(3);
  for (int i = 0; i < 3; ++i) {
    tasks[i].name = "t" + std::to_string(i);
    tasks[i].p = Eigen::Vector3d(0.1 * i, -1.0 / 3.0, std::sqrt(2.0) * i);
    tasks[i].q =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * i + 0.1, Eigen::Vector3d(1, 2, 3).normalized()));
  }
  const fs::path path = fs::temp_directory_path() / "manitour_task_io_test" / "tasks.csv";
  WriteTasksCsv(path, tasks);
  const auto dut = ReadTasks(path);
  ASSERT_EQ(dut.size(), tasks.size());
  for (size_t i = 0; i < tasks.size(); ++i) {
    EXPECT_EQ(dut[i].name, tasks[i].name);
    EXPECT_EQ(dut[i].p, tasks[i].p);
    EXPECT_NEAR((dut[i].q.coeffs() - tasks[i].q.coeffs()).norm(), 0.0, 1e-15);
  }
  fs::remove_all(path.parent_path());
}

TEST(TaskIoTest, CsvWriterRejectsNamesItCannotWrite) {
  std::vector<Task> tasks(1);
  tasks[0].name = "a,b";
  ExpectInputError([&] { FormatTasksCsv(tasks); }, "task name 'a,b': expected .*without commas");
}

TEST(TaskIoTest, ReadTasksRejectsUnknownExtensionAndMissingFile) {
  ExpectInputError([] { ReadTasks("/nonexistent/tasks.txt"); },
                   "expected extension .csv, .yaml or .yml");
  ExpectInputError([] { ReadTasks("/nonexistent/tasks.csv"); },
                   "^/nonexistent/tasks.csv: cannot open");
}

}  // namespace
}  // namespace manitour::tasks
