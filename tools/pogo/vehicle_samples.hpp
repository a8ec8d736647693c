#pragma once
// A per-vehicle topic's samples for `pogo topic echo` and `hz`, taken from its frame topic when the graph publishes one
// (dds/frame_topics.hpp): a tool reading pogo/state at 100 vehicles then costs the estimator one delivery per wake,
// not one per vehicle (eight such tools had stalled a 100-vehicle fleet). When no frame writer has matched within
// kFrameWriterWaitS of joining (pogo play republishes recordings, which hold the per-vehicle topics only), the topic
// itself is read.

#include <chrono>
#include <iostream>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/frame_topics.hpp"
#include "pogo/dds/trigger.hpp"

namespace pogo::cli {

inline constexpr double kFrameWriterWaitS = 1.0;

/// The frame reader of a topic that has a frame topic; nothing for one that has not.
template <class PubSub>
struct FrameReaderSlot {
  using type = std::monostate;
};
template <dds::HasFrame PubSub>
struct FrameReaderSlot<PubSub> {
  using type = dds::Reader<typename dds::FrameOf<PubSub>::FramePubSub>;
};

template <class PubSub>
class VehicleSamples {
 public:
  using Sample = typename PubSub::type;

  /// deep: the recorder's deep-history profile of each topic's class (every sample, for rates), else the topic's own.
  VehicleSamples(dds::Participant& p, const dds::Topic<PubSub>& t, bool deep) : p_(p), topic_(t), deep_(deep) {
    if constexpr (dds::HasFrame<PubSub>) {
      const auto& ft = dds::FrameOf<PubSub>::kTopic;
      frames_.emplace(p_, std::string(ft.name), profile(ft.profile));
      trigger_.emplace();
      trigger_->attach(frames_->data_condition());
    } else {
      read_topic();
    }
  }

  /// Waits up to wait_s for data; the samples that came, in order. nullopt on shutdown.
  std::optional<std::vector<Sample>> take(double wait_s) {
    if constexpr (dds::HasFrame<PubSub>) {
      if (frames_ && frames_->matched() == 0 && seconds_since_join() > kFrameWriterWaitS) {
        std::cerr << "pogo: no writer of " << dds::FrameOf<PubSub>::kTopic.name << ": reading " << topic_.name << " itself\n";
        trigger_.reset();  // detached before its reader goes
        frames_.reset();
        read_topic();
      }
    }
    if (trigger_->wait(wait_s) == dds::Trigger::Wake::kShutdown) return std::nullopt;
    std::vector<Sample> out;
    if constexpr (dds::HasFrame<PubSub>) {
      if (frames_) {
        dds::unpack_frames<PubSub>(frames_->take_all(), out);
        return out;
      }
    }
    return own_->take_all();
  }

 private:
  std::string profile(std::string_view own) const { return deep_ ? "record_" + std::string(own) : std::string(own); }
  void read_topic() {
    own_.emplace(p_, std::string(topic_.name), profile(topic_.profile));
    trigger_.emplace();
    trigger_->attach(own_->data_condition());
  }
  double seconds_since_join() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - joined_).count(); }

  dds::Participant& p_;
  const dds::Topic<PubSub>& topic_;
  bool deep_;
  std::chrono::steady_clock::time_point joined_ = std::chrono::steady_clock::now();
  std::optional<typename FrameReaderSlot<PubSub>::type> frames_;
  std::optional<dds::Reader<PubSub>> own_;
  std::optional<dds::Trigger> trigger_;
};

}  // namespace pogo::cli
