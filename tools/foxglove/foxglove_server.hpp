// rpc_foxglove: the live robot in Foxglove Studio (issue 16), a `foxglove.websocket.v1` server
// (the Foxglove WebSocket protocol) in one thread (asio, websocketpp; tools/live_ws):
//   - every LCM channel heard (with a type of lcmtypes/) is a Foxglove channel: encoding "json",
//     schemaName the LCM type ("rpc.state_t"), schema the JSON Schema of rpc::schema::json_schema;
//     subscribers get binary messageData frames (opcode 1, u32 subscription id, u64 receive time
//     [ns], the JSON), each channel at most `rate_hz` (the latest message wins);
//   - "/tf" (schemaName foxglove.FrameTransforms): world -> the URDF's root link from STATE's
//     base pose, and every link below it from STATE's joint positions (the robot's URDF through
//     rpc::model; the robot from --robot or ROBOT_DESCRIPTION);
//   - parameters: the controller's task gains "<task>.<kp|kd|weight>" (initial values from its
//     config, config/controller/<robot>.yaml or --controller-config); setParameters publishes
//     GAINS through the console's command language and limits (signed with the auth key when
//     there is one), replies with the values, and the controller's acknowledgement on
//     CONTROLLER_STATUS (last_gains_request_id / last_gains_ok) confirms them, or a refusal
//     restores the old values (a status message says why); parametersSubscribe clients are told.
// Client messages that are not JSON, unknown ops, unknown channel or subscription ids: logged
// and ignored (a status warning to that client). The servo path never waits for it.
#pragma once

#include <string>

namespace rpc::foxglove {

struct FoxgloveOptions {
  int port = 8765;
  std::string lcm_url;  ///< default URL when empty ($LCM_DEFAULT_URL)
  std::string robot;    ///< when ROBOT_DESCRIPTION is not (yet) heard
  std::string
      controller_config;     ///< the gains' initial values (default config/controller/<robot>.yaml)
  double rate_hz = 30.0;     ///< per channel, to each client
  double gain_ramp_s = 0.0;  ///< ramp of the gain changes set from Foxglove
  std::string auth_key;      ///< sign GAINS (hardware launches)
};

/// Serves until SIGINT / SIGTERM; returns the exit code (1: the port is taken). Throws
/// std::runtime_error on a bad LCM URL or console config.
int serve(const FoxgloveOptions& o);

}  // namespace rpc::foxglove
