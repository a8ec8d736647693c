#include "pogo/config/param_file.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pogo::config {

namespace {
std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

Section::Section(YAML::Node node, std::string file, std::string prefix)
    : node_(std::move(node)),
      file_(std::move(file)),
      prefix_(std::move(prefix)),
      read_(std::make_shared<std::set<std::string>>()) {
  if (!node_.IsMap()) {
    throw ParamError(file_ + ": " + (prefix_.empty() ? std::string("the file") : "key '" + prefix_ + "'") +
                     " must be a mapping of keys to values");
  }
}

std::string Section::full(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void Section::fail(std::string_view key, std::string_view what) const {
  throw ParamError(file_ + ": key '" + full(key) + "': " + std::string(what));
}

YAML::Node Section::require(std::string_view key) {
  const std::string k(key);
  YAML::Node n = node_[k];
  if (!n.IsDefined() || n.IsNull()) fail(key, "missing");
  read_->insert(k);
  return n;
}

double Section::scalar(std::string_view key, const YAML::Node& n) {
  if (!n.IsScalar()) fail(key, "must be a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(key, "must be finite, got " + n.Scalar());
  return v;
}

double Section::finite(std::string_view key) { return scalar(key, require(key)); }

double Section::nonneg(std::string_view key) {
  const double v = finite(key);
  if (v < 0.0) fail(key, "must not be negative, got " + format_number(v));
  return v;
}

double Section::positive(std::string_view key) {
  const double v = finite(key);
  if (v <= 0.0) fail(key, "must be positive, got " + format_number(v));
  return v;
}

double Section::in_range(std::string_view key, double lo, double hi) {
  const double v = finite(key);
  if (v < lo || v > hi) {
    fail(key, "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " + format_number(v));
  }
  return v;
}

int Section::integer_in_range(std::string_view key, int lo, int hi) {
  const double v = in_range(key, lo, hi);
  if (v != std::floor(v)) fail(key, "must be a whole number, got " + format_number(v));
  return static_cast<int>(v);
}

std::vector<int> Section::distinct_integers_in_range(std::string_view key, int lo, int hi) {
  const YAML::Node n = require(key);
  const std::string expected = "must be a non-empty list of distinct whole numbers in [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "]";
  if (!n.IsSequence() || n.size() == 0) fail(key, expected);
  std::vector<int> out;
  for (const auto& item : n) {
    const double v = scalar(key, item);
    if (v != std::floor(v) || v < lo || v > hi) fail(key, expected + ", got " + format_number(v));
    const int i = static_cast<int>(v);
    if (std::find(out.begin(), out.end(), i) != out.end()) fail(key, expected + ", got " + std::to_string(i) + " twice");
    out.push_back(i);
  }
  return out;
}

Eigen::VectorXd Section::numbers(std::string_view key, int count) {
  const YAML::Node n = require(key);
  if (!n.IsSequence() || n.size() != static_cast<std::size_t>(count)) fail(key, "must be a list of " + std::to_string(count) + " numbers");
  Eigen::VectorXd out(count);
  for (int i = 0; i < count; ++i) out[i] = scalar(key, n[static_cast<std::size_t>(i)]);
  return out;
}

Eigen::Vector3d Section::vec3(std::string_view key) { return numbers(key, 3); }

Eigen::Vector2d Section::vec2(std::string_view key) { return numbers(key, 2); }

Eigen::Vector3d Section::vec3_positive(std::string_view key) {
  const Eigen::Vector3d v = vec3(key);
  if ((v.array() <= 0.0).any()) fail(key, "every element must be positive");
  return v;
}

Eigen::Vector3d Section::vec3_nonneg(std::string_view key) {
  const Eigen::Vector3d v = vec3(key);
  if ((v.array() < 0.0).any()) fail(key, "every element must not be negative");
  return v;
}

std::string Section::choice(std::string_view key, const std::vector<std::string>& allowed) {
  const YAML::Node n = require(key);
  if (!n.IsScalar()) fail(key, "must be a word");
  const std::string v = n.Scalar();
  for (const auto& a : allowed) {
    if (a == v) return v;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "must be one of " + list + ", got '" + v + "'");
}

bool Section::boolean(std::string_view key) { return choice(key, {"true", "false"}) == "true"; }

std::vector<std::string> Section::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

Section Section::section(std::string_view key) {
  const YAML::Node n = require(key);
  if (!n.IsMap()) fail(key, "must be a mapping of keys to values");
  return Section(n, file_, full(key));
}

std::vector<Section> Section::sections(std::string_view key) {
  const YAML::Node n = require(key);
  if (!n.IsSequence() || n.size() == 0) fail(key, "must be a non-empty list");
  return sections_or_none(key);
}

std::vector<Section> Section::sections_or_none(std::string_view key) {
  const YAML::Node n = require(key);
  if (!n.IsSequence()) fail(key, "must be a list ([] for none)");
  std::vector<Section> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string name = full(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw ParamError(file_ + ": key '" + name + "': must be a mapping of keys to values");
    out.emplace_back(n[i], file_, name);
  }
  return out;
}

std::vector<std::string> Section::words(std::string_view key) {
  return word_list(key, true, "must be a list of words ([] for none)");
}

std::vector<std::string> Section::nonempty_words(std::string_view key, std::string_view what) {
  return word_list(key, false, what);
}

std::vector<std::string> Section::word_list(std::string_view key, bool allow_empty, std::string_view what) {
  const YAML::Node n = require(key);
  if (!n.IsSequence() || (!allow_empty && n.size() == 0)) fail(key, what);
  std::vector<std::string> out;
  for (const auto& item : n) {
    if (!item.IsScalar() || item.Scalar().empty()) fail(key, what);
    out.push_back(item.Scalar());
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> Section::scalar_map(std::string_view key) {
  const YAML::Node n = require(key);
  if (!n.IsMap()) fail(key, "must be a mapping of names to values");
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    if (!kv.second.IsScalar()) throw ParamError(file_ + ": key '" + full(key) + "." + name + "': must be a single value");
    out.emplace_back(name, kv.second.Scalar());
  }
  return out;
}

Section Section::renamed(std::string prefix) const {
  Section out = *this;
  out.prefix_ = std::move(prefix);
  return out;
}

bool Section::has(std::string_view key) const {
  const YAML::Node n = node_[std::string(key)];
  return n.IsDefined() && !n.IsNull();
}

std::string Section::word(std::string_view key) {
  const YAML::Node n = require(key);
  if (!n.IsScalar() || n.Scalar().empty()) fail(key, "must be a word");
  return n.Scalar();
}

std::optional<std::string> Section::optional_word(std::string_view key) {
  if (!has(key)) return std::nullopt;
  return word(key);
}

void Section::finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (!read_->count(k)) throw ParamError(file_ + ": key '" + full(k) + "': unknown key");
  }
}

ParamFile ParamFile::load(const std::filesystem::path& path, std::string_view what_sv) {
  const std::string what(what_sv);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ParamError(path.string() + ": is a folder, not a " + what);
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw ParamError(path.string() + ": not a regular file");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    throw ParamError(path.string() + ": cannot open the " + what);
  } catch (const YAML::Exception& e) {
    throw ParamError(path.string() + ": not valid YAML: " + e.what());
  } catch (const std::exception& e) {  // the stream itself failed (yaml-cpp lets std::ios errors through)
    throw ParamError(path.string() + ": cannot read the " + what + ": " + e.what());
  }
  return ParamFile(root, path.string());
}

ParamFile ParamFile::from_string(std::string_view yaml, std::string name) {
  try {
    return ParamFile(YAML::Load(std::string(yaml)), std::move(name));
  } catch (const YAML::Exception& e) {
    throw ParamError(name + ": not valid YAML: " + e.what());
  }
}

void ParamFile::set(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ParamError("parameter override '" + std::string(assignment) + "' must look like KEY=VALUE");
  }
  const std::string key(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  // Walk with copies of the handles: yaml-cpp nodes are references into the tree, so assigning
  // through the last handle edits root_ itself.
  std::vector<YAML::Node> path{root_};
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    YAML::Node parent = path.back();
    if (!parent.IsMap() || !parent[part].IsDefined()) {
      throw ParamError(name_ + ": key '" + key + "': unknown key (overrides may only change existing keys)");
    }
    path.push_back(parent[part]);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ParamError(name_ + ": key '" + key + "': cannot parse override value '" + value + "'");
  }
  path.back() = parsed;
}

void ParamFile::set_all(const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) set(a);
}

Section ParamFile::root() const { return Section(root_, name_, ""); }

}  // namespace pogo::config
