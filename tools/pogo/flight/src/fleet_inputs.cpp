#include "pogo/flight/fleet_inputs.hpp"

#include <chrono>

namespace pogo::flight {
namespace {

template <class T>
void append(std::vector<T>& to, std::vector<T>&& from, std::size_t max) {
  for (auto& x : from) to.push_back(std::move(x));
  if (to.size() > max) to.erase(to.begin(), to.begin() + static_cast<std::ptrdiff_t>(to.size() - max));
}

// Each sample to its vehicle's batch; samples of vehicles outside the fleet are dropped.
template <class T>
void route(std::vector<T>& all, std::map<int, InputBatch>& out, std::vector<T> InputBatch::*field) {
  for (auto& s : all) {
    const auto it = out.find(static_cast<int>(s.vehicle_id()));
    if (it != out.end()) (it->second.*field).push_back(std::move(s));
  }
}

}  // namespace

FleetInputs::FleetInputs(dds::Participant& p, const std::vector<int>& vehicles) : readers_(p) {
  for (const int v : vehicles) boxes_.emplace(v, std::make_unique<Mailbox>());
  thread_ = std::thread([this] { run(); });
}

FleetInputs::~FleetInputs() {
  stop_ = true;
  thread_.join();
}

void FleetInputs::run() {
  while (!stop_) {
    InputBatch all = readers_.take(0.1);
    std::map<int, InputBatch> out;
    for (const auto& [v, box] : boxes_) out[v];
    route(all.truth, out, &InputBatch::truth);
    route(all.states, out, &InputBatch::states);
    route(all.telemetry, out, &InputBatch::telemetry);
    route(all.commands, out, &InputBatch::commands);
    route(all.radio, out, &InputBatch::radio);
    route(all.in_force, out, &InputBatch::in_force);
    for (auto& [v, b] : out) {
      b.status = all.status;  // every session watches every service
      boxes_.at(v)->put(std::move(b));
    }
  }
}

void FleetInputs::Mailbox::put(InputBatch&& b) {
  const bool sample = !b.truth.empty() || !b.states.empty();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    append(pending_.truth, std::move(b.truth), kMaxPending);
    append(pending_.states, std::move(b.states), kMaxPending);
    append(pending_.telemetry, std::move(b.telemetry), kMaxPending);
    append(pending_.commands, std::move(b.commands), kMaxPending);
    append(pending_.radio, std::move(b.radio), kMaxPending);
    append(pending_.status, std::move(b.status), kMaxPending);
    append(pending_.in_force, std::move(b.in_force), kMaxPending);
  }
  if (sample) came_.notify_one();
}

InputBatch FleetInputs::Mailbox::take(double wait_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  came_.wait_for(lock, std::chrono::duration<double>(wait_s), [&] { return !pending_.truth.empty() || !pending_.states.empty(); });
  InputBatch out;
  std::swap(out, pending_);
  return out;
}

}  // namespace pogo::flight
