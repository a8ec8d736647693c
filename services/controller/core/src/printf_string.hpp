#pragma once
// printf into a std::string, for the controller core's reasons and log texts (private to the core's sources).

#include <cstdio>
#include <string>

namespace pogo::controller {

template <class... Args>
std::string fmt(const char* format, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), format, args...);
  return buffer;
}

}  // namespace pogo::controller
