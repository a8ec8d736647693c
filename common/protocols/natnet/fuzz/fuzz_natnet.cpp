// libFuzzer entry point: every decoder, for every bitstream, on the raw input and on the input
// wrapped in a consistent header of each message id (so the payload decoders see it too). A message
// that decodes must re-encode and decode again.
#include <cstdint>
#include <cstdlib>
#include <span>

#include "pogo/natnet/dispatch.hpp"

namespace {

using namespace pogo::natnet;

void require(bool condition) {
  if (!condition) std::abort();
}

template <class T>
void re_encode(const T& value, Bitstream v) {
  const auto bytes = [&] {
    if constexpr (std::is_same_v<T, FrameOfData> || std::is_same_v<T, ModelDef>) {
      return encode(value, v);
    } else {
      return encode(value);
    }
  }();
  require(bytes.ok());
  require(decode_server_message(*bytes, v).ok() || decode_client_message(*bytes).ok());
}

void decode_everything(std::span<const std::uint8_t> d) {
  (void)split_message(d);
  if (const auto c = decode_client_message(d)) std::visit([](const auto& m) { re_encode(m, Bitstream::k4_1); }, *c);
  (void)decode_connect(d);
  (void)decode_model_def_request(d);
  (void)decode_frame_request(d);
  (void)decode_keep_alive(d);
  (void)decode_disconnect(d);
  (void)decode_server_info(d);
  (void)decode_message_string(d);
  (void)decode_unrecognized_request(d);
  for (const Bitstream v : kAllBitstreams) {
    if (const auto s = decode_server_message(d, v)) std::visit([v](const auto& m) { re_encode(m, v); }, *s);
    (void)decode_frame(d, v);
    (void)decode_model_def(d, v);
  }
}

constexpr std::uint16_t kIds[] = {0, 1, 4, 5, 6, 7, 8, 9, 10, 100};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);
  decode_everything(input);
  if (size <= kMaxPayloadBytes) {
    for (const std::uint16_t id : kIds) {
      const auto wrapped = frame_message(static_cast<MessageId>(id), input);
      if (wrapped) decode_everything(*wrapped);
    }
  }
  return 0;
}
