#include "rpc/config/config.hpp"

#include <sys/stat.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace rpc::config {
namespace {

template <class T>
const char* type_name();
template <>
const char* type_name<double>() { return "a number"; }
template <>
const char* type_name<float>() { return "a number"; }
template <>
const char* type_name<int>() { return "an integer"; }
template <>
const char* type_name<int64_t>() { return "an integer"; }
template <>
const char* type_name<bool>() { return "true or false"; }
template <>
const char* type_name<std::string>() { return "a string"; }

std::string describe_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", x);
  return buf;
}

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "null";
}

std::vector<std::string> split_dots(const std::string& key) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : key) {
    if (c == '.') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  parts.push_back(cur);
  return parts;
}

template <class T>
bool convert_scalar(const YAML::Node& n, T& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<T>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return true;
}

}  // namespace

Config::Config(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

Config Config::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return from_string(ss.str(), path);
}

Config Config::from_string(const std::string& yaml, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(name + ": line " + std::to_string(e.mark.line + 1) + ", column " +
                      std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(name + ": top level must be a map of keys, got " + describe(root));
  return Config(root, name, "");
}

std::string Config::full_path(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

std::string Config::where(const std::string& key, const std::string& what) const {
  const std::string p = full_path(key);
  return file_ + ": " + (p.empty() ? std::string("(top level)") : p) + ": " + what;
}

YAML::Node Config::find_here(const std::string& key) const {
  // YAML::Node assignment rebinds in yaml-cpp; walk with fresh nodes.
  std::vector<YAML::Node> chain{node_};
  for (const auto& part : split_dots(key)) {
    const YAML::Node& cur = chain.back();
    if (!cur.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    YAML::Node next = cur[part];
    if (!next.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    chain.push_back(next);
  }
  return chain.back();
}

std::pair<YAML::Node, const Config*> Config::find(const std::string& key) const {
  YAML::Node n = find_here(key);
  if (n.IsDefined() && !n.IsNull()) return {n, this};
  if (fallback_) {
    auto f = fallback_->find(key);
    if (f.first.IsDefined() && !f.first.IsNull()) return f;
  }
  return {n, this};
}

std::pair<YAML::Node, const Config*> Config::lookup(const std::string& key) const {
  auto f = find(key);
  if (!f.first.IsDefined()) throw ConfigError(where(key, "missing"));
  return f;
}

bool Config::has(const std::string& key) const {
  YAML::Node n = find(key).first;
  return n.IsDefined() && !n.IsNull();
}

Config Config::with_fallback(const Config& defaults) const {
  Config c = *this;
  c.fallback_ = std::make_shared<const Config>(defaults);
  return c;
}

void Config::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(where(key, what));
}

Config Config::child(const std::string& key) const {
  auto [n, owner] = lookup(key);
  if (!n.IsMap()) throw ConfigError(owner->where(key, "expected a map, got " + describe(n)));
  return Config(n, owner->file_, owner->full_path(key));
}

std::vector<Config> Config::list(const std::string& key) const {
  auto [n, owner] = lookup(key);
  if (!n.IsSequence()) throw ConfigError(owner->where(key, "expected a list, got " + describe(n)));
  std::vector<Config> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = owner->full_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw ConfigError(owner->file_ + ": " + p + ": expected a map, got " + describe(n[i]));
    out.push_back(Config(n[i], owner->file_, p));
  }
  return out;
}

template <class T>
T Config::get(const std::string& key) const {
  auto [n, owner] = lookup(key);
  T out{};
  if (!convert_scalar(n, out)) {
    throw ConfigError(owner->where(key, std::string("expected ") + type_name<T>() + ", got " + describe(n)));
  }
  return out;
}

template <class T>
std::vector<T> Config::get_vector(const std::string& key, std::size_t expected_size) const {
  auto [n, owner] = lookup(key);
  if (!n.IsSequence()) throw ConfigError(owner->where(key, "expected a list, got " + describe(n)));
  if (expected_size > 0 && n.size() != expected_size) {
    throw ConfigError(owner->where(key, "expected " + std::to_string(expected_size) + " values, got " +
                                            std::to_string(n.size())));
  }
  std::vector<T> out(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!convert_scalar(n[i], out[i])) {
      throw ConfigError(owner->where(key + "[" + std::to_string(i) + "]",
                                     std::string("expected ") + type_name<T>() + ", got " + describe(n[i])));
    }
  }
  return out;
}

template <class T>
std::vector<std::pair<T, T>> Config::get_pairs(const std::string& key) const {
  auto [n, owner] = lookup(key);
  if (!n.IsSequence()) throw ConfigError(owner->where(key, "expected a list of [a, b] pairs, got " + describe(n)));
  std::vector<std::pair<T, T>> out(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence() || n[i].size() != 2) {
      throw ConfigError(owner->where(k, "expected a pair [a, b], got " + describe(n[i])));
    }
    if (!convert_scalar(n[i][0], out[i].first) || !convert_scalar(n[i][1], out[i].second)) {
      throw ConfigError(owner->where(k, std::string("expected two values of ") + type_name<T>()));
    }
  }
  return out;
}

std::pair<double, double> Config::get_range(const std::string& key) const {
  const auto v = get_vector<double>(key, 2);
  if (!(v[0] < v[1])) fail(key, "expected [min, max] with min < max, got [" + describe_number(v[0]) + ", " + describe_number(v[1]) + "]");
  return {v[0], v[1]};
}

template <class T>
std::vector<std::pair<std::string, T>> Config::get_map(const std::string& key) const {
  auto [n, owner] = lookup(key);
  if (!n.IsMap()) throw ConfigError(owner->where(key, "expected a map, got " + describe(n)));
  std::vector<std::pair<std::string, T>> out;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    T v{};
    if (!convert_scalar(it->second, v)) {
      throw ConfigError(owner->where(key + "." + k, std::string("expected ") + type_name<T>() + ", got " +
                                                       describe(it->second)));
    }
    out.emplace_back(k, v);
  }
  return out;
}

Eigen::VectorXd Config::get_eigen(const std::string& key, int expected_size, bool allow_scalar) const {
  YAML::Node n = lookup(key).first;
  if (allow_scalar && n.IsScalar() && expected_size > 0) {
    return Eigen::VectorXd::Constant(expected_size, get<double>(key));
  }
  const auto v = get_vector<double>(key, expected_size > 0 ? static_cast<std::size_t>(expected_size) : 0);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

void Config::check_keys(std::initializer_list<const char*> allowed) const {
  check_keys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void Config::check_keys(const std::vector<std::string>& allowed) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || k == a;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      throw ConfigError(where(k, "unknown key (allowed: " + list + ")"));
    }
  }
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.as<std::string>());
  return out;
}

template double Config::get<double>(const std::string&) const;
template float Config::get<float>(const std::string&) const;
template int Config::get<int>(const std::string&) const;
template int64_t Config::get<int64_t>(const std::string&) const;
template bool Config::get<bool>(const std::string&) const;
template std::string Config::get<std::string>(const std::string&) const;
template std::vector<double> Config::get_vector<double>(const std::string&, std::size_t) const;
template std::vector<int> Config::get_vector<int>(const std::string&, std::size_t) const;
template std::vector<std::string> Config::get_vector<std::string>(const std::string&, std::size_t) const;
template std::vector<std::pair<std::string, std::string>> Config::get_pairs<std::string>(const std::string&) const;
template std::vector<std::pair<double, double>> Config::get_pairs<double>(const std::string&) const;
template std::vector<std::pair<std::string, double>> Config::get_map<double>(const std::string&) const;
template std::vector<std::pair<std::string, std::string>> Config::get_map<std::string>(const std::string&) const;

std::string resolve_path(const std::string& path, const std::string& relative_to_file) {
  struct stat st {};
  if (path.empty() || path[0] == '/') return path;
  const auto slash = relative_to_file.find_last_of('/');
  if (slash != std::string::npos) {
    const std::string beside = relative_to_file.substr(0, slash + 1) + path;
    if (::stat(beside.c_str(), &st) == 0) return beside;
  }
  return path;  // relative to the working directory (processes run from the repository root)
}

}  // namespace rpc::config
