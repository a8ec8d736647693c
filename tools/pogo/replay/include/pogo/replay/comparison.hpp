#pragma once
// Recorded against re-computed outputs, field by field: the largest difference of each field, where
// it happened, and whether every value was bit-identical.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "pogo/graph/samples.hpp"

namespace pogo::replay {

struct FieldDiff {
  double max_abs = 0.0;             ///< largest |replayed - recorded| (for enums and stamps: of the codes)
  graph::StampNs at_stamp_ns = 0;   ///< the recorded output's stamp where it was largest
  graph::StampNs first_stamp_ns = 0;  ///< the recorded output's stamp where it first differed
  std::uint64_t differing = 0;      ///< outputs where this field was not bit-identical
};

class Comparison {
 public:
  void compare(const graph::VehicleState& recorded, const graph::VehicleState& replayed);
  void compare(const graph::ControlCommand& recorded, const graph::ControlCommand& replayed);

  /// A recorded output whose input is not in the recording. Before the first compared output it means
  /// the recorder's subscription to the input started later than the core's (counted apart: it skips
  /// the run's first moments); after it, a sample the recorder lost.
  void input_missing() { ++(compared_ == 0 ? late_start_skipped_ : inputs_missing_); }
  /// A recorded output the re-computation did not produce.
  void output_missing() { ++outputs_missing_; }
  /// The service restarted at `start_ns`: the outputs from here on are a fresh core's.
  void restarted(graph::StampNs start_ns) { restarts_.push_back(start_ns); }

  std::uint64_t compared() const { return compared_; }
  /// The stamp of the first output compared (0 when none).
  graph::StampNs first_output_ns() const { return first_output_ns_; }
  std::uint64_t inputs_missing() const { return inputs_missing_; }
  std::uint64_t late_start_skipped() const { return late_start_skipped_; }
  std::uint64_t outputs_missing() const { return outputs_missing_; }
  /// When each restart modelled began, in order.
  const std::vector<graph::StampNs>& restarts() const { return restarts_; }
  /// In field order of the samples.
  const std::map<std::string, FieldDiff>& fields() const { return fields_; }
  /// Every compared output reproduced bit for bit, no input missing after the first, no output missing.
  bool bit_identical() const;

 private:
  void field(const std::string& name, double recorded, double replayed, graph::StampNs stamp);
  // Integers (enums, stamps) compared exactly: a stamp in a double would lose its last bits.
  void exact(const std::string& name, std::int64_t recorded, std::int64_t replayed, graph::StampNs stamp);
  void note(FieldDiff& d, double diff, graph::StampNs stamp);

  std::map<std::string, FieldDiff> fields_;
  std::uint64_t compared_ = 0;
  graph::StampNs first_output_ns_ = 0;
  std::uint64_t inputs_missing_ = 0;
  std::uint64_t late_start_skipped_ = 0;
  std::uint64_t outputs_missing_ = 0;
  std::vector<graph::StampNs> restarts_;
};

}  // namespace pogo::replay
