#include "pogo/emulator/onboard_params.hpp"

#include <stdexcept>

#include "pogo/emulator/onboard_log.hpp"

namespace pogo::emulator {
namespace {

std::vector<std::uint8_t> with(std::initializer_list<std::uint8_t> head, const std::vector<std::uint8_t>& tail = {}) {
  std::vector<std::uint8_t> out(head);
  out.insert(out.end(), tail.begin(), tail.end());
  return out;
}

}  // namespace

OnboardParams::OnboardParams(std::vector<ParamDef> params, StoredParams stored) : defs_(std::move(params)), stored_(std::move(stored)) {
  std::vector<crtp::TocItem> items;
  for (std::size_t i = 0; i < defs_.size(); ++i) {
    const ParamDef& d = defs_[i];
    const std::string full = d.group + "." + d.name;
    auto bytes = crtp::encode_var(d.type, d.value, full);
    if (!bytes) throw std::invalid_argument("param " + full + ": " + bytes.error().message);
    const auto type = static_cast<std::uint8_t>(crtp::param_kind(d.type) | (d.read_only ? crtp::param_type::kReadOnly : 0) |
                                                (d.core ? crtp::param_type::kCore : 0) |
                                                (d.persistent ? crtp::param_type::kExtended : 0));
    items.push_back(crtp::TocItem{static_cast<std::uint16_t>(i), type, d.group, d.name});
    defaults_.push_back(*bytes);
    const auto kept = stored_.find(full);
    values_.push_back(kept != stored_.end() && kept->second.size() == bytes->size() ? kept->second : *bytes);
  }
  toc_ = checked_toc(crtp::TocKind::kParam, std::move(items));
}

std::vector<std::uint8_t> OnboardParams::sized(std::uint16_t id, std::vector<std::uint8_t> raw) const {
  raw.resize(crtp::var_size(defs_[id].type), 0);  // the firmware copies its type's size from the packet
  return raw;
}

std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamTocInfoRequest&) const {
  return crtp::ParamTocInfo{static_cast<std::uint16_t>(toc_.items.size()), toc_.crc};
}

std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamTocItemRequest& m) const {
  const crtp::TocItem* item = toc_.by_id(m.id);
  return crtp::ParamTocItem{item != nullptr ? std::optional<crtp::TocItem>(*item) : std::nullopt};
}

std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamReadRequest& m) const {
  if (def_of(m.id) == nullptr) return crtp::ParamReadReply{m.id, crtp::errc::kNoEntry, {}};
  return crtp::ParamReadReply{m.id, crtp::errc::kOk, values_[m.id]};
}

std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamWriteRequest& m) {
  const ParamDef* d = def_of(m.id);
  if (d == nullptr) return crtp::ParamWriteReply{m.id, {crtp::errc::kNoEntry}};
  if (d->read_only) {
    ++refused_;
    return std::nullopt;
  }
  values_[m.id] = sized(m.id, m.value);
  ++writes_;
  return crtp::ParamWriteReply{m.id, m.value};
}

std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamSetByName& m) {
  const crtp::TocItem* item = toc_.find(m.group + "." + m.name);
  if (item == nullptr) return crtp::ParamSetByNameReply{m.group, m.name, crtp::errc::kNoEntry};
  constexpr std::uint8_t kIgnored = crtp::param_type::kCore | crtp::param_type::kReadOnly | crtp::param_type::kExtended;
  if ((m.type & ~kIgnored) != (item->type & ~kIgnored)) return crtp::ParamSetByNameReply{m.group, m.name, crtp::errc::kInvalid};
  if (defs_[item->id].read_only) {
    ++refused_;
    return crtp::ParamSetByNameReply{m.group, m.name, crtp::errc::kAccess};
  }
  values_[item->id] = sized(item->id, m.value);
  ++writes_;
  return crtp::ParamSetByNameReply{m.group, m.name, crtp::errc::kOk};
}

template <std::uint8_t C>
std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamMiscRequest<C>& m) {
  using Reply = crtp::ParamMiscReply<C>;
  const ParamDef* d = def_of(m.id);
  const Reply no_entry{m.id, {crtp::errc::kNoEntry}};
  if (d == nullptr) return no_entry;
  const std::string full = d->group + "." + d->name;
  if constexpr (C == crtp::kParamGetExtendedType) {
    return d->persistent ? Reply{m.id, {crtp::kParamExtendedPersistent}} : no_entry;
  } else if constexpr (C == crtp::kParamGetExtendedTypeV2) {
    return d->persistent ? Reply{m.id, {crtp::errc::kOk, crtp::kParamExtendedPersistent}} : no_entry;
  } else if constexpr (C == crtp::kParamPersistentStore) {
    stored_[full] = values_[m.id];  // the firmware stores any param asked for, persistent or not
    return Reply{m.id, {crtp::errc::kOk}};
  } else if constexpr (C == crtp::kParamPersistentGetState) {
    const auto kept = stored_.find(full);
    if (kept == stored_.end()) return Reply{m.id, with({0}, defaults_[m.id])};
    std::vector<std::uint8_t> bytes = with({1}, defaults_[m.id]);
    bytes.insert(bytes.end(), kept->second.begin(), kept->second.end());
    return Reply{m.id, bytes};
  } else if constexpr (C == crtp::kParamPersistentClear) {
    return stored_.erase(full) != 0 ? Reply{m.id, {crtp::errc::kOk}} : no_entry;
  } else if constexpr (C == crtp::kParamGetDefaultValue) {
    return d->read_only ? no_entry : Reply{m.id, defaults_[m.id]};
  } else {
    static_assert(C == crtp::kParamGetDefaultValueV2);
    return d->read_only ? no_entry : Reply{m.id, with({crtp::errc::kOk}, defaults_[m.id])};
  }
}

template std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamGetExtendedType&);
template std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamPersistentStore&);
template std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamPersistentGetState&);
template std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamPersistentClear&);
template std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamGetDefaultValue&);
template std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamGetExtendedTypeV2&);
template std::optional<crtp::Downlink> OnboardParams::handle(const crtp::ParamGetDefaultValueV2&);

std::optional<double> OnboardParams::value(const std::string& group_dot_name) const {
  const crtp::TocItem* item = toc_.find(group_dot_name);
  if (item == nullptr) return std::nullopt;
  const auto v = crtp::decode_var(defs_[item->id].type, values_[item->id]);
  if (!v) return std::nullopt;
  return *v;
}

std::optional<crtp::ParamValueUpdated> OnboardParams::set_from_vehicle(const std::string& group_dot_name, double value) {
  const crtp::TocItem* item = toc_.find(group_dot_name);
  if (item == nullptr) return std::nullopt;
  auto b = crtp::encode_var(defs_[item->id].type, value, group_dot_name);
  if (!b) return std::nullopt;
  values_[item->id] = *b;
  return crtp::ParamValueUpdated{item->id, *b};
}

}  // namespace pogo::emulator
