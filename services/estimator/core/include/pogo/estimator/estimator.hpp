#pragma once
// The state-estimator core: mocap poses in, vehicle states out, one VehicleFilter per vehicle id.
// Pure: no messaging, no clock. The service calls on_pose() for every pose and tick() from its
// watchdog timer, passing the graph clock's now; fed the same calls, it returns the same bits.
// Poses are stamped on that same clock (graph/samples.hpp); the filter's time step is the difference
// of consecutive Pose::time.stamp_ns. Not thread-safe: the service calls it from one thread.

#include <map>
#include <vector>

#include "pogo/estimator/counters.hpp"
#include "pogo/estimator/params.hpp"
#include "pogo/estimator/vehicle_filter.hpp"
#include "pogo/graph/samples.hpp"

namespace pogo::estimator {

class Estimator {
 public:
  /// Throws std::invalid_argument if params do not validate; nothing throws after that.
  explicit Estimator(const EstimatorParams& params);

  /// The updated state of the pose's vehicle (see VehicleFilter::on_pose). A vehicle beyond
  /// max_vehicles gets a kInvalid state and is counted as refused.
  graph::VehicleState on_pose(const graph::MocapPose& pose, graph::StampNs now_ns);

  /// The states at now_ns of the vehicles whose poses stopped coming (none for pose_timeout_s):
  /// kPredicting up to predict_for_s after their last fused pose, then kInvalid. In id order.
  std::vector<graph::VehicleState> tick(graph::StampNs now_ns) const;

  Counters counters() const;                   ///< all vehicles, plus the refused poses
  std::uint64_t refused() const { return refused_; }  ///< poses of vehicles beyond max_vehicles
  Counters counters(graph::VehicleId id) const;  ///< zero for an unknown vehicle
  const EstimatorParams& params() const { return params_; }

 private:
  EstimatorParams params_;
  std::map<graph::VehicleId, VehicleFilter> vehicles_;  // ordered: tick() output is deterministic
  std::uint64_t refused_ = 0;
};

}  // namespace pogo::estimator
