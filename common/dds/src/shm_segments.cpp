#include "pogo/dds/shm_segments.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>

namespace pogo::dds {

namespace {

constexpr std::string_view kPrefix = "fastrtps_";
constexpr std::string_view kLockSuffix = "_el";

bool ends_with(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// True when the lock file could be locked here, i.e. no living process holds it.
bool unowned(const std::filesystem::path& lock) {
  const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);  // releases the lock taken above
  return free;
}

}  // namespace

ShmCleanup remove_zombie_shm_segments(const std::filesystem::path& dir, std::chrono::seconds min_age) {
  namespace fs = std::filesystem;
  ShmCleanup out;
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) return out;
  const auto now = fs::file_time_type::clock::now();
  for (const auto& entry : it) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kPrefix, 0) != 0 || !ends_with(name, kLockSuffix)) continue;
    const auto written = fs::last_write_time(entry.path(), ec);
    if (ec || now - written < min_age) continue;
    if (!unowned(entry.path())) continue;
    const fs::path segment = dir / name.substr(0, name.size() - kLockSuffix.size());
    const std::uintmax_t size = fs::file_size(segment, ec);
    const bool had_segment = !ec;
    if (had_segment && !fs::remove(segment, ec)) continue;
    fs::remove(entry.path(), ec);
    if (had_segment) {
      ++out.removed;
      out.bytes += size;
    }
  }
  return out;
}

}  // namespace pogo::dds
