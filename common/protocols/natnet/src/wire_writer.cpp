#include "wire_writer.hpp"

#include <algorithm>

namespace pogo::natnet::detail {

void WireWriter::vec3(const Vec3& v) {
  put(v.x);
  put(v.y);
  put(v.z);
}

void WireWriter::quat(const Quat& q) {
  put(q.x);
  put(q.y);
  put(q.z);
  put(q.w);
}

void WireWriter::cstring(std::string_view s, const char* field, std::size_t max_len) {
  if (s.size() > max_len) {
    fail(proto::Errc::kOutOfRange,
         std::string(field) + ": " + std::to_string(s.size()) + " characters, at most " + std::to_string(max_len));
  } else if (s.find('\0') != std::string_view::npos) {
    fail(proto::Errc::kBadValue, std::string(field) + ": holds a NUL");
  }
  writer_.cstring(s);
}

void WireWriter::fixed_string(std::string_view s, std::size_t size, const char* field) {
  const std::size_t before = writer_.size();
  cstring(s, field, size - 1);
  const std::size_t written = writer_.size() - before;
  if (written < size) writer_.zeros(size - written);
}

void WireWriter::count(std::size_t n, std::size_t max_count, const char* field) {
  if (n > max_count) {
    fail(proto::Errc::kOversized,
         std::string(field) + ": " + std::to_string(n) + " items, at most " + std::to_string(max_count));
  }
  put(static_cast<std::int32_t>(std::min<std::size_t>(n, max_count)));
}

void WireWriter::fail(proto::Errc code, std::string message) {
  if (!error_) error_ = proto::make_error(code, "natnet: " + std::move(message));
}

proto::Result<Bytes> WireWriter::finish(MessageId id) const {
  if (error_) return *error_;
  return frame_message(id, writer_.data());
}

}  // namespace pogo::natnet::detail
