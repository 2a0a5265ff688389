// rpc_viz: the robot in a browser (issue 16). One process, one thread (asio):
//   - HTTP: the app (web/viz/), its libraries from web/node_modules (three, urdf-loader), the
//     robot's URDF and meshes (/robot/...: the folder of config/robots/<robot>/robot.yaml's URDF);
//   - WebSocket (/ws): every LCM channel as JSON decoded from the lcmtypes schema
//     ({"ch", "t", "m"}), each channel at most `rate_hz` (the latest message wins, so a 1 kHz
//     channel costs the browser 30 messages/s); commands from the page ({"op": "command", "line":
//     "walk-forward"}: the console's command language, signed when a key is given; "seek" /
//     "play" / "pause" in replay);
//   - live: an LcmBus (read in this thread: the descriptor in asio's reactor); replay (--log):
//     the log in memory, a 20 ms timer advancing a clock at the chosen speed.
// The servo path never waits for it: it is one more multicast reader.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace rpc::viz {

struct VizOptions {
  int port = 8080;
  std::string lcm_url;       ///< live (default URL when empty)
  std::string log_file;      ///< replay when set
  std::string web_root;      ///< web/ of the source tree
  std::string config_root;   ///< the source tree (config/robots/...)
  std::string robot;         ///< robot name when ROBOT_DESCRIPTION is not (yet) seen
  double rate_hz = 30.0;     ///< per channel, to the browser
  std::string auth_key;      ///< sign the page's commands (hardware launches)
};

class VizServer {
 public:
  explicit VizServer(const VizOptions& o);
  ~VizServer();
  /// Serves until SIGINT / SIGTERM; returns the exit code.
  int run();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace rpc::viz
