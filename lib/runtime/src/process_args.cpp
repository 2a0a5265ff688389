#include "rpc/runtime/process_args.hpp"

namespace rpc::runtime {

ProcessArgs parse_process_args(int argc, char** argv, const std::string& default_name) {
  ProcessArgs a;
  a.name = default_name;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      a.help = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0 || arg.size() < 3) {
      throw std::invalid_argument(default_name + ": unexpected argument '" + arg +
                                  "' (usage: " + default_name + " --config FILE [--lcm URL] [--name NAME])");
    }
    if (i + 1 >= argc) throw std::invalid_argument(default_name + ": " + arg + " needs a value");
    const std::string key = arg.substr(2);
    const std::string value = argv[++i];
    if (key == "config") {
      a.config = value;
    } else if (key == "lcm") {
      a.lcm_url = value;
    } else if (key == "name") {
      a.name = value;
    } else {
      a.extra[key] = value;
    }
  }
  return a;
}

}  // namespace rpc::runtime
