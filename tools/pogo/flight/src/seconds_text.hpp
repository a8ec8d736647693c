#pragma once
// Seconds as the flying tools print them ("2.6"), private to pogo_flight's sources.

#include <cstdio>
#include <string>

namespace pogo::flight {

inline std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.1f", s);
  return b;
}

}  // namespace pogo::flight
