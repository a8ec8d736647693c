#include "pogo/foxglove_bridge/hub.hpp"

#include <algorithm>
#include <stdexcept>
#include <variant>

#include "pogo/foxglove/client_messages.hpp"

namespace pogo::foxglove_bridge {

namespace fg = pogo::foxglove;

namespace {

// Statuses a client has not read yet, at most: a client that floods the server with bad messages gets its first
// refusals, then a count, not a queue that grows with its flood.
constexpr std::size_t kMaxQueuedStatuses = 32;
constexpr std::string_view kDropStatusId = "pogo-dropped";

Frame text_frame(const std::string& s) { return Frame{true, std::vector<std::uint8_t>(s.begin(), s.end())}; }

}  // namespace

void HubParams::validate() const {
  if (name.empty()) throw std::invalid_argument("name must not be empty");
  if (queue_bytes < 64 * 1024 || queue_bytes > (std::size_t{1} << 30)) {
    throw std::invalid_argument("queue_bytes must be within [65536, 1073741824]");
  }
  if (drop_notice_interval_ns <= 0) throw std::invalid_argument("drop_notice_interval_s must be positive");
  if (max_clients < 1 || max_clients > 1024) throw std::invalid_argument("max_clients must be within [1, 1024]");
}

Hub::Hub(HubParams params) : p_(std::move(params)) { p_.validate(); }

ChannelId Hub::add_channel(const ChannelSpec& spec) {
  if (const auto it = by_topic_.find(spec.topic); it != by_topic_.end()) return it->second;
  if (!(spec.max_rate_hz >= 0.0) || spec.max_rate_hz > 1e6) {
    throw std::invalid_argument(spec.topic + ": max_rate_hz must be within [0, 1e6], got " + std::to_string(spec.max_rate_hz));
  }
  const ChannelId id = next_channel_++;
  ChannelEntry e{{id, spec.topic, "cdr", spec.schema_name, spec.schema, "omgidl"}, spec.best_effort, spec.latched, {},
                 spec.max_rate_hz > 0.0 ? static_cast<std::int64_t>(1e9 / spec.max_rate_hz) : 0, {}};
  const std::string advert = fg::encode_advertise(std::span(&e.channel, 1));
  channels_.emplace(id, std::move(e));
  by_topic_.emplace(spec.topic, id);
  for (auto& [cid, c] : clients_) enqueue(c, {text_frame(advert)}, 0);
  return id;
}

void Hub::remove_channel(std::string_view topic) {
  const auto it = by_topic_.find(std::string(topic));
  if (it == by_topic_.end()) return;
  const ChannelId id = it->second;
  by_topic_.erase(it);
  channels_.erase(id);
  const std::string unadvert = fg::encode_unadvertise(std::span(&id, 1));
  for (auto& [cid, c] : clients_) {
    if (const auto sub = c.by_channel.find(id); sub != c.by_channel.end()) {
      purge(c, sub->second);
      c.subscriptions.erase(sub->second);
      c.by_channel.erase(sub);
    }
    enqueue(c, {text_frame(unadvert)}, 0);
  }
}

std::optional<ChannelId> Hub::channel_of(std::string_view topic) const {
  const auto it = by_topic_.find(std::string(topic));
  if (it == by_topic_.end()) return std::nullopt;
  return it->second;
}

std::optional<ClientId> Hub::connect() {
  if (clients_.size() >= p_.max_clients) return std::nullopt;
  const ClientId id = next_client_++;
  Client& c = clients_[id];
  const std::vector<std::string> encodings = p_.client_publish ? std::vector<std::string>{"json"} : std::vector<std::string>{};
  enqueue(c, {text_frame(fg::encode_server_info({p_.name, capabilities(), encodings, p_.metadata, p_.session_id}))}, 0);
  if (!channels_.empty()) {
    std::vector<fg::Channel> all;
    all.reserve(channels_.size());
    for (const auto& [cid, e] : channels_) all.push_back(e.channel);
    enqueue(c, {text_frame(fg::encode_advertise(all))}, 0);
  }
  return id;
}

void Hub::disconnect(ClientId client) { clients_.erase(client); }

void Hub::on_text(ClientId client, std::string_view text, std::int64_t now_ns) {
  const auto it = clients_.find(client);
  if (it == clients_.end()) return;
  Client& c = it->second;
  const auto m = fg::decode_client_text(text);
  if (!m) {
    refuse(c, "message refused: " + m.error().message, now_ns);
    return;
  }
  if (const auto* s = std::get_if<fg::Subscribe>(&*m)) {
    for (const auto& sub : s->subscriptions) subscribe(c, sub, now_ns);
  } else if (const auto* u = std::get_if<fg::Unsubscribe>(&*m)) {
    for (const auto id : u->subscription_ids) unsubscribe(c, id, now_ns);
  } else if (!p_.client_publish && (std::holds_alternative<fg::ClientAdvertise>(*m) || std::holds_alternative<fg::ClientUnadvertise>(*m))) {
    refuse(c, "publishing from the client is not offered by this server (no clientPublish capability: control.enabled is off)", now_ns);
  } else if (const auto* a = std::get_if<fg::ClientAdvertise>(&*m)) {
    for (const auto& channel : a->channels) advertise(c, channel, now_ns);
  } else if (const auto* gone = std::get_if<fg::ClientUnadvertise>(&*m)) {
    for (const auto id : gone->channel_ids) {
      if (c.advertised.erase(id) == 0) refuse(c, "unadvertise: channel " + std::to_string(id) + " was not advertised by this client", now_ns);
    }
  } else {
    refuse(c, "op " + std::get<fg::OtherOp>(*m).op + " needs a capability this server does not offer", now_ns);
  }
}

void Hub::on_binary(ClientId client, std::span<const std::uint8_t> frame, std::int64_t now_ns) {
  const auto it = clients_.find(client);
  if (it == clients_.end()) return;
  Client& c = it->second;
  const auto m = fg::decode_client_binary(frame);
  if (!m) return refuse(c, "binary frame refused: " + m.error().message, now_ns);
  const auto* data = std::get_if<fg::ClientMessageData>(&*m);
  if (data == nullptr) return refuse(c, "service calls are not offered by this server (no services capability)", now_ns);
  if (!p_.client_publish) return refuse(c, "publishing from the client is not offered by this server (no clientPublish capability: control.enabled is off)", now_ns);
  const auto channel = c.advertised.find(data->channel_id);
  if (channel == c.advertised.end()) {
    return refuse(c, "message on channel " + std::to_string(data->channel_id) + ", which this client has not advertised", now_ns);
  }
  published_.push_back({client, channel->second, data->payload});
}

std::vector<std::string> Hub::capabilities() const {
  return p_.client_publish ? std::vector<std::string>{"clientPublish"} : std::vector<std::string>{};
}

void Hub::tell(ClientId client, bool ok, const std::string& message, std::int64_t now_ns) {
  const auto it = clients_.find(client);
  if (it == clients_.end()) return;
  status(it->second, ok ? fg::StatusLevel::kInfo : fg::StatusLevel::kError, message, now_ns);
}

void Hub::advertise(Client& c, const fg::ClientChannel& channel, std::int64_t now_ns) {
  const std::string what = "advertise channel " + std::to_string(channel.id) + " (" + channel.topic + ")";
  if (std::find(p_.publish_topics.begin(), p_.publish_topics.end(), channel.topic) == p_.publish_topics.end()) {
    std::string topics;
    for (const auto& t : p_.publish_topics) topics += (topics.empty() ? "" : ", ") + t;
    return refuse(c, what + ": a client may publish only on " + topics, now_ns);
  }
  if (channel.encoding != "json") return refuse(c, what + ": encoding '" + channel.encoding + "', this server takes json", now_ns);
  if (c.advertised.count(channel.id) != 0) return refuse(c, what + ": the id is already advertised by this client", now_ns);
  if (c.advertised.size() >= 16) return refuse(c, what + ": a client may advertise at most 16 channels", now_ns);
  c.advertised[channel.id] = channel.topic;
}

std::size_t Hub::publish(ChannelId channel, std::int64_t source_stamp_ns, std::span<const std::uint8_t> cdr, std::int64_t now_ns,
                         std::string_view instance) {
  const auto ch = channels_.find(channel);
  if (ch == channels_.end()) return 0;
  if (ch->second.latched) {
    auto& latest = ch->second.latest[std::string(instance)];
    latest.stamp_ns = source_stamp_ns;
    latest.cdr.assign(cdr.begin(), cdr.end());
  }
  if (ch->second.min_interval_ns > 0) {
    const auto [last, first] = ch->second.last_forwarded_ns.try_emplace(std::string(instance), source_stamp_ns);
    if (!first) {
      // A stamp that went back (a restarted writer, a clock step) starts the interval again rather than silencing it.
      if (source_stamp_ns >= last->second && source_stamp_ns - last->second < ch->second.min_interval_ns) {
        ++rate_limited_;
        return 0;
      }
      last->second = source_stamp_ns;
    }
  }
  std::size_t n = 0;
  for (auto& [cid, c] : clients_) {
    const auto sub = c.by_channel.find(channel);
    if (sub == c.by_channel.end()) continue;
    send(c, sub->second, ch->second, source_stamp_ns, cdr, now_ns);
    ++n;
  }
  return n;
}

void Hub::send(Client& c, std::uint32_t subscription, const ChannelEntry& ch, std::int64_t stamp_ns, std::span<const std::uint8_t> cdr,
               std::int64_t now_ns) {
  Queued q{{false, fg::encode_message_data(subscription, static_cast<std::uint64_t>(std::max<std::int64_t>(stamp_ns, 0)), cdr)}};
  q.droppable = true;
  q.best_effort = ch.best_effort;
  q.subscription = subscription;
  enqueue(c, std::move(q), now_ns);
}

std::optional<Frame> Hub::pop(ClientId client) {
  const auto it = clients_.find(client);
  if (it == clients_.end() || it->second.queue.empty()) return std::nullopt;
  Client& c = it->second;
  Queued q = std::move(c.queue.front());
  c.queue.pop_front();
  c.stats.queued_bytes -= q.frame.bytes.size();
  if (q.status) --c.queued_statuses;
  ++c.stats.frames_sent;
  c.stats.bytes_sent += q.frame.bytes.size();
  return std::move(q.frame);
}

bool Hub::has_frames(ClientId client) const {
  const auto it = clients_.find(client);
  return it != clients_.end() && !it->second.queue.empty();
}

ClientStats Hub::stats(ClientId client) const {
  const auto it = clients_.find(client);
  if (it == clients_.end()) return {};
  ClientStats st = it->second.stats;
  st.subscriptions = it->second.subscriptions.size();
  return st;
}

void Hub::enqueue(Client& c, Queued q, std::int64_t now_ns) {
  const bool data = q.droppable;
  c.stats.queued_bytes += q.frame.bytes.size();
  if (q.status) ++c.queued_statuses;
  c.queue.push_back(std::move(q));
  while (c.stats.queued_bytes > p_.queue_bytes && c.queue.size() > 1 && drop_one(c)) {
  }
  if (data && c.drops_unsaid > 0 && (!c.last_notice_ns || now_ns - *c.last_notice_ns >= p_.drop_notice_interval_ns)) {
    c.last_notice_ns = now_ns;
    const std::string what = std::to_string(c.drops_unsaid) + " messages dropped since the last notice (" +
                             std::to_string(c.stats.messages_dropped) +
                             " in all): this client reads slower than the graph writes; its oldest best-effort messages "
                             "go first (its queue holds " + std::to_string(p_.queue_bytes) + " bytes)";
    c.drops_unsaid = 0;
    status(c, fg::StatusLevel::kWarning, what, now_ns, kDropStatusId);
  }
}

bool Hub::drop_one(Client& c) {
  // Oldest best-effort first; a reliable topic's message only when no best-effort one is left to drop.
  auto victim = std::find_if(c.queue.begin(), c.queue.end(), [](const Queued& q) { return q.droppable && q.best_effort; });
  if (victim == c.queue.end()) victim = std::find_if(c.queue.begin(), c.queue.end(), [](const Queued& q) { return q.droppable; });
  if (victim == c.queue.end()) return false;
  c.stats.queued_bytes -= victim->frame.bytes.size();
  c.queue.erase(victim);
  ++c.stats.messages_dropped;
  ++c.drops_unsaid;
  return true;
}

void Hub::purge(Client& c, std::uint32_t subscription) {
  // A subscription's messages still queued when it ends would reach the client under an id it no longer knows.
  std::erase_if(c.queue, [&](const Queued& q) {
    const bool gone = q.droppable && q.subscription == subscription;
    if (gone) c.stats.queued_bytes -= q.frame.bytes.size();
    return gone;
  });
}

void Hub::status(Client& c, fg::StatusLevel level, const std::string& message, std::int64_t now_ns, std::string_view id) {
  if (c.queued_statuses >= kMaxQueuedStatuses) {
    ++c.stats.statuses_dropped;
    return;
  }
  Queued q{text_frame(fg::encode_status(level, message, id))};
  q.status = true;
  enqueue(c, std::move(q), now_ns);
}

void Hub::refuse(Client& c, const std::string& why, std::int64_t now_ns) {
  ++c.stats.refused;
  status(c, fg::StatusLevel::kError, why, now_ns);
}

void Hub::subscribe(Client& c, const fg::Subscription& s, std::int64_t now_ns) {
  const auto ch = channels_.find(s.channel_id);
  if (ch == channels_.end()) {
    ++c.stats.refused;
    status(c, fg::StatusLevel::kWarning,
           "channel " + std::to_string(s.channel_id) + " is not advertised: subscription " + std::to_string(s.id) + " ignored", now_ns);
    return;
  }
  if (c.subscriptions.contains(s.id)) {
    refuse(c, "subscription id " + std::to_string(s.id) + " is already in use: subscription to channel " +
                  std::to_string(s.channel_id) + " ignored", now_ns);
    return;
  }
  if (const auto have = c.by_channel.find(s.channel_id); have != c.by_channel.end()) {
    ++c.stats.refused;
    status(c, fg::StatusLevel::kWarning,
           "channel " + std::to_string(s.channel_id) + " (" + ch->second.channel.topic + ") is already subscribed as " +
               std::to_string(have->second) + ": subscription " + std::to_string(s.id) + " ignored",
           now_ns);
    return;
  }
  c.subscriptions.emplace(s.id, s.channel_id);
  c.by_channel.emplace(s.channel_id, s.id);
  for (const auto& [instance, latest] : ch->second.latest) send(c, s.id, ch->second, latest.stamp_ns, latest.cdr, now_ns);
}

void Hub::unsubscribe(Client& c, std::uint32_t subscription, std::int64_t now_ns) {
  const auto it = c.subscriptions.find(subscription);
  if (it == c.subscriptions.end()) {
    ++c.stats.refused;
    status(c, fg::StatusLevel::kWarning, "subscription " + std::to_string(subscription) + " is not one of this client's: nothing to end", now_ns);
    return;
  }
  purge(c, subscription);
  c.by_channel.erase(it->second);
  c.subscriptions.erase(it);
}

}  // namespace pogo::foxglove_bridge
