// The CDR the derived channels are written in, byte for byte: XCDR1 little endian, alignment counted from after the
// 4-byte encapsulation header (Foxglove's reader and every DDS decode it so).
#include <gtest/gtest.h>

#include "pogo/foxglove/cdr_writer.hpp"
#include "pogo/foxglove/msg.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(CdrWriter, AlignsEachPrimitiveToItsSizeFromAfterTheHeader) {
  pogo::foxglove::CdrWriter w;
  w.boolean(true);     // offset 0
  w.u32(7);            // padded to 4
  w.string("ab");      // length 3 at 8, then 'a' 'b' NUL at 12
  w.f64(1.0);          // padded from 15 to 16
  const Bytes expected{0x00, 0x01, 0x00, 0x00,  // header: CDR_LE, options 0
                       0x01, 0x00, 0x00, 0x00, 0x07, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 'a', 'b', 0x00, 0x00,
                       0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf0, 0x3f};
  EXPECT_EQ(w.bytes(), expected);
}

TEST(CdrWriter, TheGeneratedLogEncoderFollowsTheSchemasFieldOrder) {
  pogo::foxglove::msg::Log log;
  log.timestamp = {5, 6};
  log.level = pogo::foxglove::msg::LogLevel::kWarning;
  log.message = "hi";
  log.name = "";
  log.file = "f";
  log.line = 9;
  const Bytes expected{0x00, 0x01, 0x00, 0x00, 5, 0, 0, 0, 6, 0, 0, 0, 3, 0, 0, 0,  // sec, nsec, level WARNING = 3
                       3, 0, 0, 0, 'h', 'i', 0, 0,                                  // message
                       1, 0, 0, 0, 0, 0, 0, 0,                                      // name: NUL only, padded
                       2, 0, 0, 0, 'f', 0, 0, 0,                                    // file
                       9, 0, 0, 0};                                                 // line
  EXPECT_EQ(pogo::foxglove::msg::encode(log), expected);
  EXPECT_EQ(pogo::foxglove::msg::kLogSchema.name, "foxglove::Log");
}

TEST(CdrWriter, SchemaTextsAreSelfContainedAndNameFoxglovesTypes) {
  const auto& s = pogo::foxglove::msg::kSceneUpdateSchema;
  EXPECT_EQ(s.name, "foxglove::SceneUpdate");
  EXPECT_EQ(s.idl_text.find("#include"), std::string_view::npos);
  for (const auto* type : {"struct SceneEntity ", "struct Time ", "struct Color ", "enum LineType ", "struct SceneUpdate "}) {
    EXPECT_NE(s.idl_text.find(type), std::string_view::npos) << type;
  }
  // Each type once, however many files include it.
  const auto first = s.idl_text.find("struct Time ");
  EXPECT_EQ(s.idl_text.find("struct Time ", first + 1), std::string_view::npos);
  EXPECT_EQ(pogo::foxglove::msg::kFrameTransformsSchema.name, "foxglove::FrameTransforms");
}

}  // namespace
