#pragma once
// The usual visitor helper for std::visit over the message variants.

namespace pogo::natnet::detail {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace pogo::natnet::detail
