#include "pogo/requests/request_client.hpp"

#include <unistd.h>

#include <mutex>
#include <random>
#include <sstream>

#include "pogo/dds/graph_clock.hpp"
#include "pogo/msg/convert.hpp"

namespace pogo::cli {

int RequestOutcome::exit_code() const {
  switch (kind) {
    case Kind::kAccepted: return 0;
    case Kind::kRefused: return 1;
    case Kind::kNoAnswer: return 3;
    case Kind::kInterrupted: return 130;
  }
  return 1;
}

std::string RequestOutcome::describe(const std::string& what) const {
  switch (kind) {
    case Kind::kAccepted: return what + ": accepted by " + service;
    case Kind::kRefused: return what + ": refused by " + service + ": " + reason;
    case Kind::kNoAnswer: return what + ": not done: " + reason;
    case Kind::kInterrupted: return what + ": interrupted before an answer came";
  }
  return what;
}

std::uint64_t new_request_id() {
  // One generator for the process, drawn under a lock: a fleet's sessions ask from a thread each, and two threads that
  // drew at once got the same id; the controller answered the second vehicle's take-off with the first's acceptance
  // (a repeated request) and never flew it.
  static std::mutex mutex;
  static std::mt19937_64 rng{(static_cast<std::uint64_t>(std::random_device{}()) << 32) ^ std::random_device{}() ^
                             static_cast<std::uint64_t>(::getpid())};
  std::lock_guard lock(mutex);
  std::uint64_t id = 0;
  while (id == 0) id = rng();
  return id;
}

std::string requester_name(const std::string& tool) {
  char host[64] = {};
  if (::gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  return (tool + " (pid " + std::to_string(::getpid()) + " on " + host + ")").substr(0, 64);
}

GoalRequester::GoalRequester(dds::Participant& participant, std::string tool)
    : requester_(requester_name(tool)),
      writer_(participant, dds::kGoalRequestTopic),
      client_(participant) {}

RequestOutcome GoalRequester::ask(graph::Goal goal, double timeout_s, bool during_shutdown) {
  goal.request_id = new_request_id();
  goal.requester = requester_;
  goal.origin = graph::GoalOrigin::kRequested;
  return client_.request(writer_, msg::to_msg(goal), goal.request_id, timeout_s, during_shutdown);
}

RequestOutcome GoalRequester::ask_when_ready(graph::Goal goal, double timeout_s, double ready_s,
                                             const std::function<void(double)>& wait,
                                             const std::function<void(const std::string&)>& on_wait) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(ready_s);
  RequestOutcome r = ask(goal, timeout_s);
  for (bool told = false; r.kind == RequestOutcome::Kind::kRefused && r.ask_again &&
                          std::chrono::steady_clock::now() < until;
       told = true) {
    if (!told && on_wait) on_wait(r.reason);
    wait(0.5);
    goal.stamp_ns = dds::graph_now_ns();
    r = ask(goal, timeout_s);
  }
  return r;
}

EmulatorRequester::EmulatorRequester(dds::Participant& participant, std::string tool)
    : requester_(requester_name(tool)),
      writer_(participant, dds::kEmulatorControlTopic),
      client_(participant) {}

RequestOutcome EmulatorRequester::ask(msg::EmulatorControl control, double timeout_s) {
  control.stamp_ns(dds::graph_now_ns());
  control.request_id(new_request_id());
  control.requester(requester_);
  return client_.request(writer_, control, control.request_id(), timeout_s);
}

ParamRequester::ParamRequester(dds::Participant& participant, std::string tool)
    : requester_(requester_name(tool)),
      writer_(participant, dds::kParamRequestTopic),
      client_(participant) {}

RequestOutcome ParamRequester::read(std::uint16_t vehicle, const std::string& name, double timeout_s) {
  msg::ParamRequest r;
  r.vehicle_id(vehicle);
  r.action(msg::PARAM_READ);
  r.name(name.substr(0, 64));
  return ask(r, timeout_s);
}

RequestOutcome ParamRequester::write(std::uint16_t vehicle, const std::string& name, double value, double timeout_s) {
  msg::ParamRequest r;
  r.vehicle_id(vehicle);
  r.action(msg::PARAM_WRITE);
  r.name(name.substr(0, 64));
  r.value(value);
  return ask(r, timeout_s);
}

RequestOutcome ParamRequester::ask(msg::ParamRequest request, double timeout_s) {
  request.request_id(new_request_id());
  request.requester(requester_);
  return client_.request(writer_, request, request.request_id(), timeout_s);
}

std::optional<RequestOutcome> RequestClient::take_answer(std::uint64_t request_id) {
  std::optional<RequestOutcome> found;
  for (const auto& r : replies_.take_all()) {
    if (r.request_id() != request_id || found) continue;
    found = RequestOutcome{r.outcome() == msg::REPLY_ACCEPTED ? RequestOutcome::Kind::kAccepted : RequestOutcome::Kind::kRefused,
                           r.service().to_string(), r.reason().to_string(), request_id, r.outcome() == msg::REPLY_NOT_YET,
                           r.note().to_string()};
  }
  return found;
}

std::string RequestClient::seconds(double s) {
  std::ostringstream o;
  o << s;
  return o.str();
}

}  // namespace pogo::cli
