#pragma once
// Radio link quality as cflib reports it (radiodriver.py, radio_link_statistics.py). It is not sent by
// the vehicle: the host derives it from the retry count the Crazyradio returns with every packet.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace pogo::crtp {

/// Over the last kWindow packets, the mean of (10 - retries), times 10: 100 % when every packet got
/// through at the first try, 0 % when each needed 10 retries or was lost. cflib scores a lost packet
/// as 10 - retries as well, which is 0 with its ARC of 10; here a lost packet scores 0 whatever the
/// ARC, and retries above 10 score 0 instead of going negative.
class LinkQualityMeter {
 public:
  static constexpr std::size_t kWindow = 100;

  void record(bool acked, unsigned retries);
  /// Percent, 0..100; nothing before the first packet.
  std::optional<double> percent() const;
  void reset() { *this = LinkQualityMeter{}; }

 private:
  std::array<std::uint8_t, kWindow> scores_{};
  std::size_t count_ = 0;
  std::size_t next_ = 0;
  unsigned sum_ = 0;
};

}  // namespace pogo::crtp
