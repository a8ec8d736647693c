#pragma once
// The estimate of one vehicle from its mocap poses: a translation and an attitude half (half_filter.hpp)
// that share each pose's stamp and its accept/reject decision.
//
// Time is the poses' stamps: the filter only changes when a pose is fused, and every output is that
// estimate predicted (as a copy) to the time asked for, so a late tick() cannot push the filter ahead
// of the next pose. Validity of an output at time t, with t_f the stamp of the last fused pose:
//   t == t_f: kValid;   t - t_f <= predict_for_s: kPredicting;   otherwise kInvalid, with the last
//   position and attitude held and velocity and rates zeroed (they would be meaningless).

#include <cstdint>
#include <optional>

#include "pogo/estimator/counters.hpp"
#include "pogo/estimator/half_filter.hpp"
#include "pogo/estimator/params.hpp"
#include "pogo/graph/samples.hpp"

namespace pogo::estimator {

class VehicleFilter {
 public:
  /// Throws std::invalid_argument if params do not validate.
  VehicleFilter(graph::VehicleId id, const EstimatorParams& params);

  /// Fuses (or rejects) the pose and returns the estimate at its stamp, stamped now_ns, with the
  /// pose's mocap stamp and frame. Never throws.
  graph::VehicleState on_pose(const graph::MocapPose& pose, graph::StampNs now_ns);

  /// The estimate now if no pose has arrived for more than pose_timeout_s (judged on this process's clock, from the
  /// now_ns the last pose came with), else nothing.
  std::optional<graph::VehicleState> stale_state(graph::StampNs now_ns) const;

  const Counters& counters() const { return counters_; }
  graph::VehicleId id() const { return id_; }

 private:
  struct Measurement {
    Eigen::Vector3d position_m;
    Eigen::Quaterniond attitude;
  };

  std::optional<Measurement> admit(const graph::MocapPose& pose);  // counts what it rejects
  bool admit_stamp(graph::StampNs stamp_ns);                   // counts what it rejects
  void start(const Measurement& z, const graph::Provenance& from);
  void fuse(const Measurement& z, const graph::MocapPose& pose);
  graph::VehicleState state_at(graph::StampNs t_ns, graph::StampNs now_ns, const graph::Provenance& from) const;

  graph::VehicleId id_;
  EstimatorParams params_;
  std::uint64_t predict_for_ns_;
  std::uint64_t pose_timeout_ns_;
  TranslationFilter translation_;
  AttitudeFilter attitude_;

  bool started_ = false;         // the halves hold an estimate
  std::optional<graph::MocapPose> last_measured_;  // to tell a stalled stream from a vehicle at rest
  graph::StampNs fused_ns_ = 0;  // stamp of the pose the estimate is at
  graph::Provenance fused_from_;
  bool seen_ = false;            // a pose with an in-order stamp has arrived
  graph::StampNs seen_ns_ = 0;   // its stamp (the mocap bridge's clock)
  graph::StampNs arrived_ns_ = 0;  // when it arrived (this process's clock: the now_ns it came with)
  int gated_in_a_row_ = 0;
  int out_of_order_in_a_row_ = 0;
  Counters counters_;
};

}  // namespace pogo::estimator
