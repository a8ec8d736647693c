#include <algorithm>

#include "pogo/schemas/schemas.hpp"

namespace pogo::schemas {

const TypeSchema* find(std::string_view type_name) {
  const auto schemas = all();
  const auto it = std::find_if(schemas.begin(), schemas.end(),
                               [&](const TypeSchema& s) { return s.type_name == type_name; });
  return it == schemas.end() ? nullptr : &*it;
}

}  // namespace pogo::schemas
