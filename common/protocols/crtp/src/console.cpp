#include "pogo/crtp/console.hpp"

#include "fields.hpp"

namespace pogo::crtp {

namespace detail {

template <class Io>
void describe(Io& io, ConsoleText& m) {
  io.text(m.text);
}

}  // namespace detail

POGO_CRTP_MESSAGE(ConsoleText);

}  // namespace pogo::crtp
