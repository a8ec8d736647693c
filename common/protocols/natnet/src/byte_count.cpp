#include "byte_count.hpp"

namespace pogo::natnet::detail {

CountedBody begin_counted_body(WireReader& r, Bitstream v, const char* field) {
  if (!has_byte_counts(v)) return {};
  const auto n = r.read<std::int32_t>(field);
  if (r.failed()) return {};
  if (n < 0) {
    r.fail(proto::Errc::kBadValue, std::string(field) + ": negative byte count " + std::to_string(n));
    return {};
  }
  const auto bytes = static_cast<std::size_t>(n);
  if (bytes > r.remaining()) {
    r.fail(proto::Errc::kTruncated, std::string(field) + ": byte count " + std::to_string(bytes) + " but only " +
                                        std::to_string(r.remaining()) + " bytes left");
    return {};
  }
  return CountedBody{r.offset() + bytes};
}

void end_counted_body(WireReader& r, const CountedBody& body, const char* field) {
  if (r.failed() || !body.end_offset || r.offset() == *body.end_offset) return;
  r.fail(proto::Errc::kBadValue, std::string(field) + ": byte count ends at byte " +
                                     std::to_string(*body.end_offset) + " but the body ends at " +
                                     std::to_string(r.offset()));
}

void skip_counted_body(WireReader& r, const CountedBody& body, const char* field) {
  if (r.failed() || !body.end_offset) return;
  r.skip(*body.end_offset - r.offset(), field);
}

CountedBodyWriter::CountedBodyWriter(WireWriter& w, Bitstream v) : writer_(w) {
  if (!has_byte_counts(v)) return;
  count_offset_ = w.size();
  w.put(std::int32_t{0});
}

void CountedBodyWriter::end() {
  if (!count_offset_) return;
  const std::size_t body = writer_.size() - *count_offset_ - sizeof(std::int32_t);
  writer_.patch(*count_offset_, static_cast<std::int32_t>(body));
  count_offset_.reset();
}

}  // namespace pogo::natnet::detail
