// ReadFile reads regular files only, and at most MaxInputBytes(): a device, a pipe, a folder or a
// symlink loop is an InputError naming the path, before anything is read or allocated.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "tests/support/regex.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using testing::ExpectInputError;

class ReadFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("manitour_read_file_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    ::unsetenv("MANITOUR_MAX_INPUT_MB");
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(ReadFileTest, DevicesAreRefusedWithoutReading) {
  ExpectInputError([] { ReadFile("/dev/zero"); }, "^/dev/zero: is not a regular file");
  ExpectInputError([] { ReadFile("/dev/urandom"); }, "^/dev/urandom: is not a regular file");
}

TEST_F(ReadFileTest, FifoWithoutWriterIsRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "pipe.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectInputError([&] { ReadFile(fifo); }, "pipe\\.csv: is not a regular file");
}

TEST_F(ReadFileTest, FolderIsNamedAsAFolder) {
  ExpectInputError([&] { ReadFile(dir_); }, ": is a folder, expected a file$");
}

TEST_F(ReadFileTest, SymlinkLoopAndMissingFileSayWhy) {
  fs::create_symlink(dir_ / "b", dir_ / "a");
  fs::create_symlink(dir_ / "a", dir_ / "b");
  ExpectInputError([&] { ReadFile(dir_ / "a"); },
                   "/a: cannot open file: Too many levels of symbolic links$");
  ExpectInputError([&] { ReadFile(dir_ / "missing"); },
                   "/missing: cannot open file: No such file or directory$");
}

TEST_F(ReadFileTest, FileAboveTheSizeLimitIsRefusedNamingHowToRaiseIt) {
  const fs::path big = dir_ / "big.txt";
  std::ofstream(big) << std::string(3 << 20, 'x');
  ::setenv("MANITOUR_MAX_INPUT_MB", "2", 1);
  EXPECT_EQ(MaxInputBytes(), size_t{2} << 20);
  ExpectInputError([&] { ReadFile(big); },
                   "big\\.txt: is 3 MiB, larger than the 2 MiB an input file may have \\(set "
                   "MANITOUR_MAX_INPUT_MB");
  ::setenv("MANITOUR_MAX_INPUT_MB", "4", 1);
  EXPECT_EQ(ReadFile(big).size(), size_t{3} << 20);
  ::setenv("MANITOUR_MAX_INPUT_MB", "nonsense", 1);
  EXPECT_EQ(MaxInputBytes(), kDefaultMaxInputBytes);
}

}  // namespace
}  // namespace manitour
