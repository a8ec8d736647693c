#pragma once
// What `pogo clock` prints of the offsets the services measured (pogo/clock/offset), and its verdict. Offsets between
// hosts are what time synchronisation (chrony, PTP) must keep within the bound. Offsets between processes of one host
// are exact (the difference of their anchors) and non-zero only when the host's clock stepped between their starts:
// the services compare stamps through them, so they are no synchronisation fault, but the summary says how large they
// are and never counts them as "within" a bound they are not within.

#include <map>
#include <string>
#include <utility>

#include "pogo/graph/samples.hpp"

namespace pogo::clock {

struct ClockTable {
  std::string rows;     ///< the header and one line per (service, peer), in that order
  std::string summary;  ///< one line: the verdict, with the counts behind it
  int exit_code = 0;    ///< 0 every offset between hosts within the bound, 1 one beyond it
};

/// The table of the latest estimate of each (service, peer) pair; max_offset_s is the bound between hosts.
ClockTable clock_table(const std::map<std::pair<std::string, std::string>, graph::ClockOffset>& latest, double max_offset_s);

}  // namespace pogo::clock
