// What the browser-facing tools (rpc_viz, rpc_foxglove) share: a WebSocket server on
// websocketpp/asio in one thread, reading live LCM in that thread, each channel's latest message
// kept until the next send (so a 1 kHz channel costs a client `rate` messages/s), messages
// decoded from the lcmtypes schema, and console-language commands sent signed when a key is given.
// Tools only: allocates freely; never on the servo path (one more multicast reader).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "rpc/auth/typed.hpp"
#include "rpc/bus/lcm_bus.hpp"
#include "rpc/operator_console/command_parser.hpp"
#include "rpc/operator_console/command_table.hpp"
#include "rpc/operator_console/console_config.hpp"
#include "rpc/operator_console/message_factory.hpp"
#include "rpc/schema/json.hpp"

namespace rpc::live {

using Server = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;

/// The latest message of every channel heard; `fresh` until a sender clears it.
struct LatestChannels {
  struct Channel {
    std::vector<uint8_t> latest;
    bool fresh = false;
    int64_t t_us = 0;  ///< reception (wall clock, or the log's time in replay)
  };
  std::map<std::string, Channel> channels;

  Channel& take(std::string_view channel, const uint8_t* data, int size, int64_t t_us);
  /// Every channel with a message fresh again (a newcomer gets the state, whole).
  void refresh_all();
};

/// The schema of an encoded message; nullptr when its fingerprint is unknown or it does not
/// validate.
const rpc::schema::Struct* schema_of(const uint8_t* data, int size);
inline const rpc::schema::Struct* schema_of(const std::vector<uint8_t>& m) {
  return schema_of(m.data(), static_cast<int>(m.size()));
}
/// The robot a ROBOT_DESCRIPTION message names ("" when the bytes are not one).
std::string described_robot(const uint8_t* data, int size);

/// The console's command language ("walk-forward", "set com.kp 40 40 40 ramp 0.5") with the
/// console's limits (config/operator/console.yaml), published on a bus, signed when a key loads
/// (operator_console::signer_from).
class CommandSender {
 public:
  CommandSender(const std::string& source, const std::string& auth_key);
  ~CommandSender();
  struct Result {
    bool ok = false;
    std::string error;  ///< the parser's refusal
    int32_t id = 0;     ///< operator command / gains request id
    std::string text;   ///< canonical form
  };
  Result send(rpc::bus::Bus& bus, const std::string& line);
  /// The signer of this sender's messages (nullptr without a key), for other typed commands.
  rpc::auth::Signer* signer() { return signer_.get(); }

 private:
  rpc::operator_console::ConsoleConfig console_;
  std::unique_ptr<rpc::operator_console::CommandTable> table_;
  std::unique_ptr<rpc::operator_console::CommandParser> parser_;
  std::unique_ptr<rpc::operator_console::MessageFactory> factory_;
  std::unique_ptr<rpc::auth::Signer> signer_;
};

/// Reads a bus in the server's thread: its descriptor in asio's reactor, handle() when readable.
class BusReader {
 public:
  BusReader(asio::io_service& io, rpc::bus::Bus& bus);

 private:
  void wait();
  rpc::bus::Bus& bus_;
  asio::posix::stream_descriptor fd_;
};

/// Calls `fn` every 1 / rate_hz seconds, the first time at once.
class Ticker {
 public:
  Ticker(asio::io_service& io, double rate_hz, std::function<void()> fn);
  void start();

 private:
  asio::steady_timer timer_;
  int64_t period_us_;
  std::function<void()> fn_;
};

/// No websocketpp logging, asio, address reuse.
void init_server(Server& s);
/// Listens on 127.0.0.1:port; false (with a line on stderr naming `tag`) when it cannot.
bool listen_loopback(Server& s, int port, const char* tag);
/// On SIGINT / SIGTERM: stops listening, calls `close_clients` (close them with close_client),
/// stops the loop.
std::unique_ptr<asio::signal_set> stop_on_signals(Server& s, std::function<void()> close_clients);
void close_client(Server& s, const Hdl& c, const std::string& why);

}  // namespace rpc::live
