#include "viz_server.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "live_ws.hpp"
#include "rpc/auth/typed.hpp"
#include "rpc/teleop_target_t.hpp"
#include "rpc/robot/robot_description.hpp"
#include "rpc/runtime/clock.hpp"

namespace rpc::viz {
namespace {

using rpc::live::Hdl;
using rpc::live::Server;
using rpc::schema::Json;

std::string content_type(const std::string& path) {
  auto ends = [&](const char* e) {
    const std::string s(e);
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js") || ends(".mjs")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css";
  if (ends(".json")) return "application/json";
  if (ends(".png")) return "image/png";
  if (ends(".urdf") || ends(".xml") || ends(".dae")) return "application/xml";
  return "application/octet-stream";
}

bool read_file(const std::string& path, std::string& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::ostringstream s;
  s << f.rdbuf();
  out = s.str();
  return true;
}

}  // namespace

struct VizServer::Impl {
  struct Event {
    std::string channel;
    int64_t t_us;  // since the first event
    std::vector<uint8_t> data;
  };

  VizOptions o;
  Server ws;
  std::set<Hdl, std::owner_less<Hdl>> clients;
  std::unique_ptr<rpc::bus::LcmBus> bus;
  std::unique_ptr<rpc::live::BusReader> reader;
  std::unique_ptr<rpc::live::Ticker> ticker;
  std::unique_ptr<asio::signal_set> signals;
  rpc::live::LatestChannels latest;
  std::string robot, urdf_file, robot_dir;
  // replay
  std::vector<Event> events;
  std::size_t cursor = 0;
  double clock_s = 0.0, speed = 1.0, duration_s = 0.0;
  bool playing = true;
  rpc::live::CommandSender commands;
  int64_t sent = 0, dropped_decode = 0, teleop_seq = 0;

  explicit Impl(const VizOptions& opt) : o(opt), commands("viz", opt.auth_key) {
    if (!o.robot.empty()) set_robot(o.robot);
  }

  void set_robot(const std::string& name) {
    if (name == robot || name.empty()) return;
    try {
      const auto d = rpc::robot::load_robot(name);
      robot = name;
      urdf_file = d.urdf;
      robot_dir = urdf_file.substr(0, urdf_file.find_last_of('/') + 1);
      std::printf("viz: robot %s (%s)\n", robot.c_str(), urdf_file.c_str());
      std::fflush(stdout);
      for (const auto& c : clients) send_hello(c);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "viz: robot '%s': %s\n", name.c_str(), e.what());
    }
  }

  Json hello() const {
    Json h = {{"type", "hello"},
              {"mode", o.log_file.empty() ? "live" : "replay"},
              {"robot", robot},
              {"urdf", urdf_file.empty() ? "" : "/robot/" + urdf_file.substr(robot_dir.size())},
              {"rate_hz", o.rate_hz}};
    if (!o.log_file.empty()) {
      h["duration"] = duration_s;
      h["log"] = o.log_file;
    }
    return h;
  }
  void send(const Hdl& c, const std::string& text) {
    std::error_code ec;
    ws.send(c, text, websocketpp::frame::opcode::text, ec);
  }
  void send_hello(const Hdl& c) { send(c, hello().dump()); }
  void broadcast(const std::string& text) {
    for (const auto& c : clients) send(c, text);
  }

  // A message (live or replayed) becomes the channel's latest.
  void take(std::string_view channel, const uint8_t* data, int size, int64_t t_us) {
    latest.take(channel, data, size, t_us);
    if (channel == "ROBOT_DESCRIPTION" && robot.empty()) set_robot(rpc::live::described_robot(data, size));
  }

  void flush() {
    for (auto& [name, ch] : latest.channels) {
      if (!ch.fresh) continue;
      ch.fresh = false;
      if (clients.empty()) continue;
      const auto* s = rpc::live::schema_of(ch.latest);
      if (s == nullptr) {
        ++dropped_decode;
        continue;
      }
      Json m = {{"type", "msg"}, {"ch", name}, {"t", static_cast<double>(ch.t_us) * 1e-6}, {"type_name", s->full_name()}};
      m["m"] = rpc::schema::to_json(*s, ch.latest.data(), static_cast<int>(ch.latest.size()));
      broadcast(m.dump());
      ++sent;
    }
  }

  // Replay: messages up to the clock become the latest.
  void advance_to(double t_s) {
    const auto t_us = static_cast<int64_t>(t_s * 1e6);
    if (t_us < (cursor > 0 ? events[cursor - 1].t_us : 0)) {  // backwards: from the start
      cursor = 0;
      for (auto& [n, ch] : latest.channels) ch.fresh = false;
    }
    while (cursor < events.size() && events[cursor].t_us <= t_us) {
      const Event& e = events[cursor++];
      take(e.channel, e.data.data(), static_cast<int>(e.data.size()), e.t_us);
    }
    clock_s = t_s;
  }
  void send_clock() {
    broadcast(Json({{"type", "clock"}, {"t", clock_s}, {"playing", playing}, {"speed", speed}, {"duration", duration_s}})
                  .dump());
  }

  void on_tick() {
    if (!o.log_file.empty() && playing) {
      advance_to(std::min(duration_s, clock_s + speed / o.rate_hz));
      if (clock_s >= duration_s) playing = false;
      send_clock();
    }
    flush();
  }

  void on_message(const Hdl& c, const std::string& text) {
    Json j;
    try {
      j = Json::parse(text);
    } catch (const std::exception&) {
      send(c, Json({{"type", "error"}, {"error", "not JSON"}}).dump());
      return;
    }
    const std::string op = j.value("op", "");
    if (op == "command") {
      const std::string line = j.value("line", "");
      if (!o.log_file.empty()) {
        send(c, Json({{"type", "refused"}, {"line", line}, {"error", "replay: nothing is sent"}}).dump());
        return;
      }
      const auto r = commands.send(*bus, line);
      if (!r.ok) {
        send(c, Json({{"type", "refused"}, {"line", line}, {"error", r.error}}).dump());
        return;
      }
      send(c, Json({{"type", "sent"}, {"line", line}, {"id", r.id}, {"text", r.text}}).dump());
    } else if (op == "teleop") {  // the page's hand handle: {frame, reference, pos[3], quat[4] (w x y z), duration}
      std::string error = teleop(j);
      if (!error.empty()) {
        send(c, Json({{"type", "refused"}, {"line", "teleop"}, {"error", error}}).dump());
        return;
      }
      send(c, Json({{"type", "sent"}, {"line", "teleop"}, {"id", teleop_seq}, {"text", "TELEOP " + j.value("frame", "")}}).dump());
    } else if (op == "seek" && !o.log_file.empty()) {
      advance_to(std::clamp(j.value("t", 0.0), 0.0, duration_s));
      latest.refresh_all();  // the state at t, whole
      flush();
      send_clock();
    } else if (op == "play" && !o.log_file.empty()) {
      playing = true;
      speed = std::clamp(j.value("speed", speed), 0.05, 20.0);
      if (clock_s >= duration_s) advance_to(0.0);
      send_clock();
    } else if (op == "pause" && !o.log_file.empty()) {
      playing = false;
      send_clock();
    } else {
      send(c, Json({{"type", "error"}, {"error", "unknown op '" + op + "'"}}).dump());
    }
  }

  /// Publishes TELEOP from a page's request; returns the reason when it is refused.
  std::string teleop(const Json& j) {
    if (!o.log_file.empty()) return "replay: nothing is sent";
    rpc::teleop_target_t t{};
    t.frame = j.value("frame", "");
    t.reference = j.value("reference", "world");
    if (t.frame.empty()) return "teleop: no frame";
    if (t.reference != "world" && t.reference != "torso") return "teleop: reference must be world or torso";
    const Json pos = j.value("pos", Json::array()), quat = j.value("quat", Json::array());
    if (!pos.is_array() || pos.size() != 3 || !quat.is_array() || quat.size() != 4) return "teleop: pos[3] and quat[4] (w x y z)";
    for (int k = 0; k < 3; ++k) {
      if (!pos[k].is_number()) return "teleop: pos must be numbers";
      t.target.pos[k] = pos[k].get<double>();
    }
    for (int k = 0; k < 4; ++k) {
      if (!quat[k].is_number()) return "teleop: quat must be numbers";
      t.target.quat[k] = quat[k].get<double>();
    }
    t.duration = j.value("duration", 0.5);
    t.gripper = -1.0;
    t.utime = rpc::runtime::wall_us();
    t.seq = ++teleop_seq;
    rpc::auth::publish(*bus, "TELEOP", t, commands.signer());
    return "";
  }

  void on_http(const Hdl& h) {
    auto con = ws.get_con_from_hdl(h);
    std::string path = con->get_resource();
    const auto q = path.find('?');
    if (q != std::string::npos) path = path.substr(0, q);
    std::string file;
    if (path == "/" || path == "/index.html") {
      file = o.web_root + "/viz/index.html";
    } else if (path.rfind("/viz/", 0) == 0) {
      file = o.web_root + path;
    } else if (path.rfind("/lib/three/", 0) == 0) {
      file = o.web_root + "/node_modules/three/" + path.substr(11);
    } else if (path.rfind("/lib/urdf-loader/", 0) == 0) {
      file = o.web_root + "/node_modules/urdf-loader/" + path.substr(17);
    } else if (path.rfind("/robot/", 0) == 0 && !robot_dir.empty()) {
      file = robot_dir + path.substr(7);
    }
    std::string body;
    if (file.empty() || path.find("..") != std::string::npos || !read_file(file, body)) {
      con->set_status(websocketpp::http::status_code::not_found);
      con->set_body("not found: " + path);
      return;
    }
    con->set_status(websocketpp::http::status_code::ok);
    con->append_header("Content-Type", content_type(file));
    con->append_header("Cache-Control", "no-cache");
    con->set_body(body);
  }

  void load_log() {
    lcm::LogFile f(o.log_file, "r");
    if (!f.good()) throw std::runtime_error(o.log_file + ": cannot read the log");
    int64_t t0 = -1;
    while (const lcm::LogEvent* ev = f.readNextEvent()) {
      if (t0 < 0) t0 = ev->timestamp;
      const auto* d = static_cast<const uint8_t*>(ev->data);
      events.push_back({ev->channel, ev->timestamp - t0, std::vector<uint8_t>(d, d + ev->datalen)});
    }
    duration_s = events.empty() ? 0.0 : static_cast<double>(events.back().t_us) * 1e-6;
    for (const auto& e : events) {
      if (e.channel == "ROBOT_DESCRIPTION") {
        take(e.channel, e.data.data(), static_cast<int>(e.data.size()), e.t_us);
        break;
      }
    }
    std::printf("viz: replaying %s: %zu messages, %.2f s\n", o.log_file.c_str(), events.size(), duration_s);
  }
};

VizServer::VizServer(const VizOptions& o) : impl_(std::make_unique<Impl>(o)) {}
VizServer::~VizServer() = default;

int VizServer::run() {
  Impl& m = *impl_;
  rpc::live::init_server(m.ws);
  m.ws.set_open_handler([&m](Hdl h) {
    m.clients.insert(h);
    m.send_hello(h);
    m.latest.refresh_all();  // the newcomer gets everything known
  });
  m.ws.set_close_handler([&m](Hdl h) { m.clients.erase(h); });
  m.ws.set_message_handler([&m](Hdl h, Server::message_ptr msg) { m.on_message(h, msg->get_payload()); });
  m.ws.set_http_handler([&m](Hdl h) { m.on_http(h); });
  if (m.o.log_file.empty()) {
    m.bus = std::make_unique<rpc::bus::LcmBus>(m.o.lcm_url);
    m.bus->subscribe_raw("", [&m](const rpc::bus::RawMessage& r) {
      m.take(r.channel, r.data, r.size, rpc::runtime::wall_us());
    });
    m.reader = std::make_unique<rpc::live::BusReader>(m.ws.get_io_service(), *m.bus);
  } else {
    m.load_log();
    m.bus = std::make_unique<rpc::bus::LcmBus>(m.o.lcm_url);  // (commands are refused in replay)
  }
  if (!rpc::live::listen_loopback(m.ws, m.o.port, "viz")) return 1;
  m.ticker = std::make_unique<rpc::live::Ticker>(m.ws.get_io_service(), m.o.rate_hz, [&m] { m.on_tick(); });
  m.ticker->start();
  m.signals = rpc::live::stop_on_signals(m.ws, [&m] {
    for (const auto& c : m.clients) rpc::live::close_client(m.ws, c, "viz stopping");
  });
  std::printf("viz: http://127.0.0.1:%d/ (%s)\n", m.o.port,
              m.o.log_file.empty() ? ("live on " + m.bus->url()).c_str() : ("replay of " + m.o.log_file).c_str());
  std::fflush(stdout);
  m.ws.run();
  std::printf("viz: stopped (%lld messages sent to pages)\n", static_cast<long long>(m.sent));
  return 0;
}

}  // namespace rpc::viz
