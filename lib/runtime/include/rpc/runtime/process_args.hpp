// Command-line arguments shared by every process:
//   <process> --config FILE [--lcm URL] [--name NAME] [--KEY VALUE ...]
// Unknown `--key value` pairs are kept for the process to read; a flag
// without a value is an error. `--help` sets `help`.
#pragma once

#include <map>
#include <stdexcept>
#include <string>

namespace rpc::runtime {

struct ProcessArgs {
  std::string config;
  std::string lcm_url;
  std::string name;
  bool help = false;
  std::map<std::string, std::string> extra;

  bool has(const std::string& key) const { return extra.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback = "") const {
    auto it = extra.find(key);
    return it == extra.end() ? fallback : it->second;
  }
};

/// Throws std::invalid_argument with a usage line on malformed arguments.
ProcessArgs parse_process_args(int argc, char** argv, const std::string& default_name);

}  // namespace rpc::runtime
