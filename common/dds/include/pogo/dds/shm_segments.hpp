#pragma once
// Fast DDS's shared-memory transport keeps each participant's segment in /dev/shm (fastrtps_<id>, about 0.5 MB) and a
// lock file beside it (<name>_el) that the owner holds for as long as it lives. A participant that dies without
// deleting itself (SIGKILL, an abort) leaves both behind for good: nothing reuses them. This removes the segments
// whose lock nobody holds, which is the zombie test `fastdds shm clean` applies. No Fast DDS code: the launcher uses
// it after a child dies and at start, where no participant exists.

#include <chrono>
#include <cstdint>
#include <filesystem>

namespace pogo::dds {

struct ShmCleanup {
  int removed = 0;             ///< segments (each with its lock file)
  std::uintmax_t bytes = 0;    ///< their size
};

/// Removes every fastrtps_* segment in `dir` whose _el lock no process holds. Segments younger than `min_age` are
/// left alone: a participant that is starting has made its files but may not hold its lock yet. Never throws; what
/// cannot be read or removed is skipped.
ShmCleanup remove_zombie_shm_segments(const std::filesystem::path& dir = "/dev/shm",
                                      std::chrono::seconds min_age = std::chrono::seconds(2));

}  // namespace pogo::dds
