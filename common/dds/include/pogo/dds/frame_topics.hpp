#pragma once
// The frame topics carry a service wake's per-vehicle samples in one (pogo/mocap/frame: the poses of pogo/mocap/pose,
// pogo/state/frame: the states of pogo/state, pogo/command/frame: the commands of pogo/command, pogo/emulator/frame: the
// truths of pogo/emulator/truth, pogo/radio/frame: the samples of pogo/radio/telemetry). A reader that wants a
// fleet's per-vehicle samples takes the frames and unpacks them: one delivery per wake from the publishing service
// instead of one per vehicle, which at 100 vehicles is what decides whether a tool joining costs the graph anything.

#include "pogo/dds/topics.hpp"

namespace pogo::dds {

/// FrameOf<the per-vehicle topic's PubSubType>: the frame topic and its samples' items. No specialisation: no frame.
template <class PubSubType>
struct FrameOf {};

template <>
struct FrameOf<msg::MocapPosePubSubType> {
  using FramePubSub = msg::MocapFramePubSubType;
  static constexpr const Topic<FramePubSub>& kTopic = kPoseFrameTopic;
  static auto& items(msg::MocapFrame& f) { return f.poses(); }
};

template <>
struct FrameOf<msg::VehicleStatePubSubType> {
  using FramePubSub = msg::StateFramePubSubType;
  static constexpr const Topic<FramePubSub>& kTopic = kStateFrameTopic;
  static auto& items(msg::StateFrame& f) { return f.states(); }
};

template <>
struct FrameOf<msg::ControlCommandPubSubType> {
  using FramePubSub = msg::CommandFramePubSubType;
  static constexpr const Topic<FramePubSub>& kTopic = kCommandFrameTopic;
  static auto& items(msg::CommandFrame& f) { return f.commands(); }
};

template <>
struct FrameOf<msg::EmulatorTruthPubSubType> {
  using FramePubSub = msg::TruthFramePubSubType;
  static constexpr const Topic<FramePubSub>& kTopic = kTruthFrameTopic;
  static auto& items(msg::TruthFrame& f) { return f.truths(); }
};

template <>
struct FrameOf<msg::RadioTelemetryPubSubType> {
  using FramePubSub = msg::TelemetryFramePubSubType;
  static constexpr const Topic<FramePubSub>& kTopic = kTelemetryFrameTopic;
  static auto& items(msg::TelemetryFrame& f) { return f.samples(); }
};

template <class PubSubType>
concept HasFrame = requires { typename FrameOf<PubSubType>::FramePubSub; };

/// Appends the items of every frame to `out`, in order.
template <class PubSubType, class Frames>
void unpack_frames(Frames&& frames, std::vector<typename PubSubType::type>& out) {
  for (auto& f : frames) {
    for (auto& item : FrameOf<PubSubType>::items(f)) out.push_back(std::move(item));
  }
}

}  // namespace pogo::dds
