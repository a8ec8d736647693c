// pogo-foxglove-bridge: the running graph live in Foxglove and Lichtblick (the Foxglove WebSocket protocol on
// server.address:server.port, like foxglove_bridge in a ROS graph). Every topic of the graph is offered as a channel
// of its own IDL schema (omgidl) and CDR bytes, as the recorder records them, while the topic has writers; no code
// per type. It reads the graph only while a client is connected (and 10 s after the last one left, so a reloaded page
// finds its channels at once): with none it has no reader, and costs the graph nothing (a fleet's topics are thousands
// of samples a second). Trigger: data on any topic (one WaitSet over them
// all); the watchdog (0.1 s) follows the clients and discovery, so a topic whose writers are gone is unadvertised within
// it. The WebSocket side runs on its own thread (websocket_server.hpp). Besides the graph's topics it offers the 3-D
// panel's derived channels in Foxglove's own schemas (pogo/view/transforms, pogo/view/scene: pogo::view), made from
// pogo/state and pogo/goal while pogo/state has writers. With control.enabled, goals a client publishes (JSON, on
// pogo/goal/request) take the path of `pogo goal` (goal_desk.hpp), answered to that client as statuses; the bridge then
// runs as the identity pogo-foxglove-control, the one the graph lets write goals.
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <random>

#include <spdlog/fmt/ranges.h>

#include "pogo/config/graph_identity.hpp"
#include "pogo/dds/cdr_codec.hpp"
#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/key_layouts.hpp"
#include "pogo/dds/raw_writer.hpp"
#include "pogo/dds/profile_qos.hpp"
#include "pogo/dds/raw_key.hpp"
#include "pogo/dds/raw_reader.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/dds/view_feed.hpp"
#include "pogo/foxglove_bridge/goal_desk.hpp"
#include "pogo/foxglove_bridge/hub.hpp"
#include "pogo/msg/CommandReplyPubSubTypes.h"
#include "pogo/msg/GoalPubSubTypes.h"
#include "pogo/msg/convert.hpp"
#include "pogo/foxglove_bridge/params.hpp"
#include "pogo/graph/goal_modes.hpp"
#include "pogo/graph/service_names.hpp"
#include "pogo/schemas/schemas.hpp"
#include "pogo/service/cpu_time.hpp"
#include "pogo/service/service.hpp"
#include "pogo/service/wake_loop.hpp"
#include "websocket_server.hpp"

namespace {

namespace dds = pogo::dds;
namespace fb = pogo::foxglove_bridge;

constexpr double kWatchdogS = 0.1;
// How long the readers stay after the last client left: a page reloaded or a client reconnecting finds the channels
// at once, and readers are not made and deleted at each connection.
constexpr std::int64_t kLingerNs = 10'000'000'000;

// One topic of the graph: its reader and, while it has writers, its channel.
struct Tap {
  std::string topic;
  fb::ChannelSpec spec;
  std::unique_ptr<dds::RawReader> reader;
  std::optional<fb::ChannelId> channel;
  dds::KeyLayout key;  ///< to keep a latched topic's last sample, and to rate-limit a topic, per instance
};

std::string instance_of(const Tap& t, const dds::RawSample& s) {
  if ((!t.spec.latched && t.spec.max_rate_hz == 0.0) || !t.key.keyed()) return {};
  const auto hash = dds::key_hash(t.key, s.cdr);
  return hash ? std::string(hash->begin(), hash->end()) : std::string();
}

constexpr std::string_view kControlIdentity = "pogo-foxglove-control";

// The goals from the view: written on pogo/goal/request as pogo goal writes them, answered on pogo/reply. Both
// endpoints live as long as the bridge (not only while a client is connected, as the taps do): a reader made when a
// goal is sent would match the controller's writer only after discovery, seconds on a loaded host, and miss the answer.
// Raw endpoints: the bridge's participant reads these types raw.
class GoalLine {
 public:
  GoalLine(dds::Participant& p, dds::Trigger& trigger, pogo::service::ServiceContext& ctx) : ctx_(ctx) {
    const auto key = dds::key_layout_of(dds::kGoalRequestTopic.type);
    if (!key) throw std::logic_error("no key layout for " + std::string(dds::kGoalRequestTopic.type));
    writer_ = std::make_unique<dds::RawWriter>(p, std::string(dds::kGoalRequestTopic.name), std::string(dds::kGoalRequestTopic.type),
                                               *key, std::string(dds::kGoalRequestTopic.profile));
    replies_ = std::make_unique<dds::RawReader>(p, std::string(dds::kReplyTopic.name), std::string(dds::kReplyTopic.type), false,
                                                std::string(dds::kReplyTopic.profile));
    trigger.attach(replies_->data_condition());
  }
  void write(const pogo::graph::Goal& g) {
    if (!writer_->write(dds::encode_cdr<pogo::msg::GoalPubSubType>(pogo::msg::to_msg(g)))) ++ctx_.status.write_failures;
  }
  /// The replies since the last call (a reply that does not decode is counted as rejected).
  std::vector<pogo::graph::CommandReply> replies() {
    std::vector<pogo::graph::CommandReply> out;
    for (const auto& s : replies_->take_all()) {
      if (auto reply = dds::decode_plain<pogo::msg::CommandReplyPubSubType>(s.cdr)) {
        out.push_back(std::move(*reply));
      } else {
        ++ctx_.status.rejected;
      }
    }
    return out;
  }

 private:
  pogo::service::ServiceContext& ctx_;
  std::unique_ptr<dds::RawWriter> writer_;
  std::unique_ptr<dds::RawReader> replies_;
};

std::string host_name() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("?");
}

// A derived channel: advertised while its source topic is.
struct Derived {
  fb::ChannelSpec spec;
  std::string_view source_topic;
  std::optional<fb::ChannelId> channel;
};

std::vector<Derived> make_derived(const std::vector<std::pair<std::string, double>>& rate_limits_hz) {
  std::vector<Derived> derived;
  for (const auto& v : pogo::view::view_channels()) {
    fb::ChannelSpec spec{std::string(v.channel.topic), std::string(v.channel.schema->name), std::string(v.channel.schema->idl_text)};
    for (const auto& [topic, hz] : rate_limits_hz) {
      if (topic == spec.topic) spec.max_rate_hz = hz;
    }
    derived.push_back({std::move(spec), v.source_topic, std::nullopt});
  }
  return derived;
}

std::vector<Tap> make_taps(dds::Participant& participant, dds::Trigger& trigger) {
  std::vector<Tap> taps;
  for (const auto& t : dds::kAllTopics) {
    const auto* schema = pogo::schemas::find(t.type);
    if (schema == nullptr) continue;  // every topic has one (the build embeds them); a gap would show as no channel
    std::int64_t deadline_ns = 0;
    const auto qos = dds::reader_qos(participant, std::string(t.profile), deadline_ns);
    const bool best_effort = qos.reliability().kind == eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
    const bool latched = qos.durability().kind == eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    // The recorder's deep history: a fleet's burst of per-vehicle samples between two wakes is not overwritten (keep
    // last 1 per vehicle let the bridge read 1,500 of a 50-vehicle fleet's 18,000 samples a second); the only thinning
    // is clients.rate_limits_hz, by design, and a slow client's own queue.
    auto reader = std::make_unique<dds::RawReader>(participant, std::string(t.name), std::string(t.type), schema->keyed,
                                                   dds::deep_history_profile(t.profile));
    trigger.attach(reader->data_condition());
    const auto key = dds::key_layout_from_idl(schema->idl_text, t.type);
    taps.push_back({std::string(t.name),
                    {std::string(t.name), std::string(t.type), std::string(schema->idl_text), best_effort, latched},
                    std::move(reader), std::nullopt, key ? *key : dds::KeyLayout::none()});
  }
  return taps;
}

int run(pogo::service::ServiceContext& ctx) {
  pogo::config::Section root = ctx.params.root();
  std::vector<std::string> topics;
  for (const auto& t : dds::kAllTopics) topics.emplace_back(t.name);
  std::vector<std::string> channel_topics = topics;
  for (const auto& v : pogo::view::view_channels()) channel_topics.emplace_back(v.channel.topic);
  fb::BridgeParams params = fb::load_bridge_params(root, channel_topics);
  root.finish();
  dds::Trigger trigger;
  std::optional<GoalLine> goals;
  if (params.control.enabled) {
    try {
      goals.emplace(ctx.participant, trigger, ctx);
      ctx.log->warn("control.enabled: goals and emergency stops from the view go to the controller (vehicles {}); anyone who "
                    "reaches the port can fly them", fmt::join(params.control.vehicles, ", "));
    } catch (const std::exception& e) {
      // A secured graph refuses the writer to an identity without the grant: the view stays read-only, and says why.
      params.control.enabled = params.hub.client_publish = false;
      ctx.log->error("control.enabled, but the graph refuses this bridge's goals: {}; serving read-only", e.what());
      ctx.status.error(std::string("control refused: ") + e.what());
    }
  }
  params.hub.publish_topics = {std::string(dds::kGoalRequestTopic.name)};
  fb::GoalDesk desk(params.control);
  const std::string via = std::string(pogo::graph::kFoxgloveBridgeService) + " (pid " + std::to_string(getpid()) + " on " + host_name() + ")";
  std::mt19937_64 request_ids{std::random_device{}()};
  const auto graph = pogo::config::this_graph(ctx.domain_id);
  params.hub.session_id = std::to_string(dds::graph_now_ns());
  params.hub.metadata = {{"domain", std::to_string(ctx.domain_id)}, {"graph", graph.graph_id.empty() ? "none" : graph.graph_id}};
  fb::Hub hub(params.hub);
  std::mutex mutex;

  std::vector<Tap> taps;  // while a client is connected, and kLingerNs after
  std::vector<Derived> derived = make_derived(params.rate_limits_hz);
  std::optional<dds::ViewFeed> view;  // with the taps: a reader joining again draws from its own samples
  std::optional<std::int64_t> idle_since_ns;
  const auto open_taps = [&] {
    taps = make_taps(ctx.participant, trigger);
    view.emplace(params.view);
    for (auto& t : taps) {
      for (const auto& [topic, hz] : params.rate_limits_hz) {
        if (topic == t.topic) t.spec.max_rate_hz = hz;
      }
    }
    ctx.log->info("a client is connected: reading the graph's {} topics", taps.size());
  };
  const auto close_taps = [&] {
    for (auto& t : taps) {
      if (t.channel) hub.remove_channel(t.topic);
      trigger.detach(t.reader->data_condition());
    }
    for (auto& d : derived) {
      if (d.channel) hub.remove_channel(d.spec.topic);
      d.channel.reset();
    }
    taps.clear();
    view.reset();
    idle_since_ns.reset();
    ctx.log->info("no client for 10 s: reading none of the graph's topics");
  };
  fb::WebSocketServer server(params.address, params.port, hub, mutex, ctx.log);
  server.start();
  ctx.log->info("serving the graph's {} topics to Foxglove and Lichtblick on ws://{}:{} (open connection, Foxglove WebSocket)",
                topics.size(), params.address, server.port());

  const double cpu0 = pogo::service::process_cpu_seconds();
  const auto wall0 = std::chrono::steady_clock::now();
  const bool ok = pogo::service::run_wakes(ctx, trigger, {[] { return kWatchdogS; }, [&](const pogo::service::Wake& w) {
    {
      std::lock_guard lock(mutex);
      if (hub.client_count() > 0) {
        idle_since_ns.reset();
        if (taps.empty()) open_taps();
      } else if (!taps.empty()) {
        if (!idle_since_ns) idle_since_ns = w.now_ns;
        if (w.now_ns - *idle_since_ns >= kLingerNs) close_taps();
      }
      for (auto& t : taps) {
        const bool live = t.reader->matched_writers() > 0;
        if (live && !t.channel) {
          t.channel = hub.add_channel(t.spec);
          ctx.log->debug("{}: advertised as channel {}", t.topic, *t.channel);
        } else if (!live && t.channel) {
          hub.remove_channel(t.topic);
          t.channel.reset();
          ctx.log->debug("{}: unadvertised (no writer left)", t.topic);
        }
        for (auto& d : derived) {
          if (d.source_topic != t.topic) continue;
          if (live && !d.channel) d.channel = hub.add_channel(d.spec);
          if (!live && d.channel) {
            hub.remove_channel(d.spec.topic);
            d.channel.reset();
          }
        }
        const bool feeds_view = dds::ViewFeed::feeds(t.topic);
        for (const auto& s : t.reader->take_all()) {
          ++ctx.status.samples_in;
          if (t.channel) ctx.status.samples_out += hub.publish(*t.channel, s.source_stamp_ns, s.cdr, w.now_ns, instance_of(t, s));
          if (!feeds_view) continue;
          const auto rejected_before = view->rejected();
          const auto messages = view->on_sample(t.topic, s.cdr);
          ctx.status.rejected += view->rejected() - rejected_before;  // not drawn: no sample of its type, or not finite
          for (const auto& m : messages) {
            for (const auto& d : derived) {
              if (d.channel && d.spec.topic == m.topic) ctx.status.samples_out += hub.publish(*d.channel, m.stamp_ns, m.cdr, w.now_ns, m.instance);
            }
          }
        }
      }
      if (goals) {
        for (const auto& p : hub.take_published()) {
          auto r = desk.take(p.client, std::string_view(reinterpret_cast<const char*>(p.payload.data()), p.payload.size()), w.now_ns,
                             request_ids(), via);
          if (const auto* why = std::get_if<std::string>(&r)) {
            hub.tell(p.client, false, "goal refused by the bridge: " + *why, w.now_ns);
            ctx.log->info("client {}: goal refused by the bridge: {}", p.client, *why);
            continue;
          }
          const auto& g = std::get<pogo::graph::Goal>(r);
          ctx.log->info("client {}: goal {} for vehicle {} sent to the controller (request {:016x})", p.client,
                        pogo::graph::goal_mode_name(g.mode), g.vehicle_id, g.request_id);
          goals->write(g);
        }
        for (const auto& reply : goals->replies()) {
          if (const auto outcome = desk.on_reply(reply)) {
            hub.tell(outcome->client, outcome->accepted, outcome->message, w.now_ns);
            ctx.log->info("client {}: {}", outcome->client, outcome->message);
          }
        }
        for (const auto& g : desk.due(w.now_ns)) goals->write(g);
        for (const auto& o : desk.expired(w.now_ns)) {
          hub.tell(o.client, false, o.message, w.now_ns);
          ctx.log->warn("client {}: {}", o.client, o.message);
        }
      }
    }
    server.flush();
    return true;
  }});
  server.stop();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu_s = pogo::service::process_cpu_seconds() - cpu0;
  ctx.log->info("served {} clients; {} samples in ({} held back by rate limits), {} messages queued to clients; CPU {:.2f} s over {:.1f} s ({:.1f} % of one core)",
                server.clients_served(), ctx.status.samples_in, hub.rate_limited(), ctx.status.samples_out, cpu_s, wall_s,
                wall_s > 0 ? 100.0 * cpu_s / wall_s : 0.0);
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return pogo::service::service_main(argc, argv,
                                     {std::string(pogo::graph::kFoxgloveBridgeService),
                                      "the running graph live in Foxglove and Lichtblick (Foxglove WebSocket protocol)",
                                      "foxglove_bridge.yaml", {}, run, /*raw_endpoints=*/true,
                                      [](const pogo::config::ParamFile& p) {
                                        return std::string(p.root().section("control").boolean("enabled") ? kControlIdentity
                                                                                                          : pogo::graph::kFoxgloveBridgeService);
                                      }});
}
