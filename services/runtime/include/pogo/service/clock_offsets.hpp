#pragma once
// The offsets of other processes' clocks to this one, from NTP-style exchanges (idl/ClockProbe.idl). Pure: the four
// times of each exchange come in as numbers.
//
// For each peer the last kWindow exchanges are kept and the estimate is the offset of the one with the shortest round
// trip: its error is at most half that round trip, and a delayed probe or echo (a busy responder, a queue in the
// network) only lengthens its own round trip, so it is passed over instead of biasing the estimate, as NTP's clock
// filter does. A restarted peer (another instance) starts a new window: its predecessor's exchanges, with their
// shorter round trips, had kept its old clock's offset for up to kWindow probes (a controller restarted 292 ms from
// its predecessor's clock had its commands refused as stale by the radio bridge for 3 s). A peer on this host gives its offset exactly (the anchors' difference) with each echo. A peer not heard from for kForgetAfterNs gives no estimate (it stopped or left the graph).

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pogo::service {

/// One probe and its echo: t0 and t3 on this process's clock, t1 and t2 on the peer's. For a peer on this host,
/// same_host_offset_ns is the difference of the two processes' anchors: the offset exactly, with no round trip.
struct ClockExchange {
  std::int64_t sent_ns = 0;           ///< t0
  std::int64_t peer_received_ns = 0;  ///< t1
  std::int64_t peer_sent_ns = 0;      ///< t2
  std::int64_t received_ns = 0;       ///< t3
  std::optional<std::int64_t> same_host_offset_ns;
  std::uint64_t peer_instance = 0;    ///< drawn at the peer's start: another value is a restarted peer

  /// The peer's clock minus this one's.
  std::int64_t offset_ns() const;
  /// Time on the wire both ways (the peer's time between taking and answering left out).
  std::int64_t round_trip_ns() const;
  /// Ordered on both clocks and with a round trip of at least 0: a garbled or forged echo is not.
  bool plausible() const;
};

struct OffsetEstimate {
  std::string peer;
  std::int64_t offset_ns = 0;      ///< the peer's clock minus this one's
  std::int64_t round_trip_ns = 0;  ///< of the exchange it is from
  std::uint32_t exchanges = 0;     ///< in the window
  std::int64_t updated_ns = 0;     ///< this process's clock, when the last exchange came back
  bool same_host = false;          ///< exact: the anchors' difference
};

class ClockOffsets {
 public:
  static constexpr std::size_t kWindow = 8;
  static constexpr std::int64_t kForgetAfterNs = 5'000'000'000;

  /// Adds a completed exchange with `peer`; false (and counted) when it is not plausible.
  bool add(const std::string& peer, const ClockExchange& e);
  /// The current estimate for `peer`, if it was heard from within kForgetAfterNs of now_ns.
  std::optional<OffsetEstimate> estimate(const std::string& peer, std::int64_t now_ns) const;
  std::uint64_t implausible() const { return implausible_; }

 private:
  struct Peer {
    std::deque<ClockExchange> window;
  };
  static OffsetEstimate best(const std::string& name, const Peer& p);

  std::map<std::string, Peer> peers_;
  std::uint64_t implausible_ = 0;
};

}  // namespace pogo::service
