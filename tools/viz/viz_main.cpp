// rpc_viz [--port 8080] [--lcm URL] [--log FILE.lcm] [--robot NAME] [--rate HZ] [--auth-key FILE]
//         [--exit-with-parent]
// The robot's 3D view, replay, plots and commands in a browser (viz_server.hpp).
// --exit-with-parent: SIGTERM when the parent process ends (`./rpc demo` starts the viewer and
// then becomes the supervisor: the viewer goes when the demo does).
#include <signal.h>
#include <sys/prctl.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <unistd.h>
#include <string>

#include "viz_server.hpp"

int main(int argc, char** argv) {
  rpc::viz::VizOptions o;
  bool exit_with_parent = false;
  o.web_root = std::string(RPC_SOURCE_DIR) + "/web";
  o.config_root = RPC_SOURCE_DIR;
  if (const char* k = std::getenv("RPC_AUTH_KEY")) o.auth_key = k;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--port" && has) o.port = std::atoi(argv[++i]);
    else if (a == "--lcm" && has) o.lcm_url = argv[++i];
    else if (a == "--log" && has) o.log_file = argv[++i];
    else if (a == "--robot" && has) o.robot = argv[++i];
    else if (a == "--rate" && has) o.rate_hz = std::atof(argv[++i]);
    else if (a == "--auth-key" && has) o.auth_key = argv[++i];
    else if (a == "--exit-with-parent") exit_with_parent = true;
    else {
      std::fprintf(stderr, "usage: rpc_viz [--port 8080] [--lcm URL] [--log FILE.lcm] [--robot NAME] [--rate HZ] [--auth-key FILE] [--exit-with-parent]\n");
      return 2;
    }
  }
  if (o.port <= 0 || o.port > 65535 || o.rate_hz <= 0.0) {
    std::fprintf(stderr, "rpc_viz: --port 1..65535, --rate > 0\n");
    return 2;
  }
  if (exit_with_parent) {
    const pid_t parent = getppid();
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) return 0;  // (already gone)
  }
  try {
    if (chdir(o.config_root.c_str()) != 0) throw std::runtime_error("cannot enter " + o.config_root);
    rpc::viz::VizServer s(o);
    return s.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rpc_viz: %s\n", e.what());
    return 1;
  }
}
