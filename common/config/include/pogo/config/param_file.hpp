#pragma once
// Validated access to YAML parameter files.
//
// Every value is read through a Section, which knows the file name and the dotted key path, so an
// error always names both ("deploy/params/x.yaml: key 'pogo.spring_k_npm': must be positive, got -3").
// Sections remember which keys were read; finish() turns any key left unread into an "unknown key"
// error, so a typo in a parameter file never silently falls back to a default.

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
#include <yaml-cpp/yaml.h>

namespace pogo::config {

class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Section {
 public:
  Section(YAML::Node node, std::string file, std::string prefix);

  double finite(std::string_view key);
  double nonneg(std::string_view key);
  double positive(std::string_view key);
  double in_range(std::string_view key, double lo, double hi);
  int integer_in_range(std::string_view key, int lo, int hi);
  /// A non-empty list of distinct whole numbers, each in [lo, hi].
  std::vector<int> distinct_integers_in_range(std::string_view key, int lo, int hi);
  Eigen::Vector3d vec3(std::string_view key);
  Eigen::Vector2d vec2(std::string_view key);
  Eigen::Vector3d vec3_positive(std::string_view key);
  Eigen::Vector3d vec3_nonneg(std::string_view key);
  std::string choice(std::string_view key, const std::vector<std::string>& allowed);
  /// true or false.
  bool boolean(std::string_view key);
  Section section(std::string_view key);
  /// A non-empty list of mappings, each read as its own Section named key[i].
  std::vector<Section> sections(std::string_view key);
  /// A required list of mappings that may be empty ([]).
  std::vector<Section> sections_or_none(std::string_view key);
  /// A required non-empty string.
  std::string word(std::string_view key);
  /// An optional word: nullopt when the key is absent.
  std::optional<std::string> optional_word(std::string_view key);
  /// A required list of non-empty strings; it may be empty ([]).
  std::vector<std::string> words(std::string_view key);
  /// A required non-empty list of non-empty strings; `what` is the error for anything else.
  std::vector<std::string> nonempty_words(std::string_view key, std::string_view what);
  /// A mapping of names to single values (strings as written), in the file's order.
  std::vector<std::pair<std::string, std::string>> scalar_map(std::string_view key);
  /// The same section under another name in error messages (a list item known by its name, not its index); it
  /// shares the record of keys read.
  Section renamed(std::string prefix) const;
  bool has(std::string_view key) const;
  /// The keys of this section, in the file's order (a mapping whose keys are names the file chooses: hosts:).
  std::vector<std::string> keys() const;

  /// Throws ParamError naming the first key of this section that nobody read.
  void finish() const;

  [[noreturn]] void fail(std::string_view key, std::string_view what) const;

 private:
  YAML::Node require(std::string_view key);
  Eigen::VectorXd numbers(std::string_view key, int count);
  std::vector<std::string> word_list(std::string_view key, bool allow_empty, std::string_view what);
  double scalar(std::string_view key, const YAML::Node& n);
  std::string full(std::string_view key) const;

  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::shared_ptr<std::set<std::string>> read_;
};

/// A parameter file loaded into memory, with command-line overrides applied before validation.
class ParamFile {
 public:
  /// `what` names the kind of file in the errors (a launch file reads its YAML here too).
  static ParamFile load(const std::filesystem::path& path, std::string_view what = "parameter file");
  static ParamFile from_string(std::string_view yaml, std::string name);

  /// Applies "a.b.c=VALUE". The key must already exist in the file; VALUE is parsed as YAML.
  void set(std::string_view assignment);
  void set_all(const std::vector<std::string>& assignments);

  Section root() const;
  const std::string& name() const { return name_; }
  /// The parsed tree, overrides applied, for loaders that walk it themselves.
  const YAML::Node& node() const { return root_; }

 private:
  ParamFile(YAML::Node root, std::string name) : root_(std::move(root)), name_(std::move(name)) {}
  YAML::Node root_;
  std::string name_;
};

}  // namespace pogo::config
