// The fuzzer's seed inputs in fuzz/corpus/ are valid messages. Run with POGO_NATNET_WRITE_CORPUS=1 to
// (re)write them from the golden images; otherwise this checks the checked-in files still match.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "golden.hpp"
#include "pogo/natnet/dispatch.hpp"

namespace pogo::natnet {
namespace {

std::vector<std::pair<std::string, Bytes>> seeds() {
  std::vector<std::pair<std::string, Bytes>> out;
  for (const Bitstream v : kAllBitstreams) {
    std::string tag = bitstream_name(v);
    tag[1] = '_';
    out.emplace_back("frame_full_" + tag + ".bin", test::golden_full_frame(v));
    out.emplace_back("modeldef_" + tag + ".bin", test::golden_model_def(v));
  }
  out.emplace_back("serverinfo.bin", test::golden_server_info());
  out.emplace_back("connect.bin", test::golden_connect());
  out.emplace_back("request_modeldef.bin", *encode(ModelDefRequest{0x2}));
  out.emplace_back("keepalive.bin", *encode(KeepAlive{}));
  out.emplace_back("messagestring.bin", *encode(MessageString{"Bitstream,4.1"}));
  return out;
}

Bytes read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool decodes_somehow(const Bytes& d) {
  if (decode_client_message(d)) return true;
  for (const Bitstream v : kAllBitstreams) {
    if (decode_server_message(d, v)) return true;
  }
  return false;
}

TEST(FuzzCorpus, SeedsAreValidMessages) {
  const std::filesystem::path dir = POGO_NATNET_CORPUS_DIR;
  const bool write = std::getenv("POGO_NATNET_WRITE_CORPUS") != nullptr;
  for (const auto& [name, bytes] : seeds()) {
    ASSERT_TRUE(decodes_somehow(bytes)) << name;
    if (write) {
      std::filesystem::create_directories(dir);
      std::ofstream(dir / name, std::ios::binary)
          .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }
    EXPECT_EQ(read_file(dir / name), bytes) << name << " is missing or stale";
  }
}

}  // namespace
}  // namespace pogo::natnet
