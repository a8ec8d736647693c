#include "pogo/emulator/firmware_description.hpp"

#include <set>

#include "pogo/config/param_file.hpp"
#include "pogo/crtp/toc.hpp"

namespace pogo::emulator {
namespace {

using config::ParamError;

struct Where {
  const std::string& file;
  const char* list;
  std::size_t index;
  [[noreturn]] void fail(const std::string& what) const {
    throw ParamError(file + ": " + list + "[" + std::to_string(index) + "]: " + what);
  }
};

std::string scalar_at(const YAML::Node& item, std::size_t i, const Where& at, const char* what) {
  if (!item[i].IsScalar()) at.fail(std::string(what) + " must be a single value");
  return item[i].Scalar();
}

void split_name(const std::string& full, std::string& group, std::string& name, std::set<std::string>& seen, const Where& at) {
  const auto dot = full.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == full.size() || full.find('.', dot + 1) != std::string::npos) {
    at.fail("'" + full + "' is not group.name");
  }
  if (full.size() + 1 > crtp::kTocNameBytes) at.fail("'" + full + "' does not fit a TOC item (group and name with their NULs in 26 bytes)");
  if (!seen.insert(full).second) at.fail("'" + full + "' is listed twice");
  group = full.substr(0, dot);
  name = full.substr(dot + 1);
}

crtp::VarType type_at(const YAML::Node& item, std::size_t i, bool log, const Where& at) {
  const std::string text = scalar_at(item, i, at, "the type");
  const auto t = crtp::var_type_of_name(text);
  if (!t || (log && !crtp::log_var_type(static_cast<std::uint8_t>(*t)))) {
    at.fail("type '" + text + "' is not a " + (log ? "log" : "param") + " type (" +
            (log ? "uint8_t, uint16_t, uint32_t, int8_t, int16_t, int32_t, float, FP16" : "those and uint64_t, int64_t, double") + ")");
  }
  return *t;
}

YAML::Node list_of(const YAML::Node& root, const char* key, const std::string& file) {
  const YAML::Node n = root[key];
  if (!n) throw ParamError(file + ": " + key + ": missing");
  if (!n.IsSequence()) throw ParamError(file + ": " + key + ": must be a list");
  return n;
}

}  // namespace

FirmwareDescription read_firmware_description(const YAML::Node& root, const std::string& file) {
  if (!root.IsMap()) throw ParamError(file + ": must be a mapping with log: and params:");
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key != "log" && key != "params") throw ParamError(file + ": " + key + ": unknown key (log and params are known)");
  }
  FirmwareDescription out;
  std::set<std::string> seen;
  const YAML::Node log = list_of(root, "log", file);
  for (std::size_t i = 0; i < log.size(); ++i) {
    const Where at{file, "log", i};
    const YAML::Node item = log[i];
    if (!item.IsSequence() || item.size() != 2) at.fail("must be [group.name, type]");
    FirmwareLogItem v;
    split_name(scalar_at(item, 0, at, "the name"), v.group, v.name, seen, at);
    v.type = type_at(item, 1, true, at);
    out.log.push_back(std::move(v));
  }
  seen.clear();
  const YAML::Node params = list_of(root, "params", file);
  for (std::size_t i = 0; i < params.size(); ++i) {
    const Where at{file, "params", i};
    const YAML::Node item = params[i];
    if (!item.IsSequence() || item.size() != 4) at.fail("must be [group.name, type, flags, value]");
    FirmwareParamItem p;
    split_name(scalar_at(item, 0, at, "the name"), p.group, p.name, seen, at);
    p.type = type_at(item, 1, false, at);
    for (const char f : scalar_at(item, 2, at, "the flags")) {
      switch (f) {
        case 'r': p.read_only = true; break;
        case 'c': p.core = true; break;
        case 'p': p.persistent = true; break;
        default: at.fail(std::string("flag '") + f + "' does not exist (r read-only, c core, p persistent)");
      }
    }
    const std::string text = scalar_at(item, 3, at, "the value");
    try {
      std::size_t used = 0;
      p.value = std::stod(text, &used);
      if (used != text.size()) throw std::invalid_argument(text);
    } catch (const std::exception&) {
      at.fail("value '" + text + "' is not a number");
    }
    if (auto ok = crtp::encode_var(p.type, p.value, p.full_name()); !ok) at.fail(ok.error().message);
    out.params.push_back(std::move(p));
  }
  if (out.log.size() > 0xFFFF || out.params.size() > 0xFFFF) throw ParamError(file + ": more items than a TOC's 16-bit ids number");
  return out;
}

FirmwareDescription load_firmware_description(const std::filesystem::path& file) {
  const config::ParamFile f = config::ParamFile::load(file, "firmware description");
  return read_firmware_description(f.node(), f.name());
}

}  // namespace pogo::emulator
