#pragma once
// One controller per vehicle: the radio bridge takes a vehicle's commands from one writer only. The first
// writer whose command arrives owns the vehicle; another writer's commands for it (a second controller, a
// second graph on the same domain) are refused, counted and reported, so nothing can silently take over.
// The owner loses the vehicle only after it has sent nothing for owner_release_s (it died: a restarted
// controller is a new writer and takes over then). Pure: writers are ids, time is passed in.

#include <array>
#include <cstdint>
#include <optional>

#include "pogo/graph/samples.hpp"

namespace pogo::radio_bridge {

/// A DDS writer's GUID (its instance handle), as bytes.
using WriterId = std::array<std::uint8_t, 16>;

class CommandOwner {
 public:
  enum class Verdict {
    kFirst,     ///< no owner yet: this writer now owns the vehicle
    kOwner,     ///< the owner's command
    kTookOver,  ///< the owner had been silent for owner_release_s: this writer now owns the vehicle
    kRefused,   ///< another writer owns the vehicle
  };

  explicit CommandOwner(std::int64_t release_ns) : release_ns_(release_ns) {}

  Verdict offer(const WriterId& writer, graph::StampNs now_ns) {
    if (owner_ && *owner_ == writer) {
      last_ns_ = now_ns;
      return Verdict::kOwner;
    }
    if (owner_ && now_ns - last_ns_ < release_ns_) {
      ++refused_;
      return Verdict::kRefused;
    }
    const Verdict v = owner_ ? Verdict::kTookOver : Verdict::kFirst;
    owner_ = writer;
    last_ns_ = now_ns;
    return v;
  }

  const std::optional<WriterId>& owner() const { return owner_; }
  std::uint64_t refused() const { return refused_; }

 private:
  std::int64_t release_ns_;
  std::optional<WriterId> owner_;
  graph::StampNs last_ns_ = 0;
  std::uint64_t refused_ = 0;
};

}  // namespace pogo::radio_bridge
