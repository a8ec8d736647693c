#pragma once
// A per-vehicle topic's samples for `pogo topic echo` and `hz`, taken from its frame topic when the graph publishes one
// (dds/frame_topics.hpp): a tool reading pogo/state at 100 vehicles then costs the estimator one delivery per wake,
// not one per vehicle (eight such tools had stalled a 100-vehicle fleet). The topic itself is read when discovery has
// shown a writer of it but, kFrameWriterWaitS later, still none of its frame topic (pogo play republishes
// recordings, which hold the per-vehicle topics only): a service announces all its writers at once, so a loaded
// machine's slow discovery delays the choice instead of making it wrong. The choice is made once: a frame writer that
// appears after it (a live graph started after `pogo play` on the same domain) is not taken up until the tool restarts.

#include <chrono>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/frame_topics.hpp"
#include "pogo/dds/trigger.hpp"

namespace pogo::cli {

inline constexpr double kFrameWriterWaitS = 0.5;

/// The live writers discovery has reported on a topic (the tool's participant listener).
using WriterCount = std::function<std::size_t(const std::string& topic)>;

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
  VehicleSamples(dds::Participant& p, const dds::Topic<PubSub>& t, bool deep, WriterCount writers)
      : p_(p), topic_(t), deep_(deep), writers_(std::move(writers)) {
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
      if (frames_ && own_writer_alone_for_s() > kFrameWriterWaitS) {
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
  std::string profile(std::string_view own) const { return deep_ ? dds::deep_history_profile(own) : std::string(own); }
  void read_topic() {
    own_.emplace(p_, std::string(topic_.name), profile(topic_.profile));
    trigger_.emplace();
    trigger_->attach(own_->data_condition());
  }
  /// How long writers of the topic itself have been known while none of its frame topic was (0: not so).
  double own_writer_alone_for_s() {
    const bool alone = frames_->matched() == 0 && writers_(std::string(dds::FrameOf<PubSub>::kTopic.name)) == 0 &&
                       writers_(std::string(topic_.name)) > 0;
    if (!alone) {
      alone_since_.reset();
      return 0.0;
    }
    const auto now = std::chrono::steady_clock::now();
    if (!alone_since_) alone_since_ = now;
    return std::chrono::duration<double>(now - *alone_since_).count();
  }

  dds::Participant& p_;
  const dds::Topic<PubSub>& topic_;
  bool deep_;
  WriterCount writers_;
  std::optional<std::chrono::steady_clock::time_point> alone_since_;
  std::optional<typename FrameReaderSlot<PubSub>::type> frames_;
  std::optional<dds::Reader<PubSub>> own_;
  std::optional<dds::Trigger> trigger_;
};

}  // namespace pogo::cli
