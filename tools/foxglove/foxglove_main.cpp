// rpc_foxglove [--port 8765] [--lcm URL] [--robot NAME] [--controller-config FILE] [--rate HZ]
//              [--gain-ramp S] [--auth-key FILE]
// The live robot in Foxglove Studio: a foxglove.websocket.v1 server (foxglove_server.hpp).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

#include "foxglove_server.hpp"

int main(int argc, char** argv) {
  rpc::foxglove::FoxgloveOptions o;
  if (const char* k = std::getenv("RPC_AUTH_KEY")) o.auth_key = k;
  using Set = std::function<void(const char*)>;
  const std::map<std::string, Set> options = {
      {"--port", [&o](const char* v) { o.port = std::atoi(v); }},
      {"--lcm", [&o](const char* v) { o.lcm_url = v; }},
      {"--robot", [&o](const char* v) { o.robot = v; }},
      {"--controller-config", [&o](const char* v) { o.controller_config = v; }},
      {"--rate", [&o](const char* v) { o.rate_hz = std::atof(v); }},
      {"--gain-ramp", [&o](const char* v) { o.gain_ramp_s = std::atof(v); }},
      {"--auth-key", [&o](const char* v) { o.auth_key = v; }},
  };
  for (int i = 1; i < argc; i += 2) {
    const auto it = options.find(argv[i]);
    if (it == options.end() || i + 1 >= argc) {
      std::fputs(
          "usage: rpc_foxglove [--port 8765] [--lcm URL] [--robot NAME] [--controller-config FILE] "
          "[--rate HZ] [--gain-ramp S] [--auth-key FILE]\n",
          stderr);
      return 2;
    }
    it->second(argv[i + 1]);
  }
  if (o.port <= 0 || o.port > 65535 || !(o.rate_hz > 0.0) || !(o.gain_ramp_s >= 0.0)) {
    std::fputs("rpc_foxglove: --port 1..65535, --rate > 0, --gain-ramp >= 0\n", stderr);
    return 2;
  }
  // Files given here are relative to where it was started; robot files and process configs
  // are named relative to the source tree, where it runs.
  char cwd[4096];
  for (std::string* f : {&o.controller_config, &o.auth_key}) {
    if (!f->empty() && (*f)[0] != '/' && getcwd(cwd, sizeof(cwd)) != nullptr)
      *f = std::string(cwd) + "/" + *f;
  }
  try {
    if (chdir(RPC_SOURCE_DIR) != 0)
      throw std::runtime_error("cannot enter " + std::string(RPC_SOURCE_DIR));
    return rpc::foxglove::serve(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rpc_foxglove: %s\n", e.what());
    return 1;
  }
}
