// Test-only fault injection (LD_PRELOAD into the churn survivor, never into a service): delays every lease check of
// Fast DDS 2.9 by $POGO_CHURN_WIDEN_US microseconds before it runs. The delay sits exactly where a busy 2-core host
// can deschedule the event thread: after TimedEventImpl::trigger() has marked the participant's lease event as fired
// and before PDP::check_remote_participant_liveliness() takes the PDP mutex. It widens the race README.md describes
// (a participant removed by its DATA(p[UD]) on the receive thread while its lease check is in flight) from
// microseconds to that delay; it adds no behaviour Fast DDS does not already allow.
//
// The lambda of the lease TimedEvent calls PDP::check_remote_participant_liveliness through the PLT (it is an exported
// symbol of libfastrtps.so.2.9), so a definition preloaded before the library interposes on it.
#include <dlfcn.h>
#include <time.h>

#include <cstdlib>

namespace {
using Check = void (*)(void* pdp, void* participant_proxy_data);
constexpr const char* kSymbol =
    "_ZN8eprosima8fastrtps4rtps3PDP35check_remote_participant_livelinessEPNS1_20ParticipantProxyDataE";

long widen_us() {
  static const long us = [] {
    const char* env = std::getenv("POGO_CHURN_WIDEN_US");
    return env ? std::atol(env) : 0L;
  }();
  return us;
}
}  // namespace

// eprosima::fastrtps::rtps::PDP::check_remote_participant_liveliness(ParticipantProxyData*)
extern "C" void _ZN8eprosima8fastrtps4rtps3PDP35check_remote_participant_livelinessEPNS1_20ParticipantProxyDataE(
    void* pdp, void* participant_proxy_data) {
  static const Check real = reinterpret_cast<Check>(dlsym(RTLD_NEXT, kSymbol));
  if (const long us = widen_us(); us > 0) {
    timespec ts{us / 1000000, (us % 1000000) * 1000};
    nanosleep(&ts, nullptr);
  }
  real(pdp, participant_proxy_data);
}
