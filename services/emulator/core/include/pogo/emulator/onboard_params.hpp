#pragma once
// The emulated firmware's param subsystem (param_logic.c, v2), answering as the firmware does:
//   TOC     each param's type byte with its flags: read-only 0x40, core 0x20, extended 0x10 (a persistent param)
//   read    [id, 0, value]; an unknown id [id, ENOENT]
//   write   the firmware's memcpy: the value's bytes (as many as the type has, zeros for a short packet) taken whatever
//           they say, the request echoed unchanged; no bounds, as the firmware has none in its param code (a NaN float
//           is held as NaN). An unknown id [id, ENOENT]; a read-only param: no answer at all.
//   misc    set by name (ENOENT, EINVAL for another type, EACCES for read-only), the extended type (1 for a persistent
//           param, ENOENT otherwise), persistent store, state and clear, the default value (ENOENT for read-only),
//           and the v2 forms of extended type and default value.
// Values are kept as the firmware keeps them, raw bytes of the param's type; value() reads one as a double. Stored
// values (persistent store) live in storage the vehicle keeps across a power cycle (stored(), handed to the next
// boot's constructor, which loads them as the firmware loads its EEPROM's).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pogo/crtp/codec.hpp"
#include "pogo/crtp/toc_cache.hpp"

namespace pogo::emulator {

struct ParamDef {
  std::string group;
  std::string name;
  crtp::VarType type;
  double value = 0.0;  ///< what it reads after boot: its default
  bool read_only = false;
  bool core = false;
  bool persistent = false;
};

/// Stored values by group.name, as raw bytes: what the firmware's storage keeps across a power cycle.
using StoredParams = std::map<std::string, std::vector<std::uint8_t>>;

class OnboardParams {
 public:
  /// Throws std::invalid_argument for a default its type cannot hold or a TOC that checked_toc() refuses (a name too
  /// long or twice). Stored values of names it has, of the right size, are loaded; others are kept but not applied.
  explicit OnboardParams(std::vector<ParamDef> params, StoredParams stored = {});

  std::optional<crtp::Downlink> handle(const crtp::ParamTocInfoRequest&) const;
  std::optional<crtp::Downlink> handle(const crtp::ParamTocItemRequest& m) const;
  std::optional<crtp::Downlink> handle(const crtp::ParamReadRequest& m) const;
  std::optional<crtp::Downlink> handle(const crtp::ParamWriteRequest& m);
  std::optional<crtp::Downlink> handle(const crtp::ParamSetByName& m);
  template <std::uint8_t C>
  std::optional<crtp::Downlink> handle(const crtp::ParamMiscRequest<C>& m);

  /// The current value of a param by group.name (NaN for a float written as NaN); nothing for a name it does not have.
  std::optional<double> value(const std::string& group_dot_name) const;
  bool has(const std::string& group_dot_name) const { return toc_.find(group_dot_name) != nullptr; }
  /// Sets a param from the vehicle's own code; the firmware then tells the client (ParamValueUpdated). Nothing for a
  /// name it does not have or a value its type cannot hold.
  std::optional<crtp::ParamValueUpdated> set_from_vehicle(const std::string& group_dot_name, double value);

  const crtp::Toc& toc() const { return toc_; }
  const StoredParams& stored() const { return stored_; }
  std::uint64_t writes() const { return writes_; }        ///< values taken (write or set by name)
  std::uint64_t refused_writes() const { return refused_; }  ///< to read-only params or unknown ids

 private:
  const ParamDef* def_of(std::uint16_t id) const { return id < defs_.size() ? &defs_[id] : nullptr; }
  std::vector<std::uint8_t> sized(std::uint16_t id, std::vector<std::uint8_t> raw) const;

  std::vector<ParamDef> defs_;
  std::vector<std::vector<std::uint8_t>> values_;
  std::vector<std::vector<std::uint8_t>> defaults_;
  StoredParams stored_;
  crtp::Toc toc_;
  std::uint64_t writes_ = 0;
  std::uint64_t refused_ = 0;
};

}  // namespace pogo::emulator
