#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pogo/dds/shm_segments.hpp"

namespace pogo::dds {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class ShmSegments : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/pogo-shm-test-XXXXXX";
    dir_ = ::mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A segment of `bytes` and its lock file, written `age` ago.
  void make(const std::string& name, std::size_t bytes, std::chrono::seconds age) {
    std::ofstream(dir_ / name) << std::string(bytes, 'x');
    std::ofstream(dir_ / (name + "_el")) << "";
    const auto t = fs::file_time_type::clock::now() - age;
    fs::last_write_time(dir_ / name, t);
    fs::last_write_time(dir_ / (name + "_el"), t);
  }
  bool exists(const std::string& name) const { return fs::exists(dir_ / name); }

  fs::path dir_;
};

TEST_F(ShmSegments, RemovesOnlyOldSegmentsWhoseLockNobodyHolds) {
  make("fastrtps_dead", 1000, 60s);
  make("fastrtps_alive", 2000, 60s);
  make("fastrtps_starting", 3000, 0s);
  make("other_dead", 4000, 60s);  // not Fast DDS's: never touched
  // The living owner: a lock held on another open file description, as the owning process holds it.
  const int held = ::open((dir_ / "fastrtps_alive_el").c_str(), O_RDONLY);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX | LOCK_NB), 0);

  const ShmCleanup c = remove_zombie_shm_segments(dir_, 2s);
  EXPECT_EQ(c.removed, 1);
  EXPECT_EQ(c.bytes, 1000u);
  EXPECT_FALSE(exists("fastrtps_dead"));
  EXPECT_FALSE(exists("fastrtps_dead_el"));
  EXPECT_TRUE(exists("fastrtps_alive"));
  EXPECT_TRUE(exists("fastrtps_alive_el"));
  EXPECT_TRUE(exists("fastrtps_starting"));
  EXPECT_TRUE(exists("other_dead"));
  EXPECT_TRUE(exists("other_dead_el"));
  ::close(held);

  // With its owner gone the second one is a zombie too.
  EXPECT_EQ(remove_zombie_shm_segments(dir_, 2s).removed, 1);
  EXPECT_FALSE(exists("fastrtps_alive"));
}

TEST_F(ShmSegments, AMissingFolderRemovesNothing) {
  EXPECT_EQ(remove_zombie_shm_segments(dir_ / "absent").removed, 0);
}

}  // namespace
}  // namespace pogo::dds
