#pragma once
// The acting side of an acknowledged request (goals, emulator controls): every request is answered on
// pogo/reply with its request id, accepted or refused with the reason; a repeated request gets the first
// answer again and is not acted on twice; every refusal is logged with its reason and requester.

#include <cstdint>
#include <functional>
#include <memory>
#include <spdlog/logger.h>
#include <string>
#include <unordered_set>

#include "pogo/dds/endpoints.hpp"
#include "pogo/msg/CommandReplyPubSubTypes.h"
#include "pogo/service/request_ledger.hpp"

namespace pogo::service {

struct Request {
  std::uint64_t request_id = 0;
  std::uint16_t vehicle_id = 0;
  std::string requester;
  std::string what;  ///< for the log, e.g. "goal hover (0.00, 0.00, 0.30)"
};

class Replier {
 public:
  Replier(dds::Participant& p, std::string service, std::shared_ptr<spdlog::logger> log);

  /// Answers the request: act() runs only the first time this request id is seen, and its answer is
  /// sent (again, for a repeat). Returns that answer. now_ns stamps the reply.
  Answer answer(const Request& r, std::int64_t now_ns, const std::function<Answer()>& act);

  /// For an answer that takes time (the service must ask a vehicle first): whether to act on the request now. False
  /// for one already answered (the answer is sent again) and for one still being acted on (its client hears nothing
  /// yet and repeats). A request begun must be finished.
  bool begin(const Request& r, std::int64_t now_ns);
  /// The answer to a request begin() let through: logged, kept for repeats, sent.
  void finish(const Request& r, const Answer& a, std::int64_t now_ns);

  /// Replies that could not be written (the middleware refused them).
  std::uint64_t failures() const { return writer_.failures(); }

 private:
  void send(const Request& r, const Answer& a, std::int64_t now_ns);

  dds::Writer<msg::CommandReplyPubSubType> writer_;
  std::string service_;
  std::shared_ptr<spdlog::logger> log_;
  RequestLedger ledger_;
  std::unordered_set<std::uint64_t> in_progress_;
};

}  // namespace pogo::service
