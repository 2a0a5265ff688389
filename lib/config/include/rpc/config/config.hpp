// Typed YAML configuration with errors that name the file and the key path: the one config
// loader of the whole tree (processes, robot files, launch files, the CAN layer).
//
//   Config cfg = Config::load("config/controller/humanoid.yaml");
//   double dt  = cfg.get<double>("servo_dt");
//   auto  kp   = cfg.child("tasks.com").get_vector<double>("kp", 3);
//   int   n    = cfg.get_or<int>("num_steps", 4);
//   auto  cpl  = cfg.get_pairs<std::string>("coupled_joints");   // [[a, b], [c, d]]
//   auto  [lo, hi] = cfg.get_range("limits.q");                  // [min, max], min < max
//   Config m   = motors[i].with_fallback(cfg.child("motor_defaults"));  // defaults for absent keys
//
// Every failure throws ConfigError whose message starts with "<file>: <key.path>: " — a
// malformed file ("<file>: line L, column C: ..."), a missing key ("...: missing"), a wrong
// type ("...: expected a number, got 'abc'"), a wrong list size, an unknown key (check_keys).
// A key found through with_fallback() is reported at its path in the fallback map
// ("motor_defaults.gear_ratio"), so the message points at the line that holds the value.
// Read config at start-up only, never inside a control tick.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rpc::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Config {
 public:
  /// Parses `path`. Throws ConfigError for an unreadable or malformed file.
  static Config load(const std::string& path);
  /// Parses YAML text; `name` stands for the file in error messages.
  static Config from_string(const std::string& yaml, const std::string& name);

  /// Sub-map at a dotted key path ("tasks.com"). Throws when missing or not a map.
  Config child(const std::string& key) const;
  /// Elements of a sequence of maps ("processes"): paths read "processes[2]".
  std::vector<Config> list(const std::string& key) const;
  /// True when the key exists and is not null.
  bool has(const std::string& key) const;
  /// A copy whose lookups of absent keys continue in `defaults` (which must outlive nothing:
  /// it is copied). check_keys() and keys() see this map only.
  Config with_fallback(const Config& defaults) const;

  template <class T>
  T get(const std::string& key) const;
  template <class T>
  T get_or(const std::string& key, const T& fallback) const {
    return has(key) ? get<T>(key) : fallback;
  }
  /// A sequence of scalars; `expected_size` > 0 enforces its length.
  template <class T>
  std::vector<T> get_vector(const std::string& key, std::size_t expected_size = 0) const;
  /// A sequence of two-element sequences ([[a, b], ...]).
  template <class T>
  std::vector<std::pair<T, T>> get_pairs(const std::string& key) const;
  /// [min, max] with min < max.
  std::pair<double, double> get_range(const std::string& key) const;
  /// A sequence of numbers as an Eigen vector; a scalar is broadcast to
  /// `expected_size` when `allow_scalar` is set.
  Eigen::VectorXd get_eigen(const std::string& key, int expected_size = -1,
                            bool allow_scalar = false) const;
  /// A map of scalars ({l_hip_pitch: -0.35, ...}) in file order.
  template <class T>
  std::vector<std::pair<std::string, T>> get_map(const std::string& key) const;
  /// Throws ConfigError naming the first key of this map that is not in
  /// `allowed` (catches typos before anything moves).
  void check_keys(std::initializer_list<const char*> allowed) const;
  void check_keys(const std::vector<std::string>& allowed) const;
  /// Keys of this map, in file order.
  std::vector<std::string> keys() const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  /// "<file>: <path.key>: <what>" — for errors raised by the users of Config.
  std::string where(const std::string& key, const std::string& what) const;
  /// Throws ConfigError(where(key, what)).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  Config(YAML::Node node, std::string file, std::string path);
  /// The node of `key` and the Config that holds it (this one or a fallback); throws "missing".
  std::pair<YAML::Node, const Config*> lookup(const std::string& key) const;
  std::pair<YAML::Node, const Config*> find(const std::string& key) const;
  YAML::Node find_here(const std::string& key) const;  // undefined node if absent
  std::string full_path(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<const Config> fallback_;
};

/// Resolves a path written in a config file: an absolute path as it is; a relative one against
/// the folder of `relative_to_file` when the file exists there, else as written (relative to the
/// working directory: processes run from the repository root).
std::string resolve_path(const std::string& path, const std::string& relative_to_file);

}  // namespace rpc::config
