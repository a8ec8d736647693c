#pragma once
// The int32 byte count that bitstream 4.1 puts before each frame list body and each model description
// body. Older bitstreams have none, and these helpers then do nothing.

#include <optional>

#include "pogo/natnet/version.hpp"
#include "wire_reader.hpp"
#include "wire_writer.hpp"

namespace pogo::natnet::detail {

struct CountedBody {
  std::optional<std::size_t> end_offset;  ///< where the body must end, 4.1 only
};

/// Reads the byte count (4.1) and checks the body fits in what is left.
CountedBody begin_counted_body(WireReader& r, Bitstream v, const char* field);
/// Fails (kBadValue) unless the body just walked is exactly as long as its byte count said.
void end_counted_body(WireReader& r, const CountedBody& body, const char* field);
/// Skips a body by its byte count alone (4.1 only: a description of a type this module does not know).
void skip_counted_body(WireReader& r, const CountedBody& body, const char* field);

/// Writes a placeholder byte count (4.1) and patches it with the body's length in end().
class CountedBodyWriter {
 public:
  CountedBodyWriter(WireWriter& w, Bitstream v);
  void end();

 private:
  WireWriter& writer_;
  std::optional<std::size_t> count_offset_;
};

}  // namespace pogo::natnet::detail
