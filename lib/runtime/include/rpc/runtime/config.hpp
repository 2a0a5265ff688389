// Typed YAML configuration with errors that name the file and the key path.
//
//   Config cfg = Config::load("config/robots/humanoid/controller.yaml");
//   double dt  = cfg.get<double>("servo_dt");
//   auto  kp   = cfg.child("tasks.com").get_vector<double>("kp", 3);
//   int   n    = cfg.get_or<int>("num_steps", 4);
//
// Every failure throws ConfigError whose message starts with
// "<file>: <key.path>: " — a malformed file ("<file>: line L, column C: ..."),
// a missing key ("...: missing"), a wrong type ("...: expected double, got
// 'abc'"), a wrong vector size, an unknown key (check_keys). Read config at
// start-up only, never inside a control tick.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace rpc::runtime {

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
  bool has(const std::string& key) const;

  template <class T>
  T get(const std::string& key) const;
  template <class T>
  T get_or(const std::string& key, const T& fallback) const {
    return has(key) ? get<T>(key) : fallback;
  }
  /// A sequence of scalars; `expected_size` > 0 enforces its length.
  template <class T>
  std::vector<T> get_vector(const std::string& key, std::size_t expected_size = 0) const;
  /// A sequence of numbers as an Eigen vector; a scalar is broadcast to
  /// `expected_size` when `allow_scalar` is set.
  Eigen::VectorXd get_eigen(const std::string& key, int expected_size = -1,
                            bool allow_scalar = false) const;
  /// Throws ConfigError naming the first key of this map that is not in
  /// `allowed` (catches typos before anything moves).
  void check_keys(std::initializer_list<const char*> allowed) const;
  /// Keys of this map, in file order.
  std::vector<std::string> keys() const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  /// "<file>: <path.key>: <what>" — for errors raised by the users of Config.
  std::string where(const std::string& key, const std::string& what) const;

 private:
  Config(YAML::Node node, std::string file, std::string path);
  YAML::Node lookup(const std::string& key) const;  // throws "missing"
  YAML::Node find(const std::string& key) const;    // undefined node if absent
  std::string full_path(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace rpc::runtime
