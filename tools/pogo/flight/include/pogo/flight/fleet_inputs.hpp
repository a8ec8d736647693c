#pragma once
// The inputs of a fleet's sessions: one set of readers, read by one thread, each sample handed to the mailbox of its
// vehicle (every service's heartbeat to every mailbox), so N sessions flown from one process cost one reader per
// topic. A mailbox keeps at most kMaxPending samples of a topic (a session that stopped taking loses its oldest).

#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "pogo/flight/session_inputs.hpp"

namespace pogo::flight {

class FleetInputs {
 public:
  static constexpr std::size_t kMaxPending = 2048;

  FleetInputs(dds::Participant& p, const std::vector<int>& vehicles);
  ~FleetInputs();
  FleetInputs(const FleetInputs&) = delete;
  FleetInputs& operator=(const FleetInputs&) = delete;

  /// The inputs of one vehicle of the fleet (std::out_of_range for another).
  SessionInputs& of(int vehicle) { return *boxes_.at(vehicle); }

 private:
  class Mailbox final : public SessionInputs {
   public:
    InputBatch take(double wait_s) override;
    void put(InputBatch&& b);  ///< b's samples already this vehicle's

   private:
    std::mutex mutex_;
    std::condition_variable came_;
    InputBatch pending_;
  };
  void run();

  ReaderInputs readers_;
  std::map<int, std::unique_ptr<Mailbox>> boxes_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace pogo::flight
