#include "pogo/vrpn/framer.hpp"

namespace pogo::vrpn {

namespace {
// Shifting the buffer down costs a copy; doing it only once the dead prefix dominates keeps feeding
// one byte at a time linear.
constexpr std::size_t kCompactAfterBytes = 4096;
}  // namespace

void Framer::feed(std::span<const std::uint8_t> chunk) {
  if (error_) return;
  buf_.insert(buf_.end(), chunk.begin(), chunk.end());
}

Result<std::optional<Message>> Framer::next() {
  if (error_) return *error_;
  const std::span<const std::uint8_t> pending = std::span<const std::uint8_t>(buf_).subspan(start_);
  if (pending.size() < kHeaderSize) return std::optional<Message>{};
  // The header is checked as soon as it is complete, so an absurd length fails at once instead of
  // waiting for bytes that will never come.
  const auto header = decode_header(pending, max_message_bytes_);
  if (!header) {
    error_ = header.error();
    return *error_;
  }
  const std::size_t size = header->wire_bytes();
  if (pending.size() < size) return std::optional<Message>{};
  auto message = decode_message(pending.first(size), max_message_bytes_);
  if (!message) {
    error_ = message.error();
    return *error_;
  }
  start_ += size;
  if (start_ == buf_.size()) {
    buf_.clear();
    start_ = 0;
  } else if (start_ >= kCompactAfterBytes && start_ * 2 >= buf_.size()) {
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  return std::optional<Message>(std::move(*message));
}

}  // namespace pogo::vrpn
