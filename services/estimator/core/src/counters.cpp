#include "pogo/estimator/counters.hpp"

namespace pogo::estimator {

Counters& Counters::operator+=(const Counters& o) {
  fused += o.fused;
  initialised += o.initialised;
  reinitialised += o.reinitialised;
  gated += o.gated;
  tracking_lost += o.tracking_lost;
  frozen += o.frozen;
  non_finite += o.non_finite;
  non_unit += o.non_unit;
  repeated += o.repeated;
  out_of_order += o.out_of_order;
  refused += o.refused;
  impacts += o.impacts;
  clock_resets += o.clock_resets;
  return *this;
}

}  // namespace pogo::estimator
