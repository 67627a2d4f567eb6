#include "planner/common/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "planner/common/error.h"
#include "planner/common/random.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;

fs::path TempDir() {
  fs::path dir =
      fs::temp_directory_path() /
      ("manitour_atomic_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(AtomicFileTest, WritesAndReadsBack) {
  const fs::path dir = TempDir();
  WriteFileAtomic(dir / "sub" / "a.txt", std::string("hello\n"));
  EXPECT_EQ(ReadFile(dir / "sub" / "a.txt"), "hello\n");
  fs::remove_all(dir);
}

TEST(AtomicFileTest, FailedWriteLeavesTargetUntouchedAndNoTemporary) {
  const fs::path dir = TempDir();
  const fs::path target = dir / "out.json";
  WriteFileAtomic(target, std::string("old"));
  EXPECT_THROW(WriteFileAtomic(target,
                               [](std::ostream& out) {
                                 out << "half";
                                 throw std::runtime_error("boom");
                               }),
               std::runtime_error);
  EXPECT_EQ(ReadFile(target), "old");
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(AtomicFileTest, WritingOntoAFolderSaysSoAndLeavesNoTemporary) {
  const fs::path dir = TempDir();
  try {
    WriteFileAtomic(dir, std::string("x"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(AtomicFileTest, ReadingMissingFileNamesIt) {
  try {
    ReadFile("/nonexistent/manitour/file.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/manitour/file.yaml"), std::string::npos);
  }
}

TEST(RandomTest, DerivedSeedsDifferByStageAndIndex) {
  EXPECT_NE(DeriveSeed(1, "isodata"), DeriveSeed(1, "ik"));
  EXPECT_NE(DeriveSeed(1, "ik"), DeriveSeed(2, "ik"));
  EXPECT_EQ(DeriveSeed(7, "ik"), DeriveSeed(7, "ik"));
  EXPECT_NE(DeriveSeed(1, uint64_t{0}), DeriveSeed(1, uint64_t{1}));
}

}  // namespace
}  // namespace manitour
