#include "golden.hpp"

namespace pogo::natnet::test {

Bytes Golden::message(MessageId id) const {
  proto::ByteWriter out;
  out.le(static_cast<std::uint16_t>(id)).le(static_cast<std::uint16_t>(w_.size())).bytes(w_.data());
  return out.take();
}

namespace {

void rigid_body_7(Golden& g) {
  g.i32(7).floats({0.5f, 1.25f, -0.75f}).floats({0.0f, 0.6f, 0.0f, 0.8f}).f32(0.001f).i16(1);
}
void rigid_body_9(Golden& g) {
  g.i32(9).floats({1.0f, 2.0f, 3.0f}).floats({0.0f, 0.0f, 0.0f, 1.0f}).f32(0.0f).i16(0);
}

/// 4.1 puts a byte count after a list count.
void byte_count(Golden& g, Bitstream v, std::int32_t bytes) {
  if (has_byte_counts(v)) g.i32(bytes);
}

void suffix(Golden& g, Bitstream v) {
  g.u32(0x01020304).u32(5).f64(12.5).u64(1000).u64(2000).u64(3000);
  if (has_precision_timestamp(v)) g.u32(1'700'000'000).u32(0x80000000u);
  g.i16(1).i32(0);  // params: recording; end of data
}

}  // namespace

Bytes golden_full_frame(Bitstream v) {
  Golden g;
  g.i32(1234);                                            // frame number
  g.i32(1);                                               // marker sets
  byte_count(g, v, 31);                                   // "ms\0" 3 + count 4 + 2 x 12
  g.str("ms").i32(2).floats({1, 2, 3}).floats({4, 5, 6});
  g.i32(1);                                               // unlabeled markers
  byte_count(g, v, 12);
  g.floats({7, 8, 9});
  g.i32(2);                                               // rigid bodies
  byte_count(g, v, 76);                                   // 2 x 38
  rigid_body_7(g);
  rigid_body_9(g);
  g.i32(1);                                               // skeletons
  byte_count(g, v, 46);                                   // id 4 + count 4 + 38
  g.i32(3).i32(1);
  rigid_body_9(g);
  if (has_assets(v)) {
    g.i32(1);                                             // assets
    byte_count(g, v, 76);                                 // id 4 + 4 + 38 + 4 + 26
    g.i32(5).i32(1);
    rigid_body_9(g);
    g.i32(1).i32(11).floats({1, 1, 1}).f32(0.01f).i16(0).f32(0.0002f);  // asset marker
  }
  g.i32(2);                                               // labeled markers
  byte_count(g, v, 52);                                   // 2 x 26
  g.i32(0x00050001).floats({0.1f, 0.2f, 0.3f}).f32(0.014f).i16(0x08).f32(0.0003f);
  g.i32(0x00050002).floats({0.4f, 0.5f, 0.6f}).f32(0.014f).i16(0x01).f32(0.0f);
  g.i32(1);                                               // force plates
  byte_count(g, v, 28);                                   // id 4 + 4 + (4 + 3 x 4) + (4 + 0)
  g.i32(1).i32(2).i32(3).floats({10, 20, 30}).i32(0);
  g.i32(1);                                               // devices
  byte_count(g, v, 16);                                   // id 4 + 4 + (4 + 4)
  g.i32(2).i32(1).i32(1).f32(3.3f);
  suffix(g, v);
  return g.message(MessageId::kFrameOfData);
}

Bytes golden_rigid_body_frame(Bitstream v) {
  Golden g;
  g.i32(1234);
  g.i32(0);
  byte_count(g, v, 0);  // marker sets
  g.i32(0);
  byte_count(g, v, 0);  // unlabeled markers
  g.i32(2);
  byte_count(g, v, 76);
  rigid_body_7(g);
  rigid_body_9(g);
  g.i32(0);
  byte_count(g, v, 0);  // skeletons
  if (has_assets(v)) {
    g.i32(0);
    byte_count(g, v, 0);
  }
  g.i32(0);
  byte_count(g, v, 0);  // labeled markers
  g.i32(0);
  byte_count(g, v, 0);  // force plates
  g.i32(0);
  byte_count(g, v, 0);  // devices
  suffix(g, v);
  return g.message(MessageId::kFrameOfData);
}

Bytes golden_model_def(Bitstream v) {
  const bool names = has_marker_names_in_descriptions(v);
  Golden g;
  g.i32(has_byte_counts(v) ? 8 : 6);  // descriptions

  g.i32(0);  // marker set: "all\0" 4 + count 4 + "m1\0" 3 + "m2\0" 3 = 14
  byte_count(g, v, 14);
  g.str("all").i32(2).str("m1").str("m2");

  g.i32(1);  // rigid body: "drone\0" 6 + 4 + 4 + 12 + 4 + 2 x 12 + 2 x 4 (+ "a\0" "b\0" 4) = 62 (66)
  byte_count(g, v, names ? 66 : 62);
  g.str("drone").i32(1).i32(-1).floats({0.0f, 0.1f, 0.0f}).i32(2);
  g.floats({0.01f, 0.0f, 0.0f}).floats({-0.01f, 0.0f, 0.02f});  // marker offsets
  g.i32(0).i32(17);                                              // active labels
  if (names) g.str("a").str("b");

  g.i32(2);  // skeleton: "sk\0" 3 + id 4 + count 4 + bone ("b\0" 2 + 4 + 4 + 12 + 4) = 37
  byte_count(g, v, 37);
  g.str("sk").i32(2).i32(1);
  g.str("b").i32(1).i32(-1).floats({0, 0, 0}).i32(0);

  g.i32(3);  // force plate: id 4 + "fp\0" 3 + 161 x 4 + type 4 + data type 4 + count 4 + "Fz\0" 3 = 666
  byte_count(g, v, 666);
  g.i32(1).str("fp");
  for (int i = 0; i < 161; ++i) g.f32(static_cast<float>(i));  // width, length, origin, 12x12, corners
  g.i32(1).i32(2).i32(1).str("Fz");

  g.i32(4);  // device: id 4 + "dev\0" 4 + "s\0" 2 + type 4 + data type 4 + count 4 + "c\0" 2 = 24
  byte_count(g, v, 24);
  g.i32(3).str("dev").str("s").i32(1).i32(2).i32(1).str("c");

  g.i32(5);  // camera: "cam\0" 4 + 12 + 16 = 32
  byte_count(g, v, 32);
  g.str("cam").floats({1, 2, 3}).floats({0, 0, 0, 1});

  if (has_byte_counts(v)) {
    g.i32(6);  // asset: "a\0" 2 + type 4 + id 4 + bones 4 + bone 26 + markers 4 + ("mk\0" 3 + 4 + 12 + 4 + 2) = 69
    g.i32(69);
    g.str("a").i32(1).i32(4).i32(1);
    g.str("b").i32(1).i32(-1).floats({0, 0, 0}).i32(0);
    g.i32(1).str("mk").i32(1).floats({0, 0, 0}).f32(0.01f).i16(0);

    g.i32(42);  // a type from a later bitstream, stepped over by its size
    g.i32(3).raw({1, 2, 3});
  }
  return g.message(MessageId::kModelDef);
}

Bytes golden_server_info() {
  Golden g;
  g.str("Motive").zeros(256 - 7);      // char name[256]
  g.raw({3, 1, 0, 0});                 // app version
  g.raw({4, 1, 0, 0});                 // NatNet version
  g.u64(10'000'000);                   // clock frequency
  g.u16(1511);                         // data port
  g.u8(0);                             // not multicast
  g.raw({239, 255, 42, 99});           // group
  return g.message(MessageId::kServerInfo);
}

Bytes golden_connect() {
  Golden g;
  g.str("PogoDrone").zeros(256 - 10);  // char name[256]
  g.raw({0, 0, 0, 0});                 // app version
  g.raw({0, 0, 0, 0});                 // NatNet version
  g.u8(0);                             // subscribed data only
  g.raw({4, 1, 0, 0});                 // requested bitstream
  g.zeros(4);                          // padding, as the C++ SDK sends it
  return g.message(MessageId::kConnect);
}

}  // namespace pogo::natnet::test
