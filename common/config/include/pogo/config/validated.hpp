#pragma once
// For constructors' member initialisers: a parameter set checked (its validate() throws on a bad value) before
// any member is built from it, so a core refuses bad parameters with their own message instead of failing later.

namespace pogo::config {

template <class Params>
const Params& validated(const Params& p) {
  p.validate();
  return p;
}

}  // namespace pogo::config
