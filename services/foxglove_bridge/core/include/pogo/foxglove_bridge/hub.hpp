#pragma once
// The live view's server, without the network: the channels the graph offers, the connected clients, their
// subscriptions and their send queues. The transport hands it what each client sent and takes, per client, the frames
// to send in order; the DDS side hands it the graph's samples. Pure and single-threaded (the service serialises the
// calls); time comes in as arguments.
//
// Contract, in order of precedence:
// 1. Memory is bounded: a client's queue never holds more than queue_bytes (one frame may exceed it alone), whatever
//    the client reads or sends. What it cannot hold, it loses, oldest first, best-effort topics before reliable ones,
//    and it is told so (a warning status, at most once per drop_notice_interval_ns).
// 2. One client never costs another anything: each client's losses are its own.
// 3. Every refusal is said to the client that caused it, as a status with the reason; nothing it sends ends its
//    connection or throws.
// 4. A channel is advertised to every client while its topic has writers in the graph and unadvertised when they are
//    gone; a client's subscriptions to it end with it.
// 5. A client that subscribes to a latched channel first gets its last sample of every instance.
// 6. A rate-limited channel forwards at most max_rate_hz samples of each instance a second, by their source stamps.
// 7. Publishing from a client (clientPublish) is offered only when client_publish is on, on publish_topics only, in
//    JSON; what a client publishes on a channel it advertised is handed to the service (take_published), which alone
//    decides what becomes of it and tells the client (tell).

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "pogo/foxglove/client_messages.hpp"
#include "pogo/foxglove/server_messages.hpp"

namespace pogo::foxglove_bridge {

using ClientId = std::uint64_t;
using ChannelId = std::uint32_t;

struct HubParams {
  std::string name;        ///< the server's name in serverInfo
  std::string session_id;  ///< one per server process (serverInfo.sessionId)
  std::vector<std::pair<std::string, std::string>> metadata;
  std::size_t queue_bytes = 4 << 20;                       ///< per client
  std::int64_t drop_notice_interval_ns = 1'000'000'000;    ///< how often a client is told of its losses
  std::size_t max_clients = 16;
  bool client_publish = false;              ///< offer clientPublish (the bridge's control.enabled)
  std::vector<std::string> publish_topics;  ///< the topics a client may advertise (pogo/goal/request)
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// What a channel carries: one topic of the graph, its type's schema.
struct ChannelSpec {
  std::string topic;
  std::string schema_name;  ///< the IDL's scoped name, e.g. pogo::msg::VehicleState
  std::string schema;       ///< self-contained IDL text
  bool best_effort = true;  ///< its samples may be dropped first for a slow client
  /// A latched topic (transient-local: the goal in force, the params): its last sample of each instance is kept and
  /// sent to every client that subscribes later, as a DDS reader joining late gets it.
  bool latched = false;
  /// At most this many samples a second of each instance go to the clients (0: all): a fast topic (telemetry at
  /// 100 Hz per vehicle) thinned by the samples' source stamps, the first of each interval kept.
  double max_rate_hz = 0.0;
};

struct Frame {
  bool text = false;
  std::vector<std::uint8_t> bytes;
};

/// What a client published on a channel it advertised.
struct Published {
  ClientId client = 0;
  std::string topic;
  std::vector<std::uint8_t> payload;  ///< as the client sent it (JSON)
};

struct ClientStats {
  std::uint64_t frames_sent = 0;
  std::uint64_t bytes_sent = 0;
  std::uint64_t messages_dropped = 0;  ///< data frames lost to the queue bound
  std::uint64_t refused = 0;           ///< client messages refused (each said as a status)
  std::uint64_t statuses_dropped = 0;  ///< statuses not queued: the client had too many unread
  std::size_t queued_bytes = 0;
  std::size_t subscriptions = 0;
};

class Hub {
 public:
  explicit Hub(HubParams params);

  /// Advertises a channel for the topic to every client (and to those that connect later); a topic already offered
  /// keeps its channel. Returns the channel's id (never reused for another topic in this process).
  ChannelId add_channel(const ChannelSpec& spec);
  /// Unadvertises the topic's channel, ending every subscription to it; no-op when not offered.
  void remove_channel(std::string_view topic);
  std::optional<ChannelId> channel_of(std::string_view topic) const;
  std::size_t channel_count() const { return channels_.size(); }

  /// A new client: serverInfo and the advertisement of every channel are its first frames. nullopt when
  /// max_clients are connected (the transport refuses the connection).
  std::optional<ClientId> connect();
  void disconnect(ClientId client);
  std::size_t client_count() const { return clients_.size(); }

  /// What a client sent. Refusals are queued to it as statuses.
  void on_text(ClientId client, std::string_view text, std::int64_t now_ns);
  void on_binary(ClientId client, std::span<const std::uint8_t> frame, std::int64_t now_ns);

  /// A sample of a channel's topic (its CDR bytes with the encapsulation header, its source stamp), queued to every
  /// client subscribed to it. instance: the sample's DDS instance (its key's bytes), which a latched channel keeps the
  /// last sample of. Returns how many clients it was queued to.
  std::size_t publish(ChannelId channel, std::int64_t source_stamp_ns, std::span<const std::uint8_t> cdr, std::int64_t now_ns,
                      std::string_view instance = {});

  /// The client's next frame to send, in order; nullopt when its queue is empty or it is not connected.
  std::optional<Frame> pop(ClientId client);
  bool has_frames(ClientId client) const;
  ClientStats stats(ClientId client) const;

  /// Samples not forwarded because of their channel's rate limit, since the start.
  std::uint64_t rate_limited() const { return rate_limited_; }

  /// The capabilities this server offers (serverInfo): clientPublish when client_publish is on; no parameters, no
  /// services, no server time.
  std::vector<std::string> capabilities() const;
  /// What clients published since the last call, in order.
  std::vector<Published> take_published() { return std::exchange(published_, {}); }
  /// Says something to one client as a status (info, or error when !ok); no-op for a client gone.
  void tell(ClientId client, bool ok, const std::string& message, std::int64_t now_ns);

 private:
  struct Queued {
    Frame frame;
    bool droppable = false;  ///< a data frame (a status or advertisement never is)
    bool best_effort = false;
    bool status = false;
    std::uint32_t subscription = 0;  ///< a data frame's
  };
  struct Client {
    std::map<std::uint32_t, ChannelId> subscriptions;  ///< the client's subscription id -> channel
    std::unordered_map<ChannelId, std::uint32_t> by_channel;
    std::deque<Queued> queue;
    std::size_t queued_statuses = 0;
    std::uint64_t drops_unsaid = 0;
    std::optional<std::int64_t> last_notice_ns;
    std::map<std::uint32_t, std::string> advertised;  ///< the client's publishing channels: id -> topic
    ClientStats stats;
  };
  struct Latest {
    std::int64_t stamp_ns = 0;
    std::vector<std::uint8_t> cdr;
  };
  struct ChannelEntry {
    foxglove::Channel channel;
    bool best_effort = true;
    bool latched = false;
    std::map<std::string, Latest, std::less<>> latest;  ///< per instance, latched channels only
    std::int64_t min_interval_ns = 0;                  ///< from max_rate_hz; 0: no limit
    std::map<std::string, std::int64_t, std::less<>> last_forwarded_ns;  ///< per instance, rate-limited channels only
  };

  void enqueue(Client& c, Queued q, std::int64_t now_ns);
  void send(Client& c, std::uint32_t subscription, const ChannelEntry& ch, std::int64_t stamp_ns, std::span<const std::uint8_t> cdr,
            std::int64_t now_ns);
  void status(Client& c, foxglove::StatusLevel level, const std::string& message, std::int64_t now_ns, std::string_view id = {});
  void refuse(Client& c, const std::string& why, std::int64_t now_ns);
  void subscribe(Client& c, const foxglove::Subscription& s, std::int64_t now_ns);
  void unsubscribe(Client& c, std::uint32_t subscription, std::int64_t now_ns);
  bool drop_one(Client& c);
  void purge(Client& c, std::uint32_t subscription);
  void advertise(Client& c, const foxglove::ClientChannel& channel, std::int64_t now_ns);

  HubParams p_;
  std::map<ChannelId, ChannelEntry> channels_;
  std::unordered_map<std::string, ChannelId> by_topic_;
  ChannelId next_channel_ = 1;
  std::map<ClientId, Client> clients_;
  ClientId next_client_ = 1;
  std::uint64_t rate_limited_ = 0;
  std::vector<Published> published_;
};

}  // namespace pogo::foxglove_bridge
