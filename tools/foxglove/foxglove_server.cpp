#include "foxglove_server.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "live_ws.hpp"
#include "rpc/config/config.hpp"
#include "rpc/controller_status_t.hpp"
#include "rpc/robot/robot_description.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/state_t.hpp"

namespace rpc::foxglove {
namespace {

using rpc::live::Hdl;
using rpc::live::Server;
using rpc::schema::Json;

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr const char* kTfTopic = "/tf";
constexpr uint8_t kOpMessageData = 0x01;
enum StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

// foxglove.FrameTransforms as JSON (the schema of Foxglove's message definitions, written out).
Json frame_transforms_schema() {
  const Json vec3 = {
      {"type", "object"},
      {"properties",
       {{"x", {{"type", "number"}}}, {"y", {{"type", "number"}}}, {"z", {{"type", "number"}}}}}};
  const Json quat = {{"type", "object"},
                     {"properties",
                      {{"x", {{"type", "number"}}},
                       {"y", {{"type", "number"}}},
                       {"z", {{"type", "number"}}},
                       {"w", {{"type", "number"}}}}}};
  const Json time = {{"type", "object"},
                     {"properties",
                      {{"sec", {{"type", "integer"}, {"minimum", 0}}},
                       {"nsec", {{"type", "integer"}, {"minimum", 0}}}}}};
  const Json tf = {{"type", "object"},
                   {"title", "foxglove.FrameTransform"},
                   {"properties",
                    {{"timestamp", time},
                     {"parent_frame_id", {{"type", "string"}}},
                     {"child_frame_id", {{"type", "string"}}},
                     {"translation", vec3},
                     {"rotation", quat}}}};
  return {{"title", "foxglove.FrameTransforms"},
          {"type", "object"},
          {"properties", {{"transforms", {{"type", "array"}, {"items", tf}}}}}};
}

Json transform(int64_t t_ns, const std::string& parent, const std::string& child,
               const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  return {{"timestamp", {{"sec", t_ns / 1000000000}, {"nsec", t_ns % 1000000000}}},
          {"parent_frame_id", parent},
          {"child_frame_id", child},
          {"translation", {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}}},
          {"rotation", {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}}};
}

Json transform(int64_t t_ns, const std::string& parent, const std::string& child,
               const rpc::model::SE3& X) {
  return transform(t_ns, parent, child, X.p, Eigen::Quaterniond(X.R).normalized());
}

// The server's state; every handler runs in the one asio thread.
struct Bridge {
  struct Client {
    std::map<uint32_t, uint32_t> subscriptions;  // subscription id -> channel id
    std::set<std::string> parameter_updates;     // parametersSubscribe
    bool subscribed_to(uint32_t channel) const {
      for (const auto& [s, c] : subscriptions)
        if (c == channel) return true;
      return false;
    }
  };
  struct Gain {
    std::string name;  // "<task>.<field>"
    std::vector<double> values;
    bool array = true;  // float64_array, else one float64
  };
  struct Pending {
    std::size_t gain;
    std::vector<double> before;
  };

  FoxgloveOptions o;
  Server ws;
  std::map<Hdl, Client, std::owner_less<Hdl>> clients;
  std::unique_ptr<rpc::bus::LcmBus> bus;
  std::unique_ptr<rpc::live::BusReader> reader;
  std::unique_ptr<rpc::live::Ticker> ticker;
  std::unique_ptr<asio::signal_set> signals;
  rpc::live::LatestChannels latest;
  std::map<std::string, uint32_t> channel_ids;  // topic -> id
  std::map<uint32_t, Json> adverts;             // id -> its advertise entry
  std::map<std::string, std::string> schemas;   // type -> JSON Schema text
  uint32_t next_channel = 1, tf_channel = 0;
  // the robot, for /tf
  std::string robot;
  std::optional<rpc::robot::RobotDescription> desc;
  // gains
  std::vector<Gain> gains;
  std::string gains_from;
  std::map<int32_t, Pending> pending;  // GAINS request id -> what it changed
  rpc::live::CommandSender commands;
  int64_t sent = 0, ignored = 0;

  explicit Bridge(const FoxgloveOptions& opt) : o(opt), commands("foxglove", opt.auth_key) {
    if (!o.controller_config.empty()) load_gains(o.controller_config);
    if (!o.robot.empty()) set_robot(o.robot);
  }

  // ---- sending
  void send_text(const Hdl& c, const Json& j) {
    std::error_code ec;
    ws.send(c, j.dump(), websocketpp::frame::opcode::text, ec);
  }
  void status(const Hdl& c, int level, const std::string& text) {
    send_text(c, {{"op", "status"}, {"level", level}, {"message", text}});
  }
  void warn(const Hdl& c, const std::string& text) {
    ++ignored;
    std::fprintf(stderr, "foxglove: %s\n", text.c_str());
    status(c, kWarning, text);
  }
  void send_message(const Hdl& c, uint32_t subscription, int64_t t_ns, const std::string& payload) {
    std::string frame(1 + 4 + 8 + payload.size(), '\0');
    frame[0] = static_cast<char>(kOpMessageData);
    for (int i = 0; i < 4; ++i) frame[1 + i] = static_cast<char>((subscription >> (8 * i)) & 0xff);
    const auto t = static_cast<uint64_t>(t_ns);
    for (int i = 0; i < 8; ++i) frame[5 + i] = static_cast<char>((t >> (8 * i)) & 0xff);
    frame.replace(13, payload.size(), payload);
    std::error_code ec;
    ws.send(c, frame.data(), frame.size(), websocketpp::frame::opcode::binary, ec);
    if (!ec) ++sent;
  }
  void publish(uint32_t channel, int64_t t_ns, const std::string& payload) {
    for (const auto& [c, cl] : clients)
      for (const auto& [sub, ch] : cl.subscriptions)
        if (ch == channel) send_message(c, sub, t_ns, payload);
  }

  Json server_info() const {
    return {{"op", "serverInfo"},
            {"name", "rpc_foxglove"},
            {"capabilities", Json::array({"parameters", "parametersSubscribe"})},
            {"supportedEncodings", Json::array()},
            {"metadata",
             {{"lcm_url", bus ? bus->url() : ""}, {"robot", robot}, {"gains_from", gains_from}}},
            {"sessionId", std::to_string(rpc::runtime::wall_us())}};
  }

  // ---- channels
  uint32_t advertise(const std::string& topic, const std::string& schema_name,
                     const std::string& schema) {
    const uint32_t id = next_channel++;
    channel_ids[topic] = id;
    adverts[id] = {{"id", id},           {"topic", topic},
                   {"encoding", "json"}, {"schemaName", schema_name},
                   {"schema", schema},   {"schemaEncoding", "jsonschema"}};
    for (const auto& [c, cl] : clients)
      send_text(c, {{"op", "advertise"}, {"channels", Json::array({adverts[id]})}});
    return id;
  }
  const std::string& schema_text(const rpc::schema::Struct& s) {
    auto it = schemas.find(s.full_name());
    if (it == schemas.end())
      it = schemas.emplace(s.full_name(), rpc::schema::json_schema(s).dump()).first;
    return it->second;
  }

  // ---- the robot and its frames
  void set_robot(const std::string& name) {
    if (name.empty() || name == robot) return;
    try {
      desc = rpc::robot::load_robot(name);
      robot = name;
      std::printf("foxglove: robot %s (%s), %d bodies on %s\n", robot.c_str(), desc->urdf.c_str(),
                  desc->model->num_bodies(), kTfTopic);
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "foxglove: robot '%s': %s (only world -> base on %s)\n", name.c_str(),
                   e.what(), kTfTopic);
      robot = name;
    }
    if (gains.empty() && o.controller_config.empty())
      load_gains("config/controller/" + name + ".yaml");
  }

  Json frames(const rpc::state_t& s, int64_t t_ns) const {
    Json tfs = Json::array();
    const std::string root = desc ? desc->model->bodies()[0].name : "base";
    const Eigen::Quaterniond q_wb(s.base_quat[0], s.base_quat[1], s.base_quat[2], s.base_quat[3]);
    if (!desc || desc->floating_base)
      tfs.push_back(transform(t_ns, "world", root,
                              Eigen::Vector3d(s.base_pos[0], s.base_pos[1], s.base_pos[2]),
                              q_wb.normalized()));
    else
      tfs.push_back(transform(t_ns, "world", root, rpc::model::SE3()));
    if (!desc || s.num_joints != desc->num_joints()) return tfs;
    const auto& m = *desc->model;
    std::vector<double> q_body(m.bodies().size(), 0.0);
    for (int i = 0; i < s.num_joints; ++i) {
      const int j = m.joint_index(desc->joint_names[static_cast<std::size_t>(i)]);
      q_body[static_cast<std::size_t>(m.joints()[static_cast<std::size_t>(j)].body)] =
          s.q[static_cast<std::size_t>(i)];
    }
    for (std::size_t b = 1; b < m.bodies().size(); ++b) {
      const auto& body = m.bodies()[b];
      if (body.parent < 0) continue;
      rpc::model::SE3 X_J;
      if (body.joint_type == rpc::model::JointType::kRevolute)
        X_J.R = Eigen::AngleAxisd(q_body[b], body.axis).toRotationMatrix();
      else if (body.joint_type == rpc::model::JointType::kPrismatic)
        X_J.p = body.axis * q_body[b];
      tfs.push_back(transform(t_ns, m.bodies()[static_cast<std::size_t>(body.parent)].name,
                              body.name, body.X_PJ * X_J));
    }
    for (const auto& f : m.frames()) {  // links merged into a body by fixed joints
      const std::string& owner = m.bodies()[static_cast<std::size_t>(f.body)].name;
      if (f.name != owner) tfs.push_back(transform(t_ns, owner, f.name, f.X_BF));
    }
    return tfs;
  }

  // ---- gains (parameters)
  void load_gains(const std::string& file) {
    try {
      const auto cfg = rpc::config::Config::load(file);
      std::vector<Gain> g;
      for (const auto& t : cfg.list("tasks")) {
        const auto task = t.get<std::string>("name");
        for (const char* field : {"kp", "kd", "weight"}) {
          if (!t.has(field)) continue;
          Gain x{task + "." + field, {}, true};
          try {
            x.values = t.get_vector<double>(field);
          } catch (const rpc::config::ConfigError&) {
            x.values = {t.get<double>(field)};
            x.array = false;
          }
          g.push_back(x);
        }
      }
      gains = std::move(g);
      gains_from = file;
      std::printf("foxglove: %zu task gains from %s\n", gains.size(), file.c_str());
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "foxglove: no task gains: %s\n", e.what());
    }
  }
  int gain_index(const std::string& name) const {
    for (std::size_t i = 0; i < gains.size(); ++i)
      if (gains[i].name == name) return static_cast<int>(i);
    return -1;
  }
  Json parameter(const Gain& g) const {
    if (g.array) return {{"name", g.name}, {"value", g.values}, {"type", "float64_array"}};
    return {{"name", g.name}, {"value", g.values.empty() ? 0.0 : g.values[0]}, {"type", "float64"}};
  }
  Json parameter_values(const std::vector<std::size_t>& which, const Json& id) const {
    Json p = Json::array();
    for (auto i : which) p.push_back(parameter(gains[i]));
    Json m = {{"op", "parameterValues"}, {"parameters", p}};
    if (!id.is_null()) m["id"] = id;
    return m;
  }
  void notify_parameter(std::size_t i) {
    for (const auto& [c, cl] : clients)
      if (cl.parameter_updates.count(gains[i].name) != 0)
        send_text(c, parameter_values({i}, Json()));
  }
  static bool numbers(const Json& v, std::vector<double>& out) {
    out.clear();
    if (v.is_number()) {
      out.push_back(v.get<double>());
      return true;
    }
    if (!v.is_array() || v.empty()) return false;
    for (const auto& x : v) {
      if (!x.is_number()) return false;
      out.push_back(x.get<double>());
    }
    return true;
  }
  void set_parameters(const Hdl& c, const Json& params, const Json& id) {
    std::vector<std::size_t> answered;
    for (const auto& p : params) {
      const std::string name = p.is_object() ? p.value("name", "") : "";
      const int i = gain_index(name);
      if (i < 0) {
        warn(c, "setParameters: unknown parameter '" + name +
                    "' (task gains are <task>.<kp|kd|weight>)");
        continue;
      }
      Gain& g = gains[static_cast<std::size_t>(i)];
      std::vector<double> v;
      if (!p.contains("value") || !numbers(p["value"], v)) {
        warn(c, "setParameters: " + name + ": the value must be a number or an array of numbers");
        answered.push_back(static_cast<std::size_t>(i));
        continue;
      }
      std::ostringstream line;
      line.precision(17);
      line << "set " << name;
      for (double x : v) line << ' ' << x;
      if (o.gain_ramp_s > 0.0) line << " ramp " << o.gain_ramp_s;
      const auto r = commands.send(*bus, line.str());
      if (!r.ok) {
        status(c, kError, name + ": " + r.error);
        std::fprintf(stderr, "foxglove: refused '%s': %s\n", line.str().c_str(), r.error.c_str());
      } else {
        pending[r.id] = {static_cast<std::size_t>(i), g.values};
        g.array = g.array || v.size() > 1;
        g.values =
            v.size() == 1 && g.values.size() > 1 ? std::vector<double>(g.values.size(), v[0]) : v;
        std::printf("foxglove: GAINS %d: %s\n", r.id, r.text.c_str());
        std::fflush(stdout);
      }
      answered.push_back(static_cast<std::size_t>(i));
    }
    send_text(c, parameter_values(answered, id));
    for (auto i : answered) notify_parameter(i);
  }
  // The controller's acknowledgement of a change sent from here.
  void on_status(const uint8_t* data, int size) {
    rpc::controller_status_t s;
    if (pending.empty() || s.decode(data, 0, size) != size) return;
    const auto it = pending.find(s.last_gains_request_id);
    if (it == pending.end()) return;
    Gain& g = gains[it->second.gain];
    if (s.last_gains_ok) {
      std::printf("foxglove: controller applied GAINS %d: %s\n", it->first,
                  s.last_gains_reply.c_str());
    } else {
      g.values = it->second.before;
      std::printf("foxglove: controller refused GAINS %d: %s\n", it->first,
                  s.last_gains_reply.c_str());
      for (const auto& [c, cl] : clients)
        status(c, kError, g.name + ": controller " + s.last_gains_reply);
    }
    std::fflush(stdout);
    const std::size_t i = it->second.gain;
    pending.erase(it);
    notify_parameter(i);
  }

  // ---- LCM in, messages out
  void take(const rpc::bus::RawMessage& r) {
    const int64_t now = rpc::runtime::wall_us();
    latest.take(r.channel, r.data, r.size, now);
    if (r.channel == "ROBOT_DESCRIPTION" && robot.empty())
      set_robot(rpc::live::described_robot(r.data, r.size));
    if (r.channel == "CONTROLLER_STATUS") on_status(r.data, r.size);
  }

  void flush() {
    for (auto& [name, ch] : latest.channels) {
      if (!ch.fresh) continue;
      ch.fresh = false;
      auto id = channel_ids.find(name);
      const rpc::schema::Struct* s = nullptr;
      if (id ==
          channel_ids.end()) {  // a new channel: advertised with the type of its first message
        if ((s = rpc::live::schema_of(ch.latest)) == nullptr) continue;
        id = channel_ids.emplace(name, advertise(name, s->full_name(), schema_text(*s))).first;
      }
      const bool tf = name == "STATE" && tf_channel != 0;
      bool wanted = false;
      for (const auto& [c, cl] : clients)
        wanted = wanted || cl.subscribed_to(id->second) || (tf && cl.subscribed_to(tf_channel));
      if (!wanted) continue;
      if (s == nullptr && (s = rpc::live::schema_of(ch.latest)) == nullptr) continue;
      const auto* d = ch.latest.data();
      const int n = static_cast<int>(ch.latest.size());
      const int64_t t_ns = ch.t_us * 1000;
      publish(id->second, t_ns, rpc::schema::to_json(*s, d, n).dump());
      rpc::state_t st;
      if (tf && st.decode(d, 0, n) == n) {
        try {
          publish(tf_channel, t_ns, Json({{"transforms", frames(st, t_ns)}}).dump());
        } catch (const std::exception& e) {  // a robot file that does not match the running robot
          std::fprintf(stderr, "foxglove: %s: %s; links left out\n", kTfTopic, e.what());
          desc.reset();
        }
      }
    }
  }

  void on_tick() {
    if (tf_channel == 0 && latest.channels.count("STATE") != 0)
      tf_channel =
          advertise(kTfTopic, "foxglove.FrameTransforms", frame_transforms_schema().dump());
    flush();
  }

  // ---- client messages
  void on_open(const Hdl& c) {
    clients[c] = Client{};
    send_text(c, server_info());
    Json chans = Json::array();
    for (const auto& [id, a] : adverts) chans.push_back(a);
    if (!chans.empty()) send_text(c, {{"op", "advertise"}, {"channels", chans}});
  }

  void on_message(const Hdl& c, Server::message_ptr msg) {
    if (msg->get_opcode() != websocketpp::frame::opcode::text) {
      warn(c, "binary client message ignored (no clientPublish / services here)");
      return;
    }
    Json j;
    try {
      j = Json::parse(msg->get_payload());
    } catch (const std::exception&) {
      warn(c, "client message is not JSON; ignored");
      return;
    }
    const std::string op =
        j.is_object() && j.contains("op") && j["op"].is_string() ? j["op"].get<std::string>() : "";
    Client& cl = clients[c];
    const Json id = j.is_object() && j.contains("id") ? j["id"] : Json();
    try {
      if (op == "subscribe") {
        for (const auto& s : j.at("subscriptions")) {
          const auto sid = s.at("id").get<uint32_t>();
          const auto ch = s.at("channelId").get<uint32_t>();
          if (adverts.count(ch) == 0) {
            warn(c, "subscribe: unknown channel id " + std::to_string(ch) + "; ignored");
            continue;
          }
          cl.subscriptions[sid] = ch;
          const std::string topic = adverts[ch]["topic"].get<std::string>();
          auto it = latest.channels.find(topic == kTfTopic ? "STATE" : topic);
          if (it != latest.channels.end())
            it->second.fresh = !it->second.latest.empty();  // the latest at once
        }
      } else if (op == "unsubscribe") {
        for (const auto& s : j.at("subscriptionIds")) {
          if (cl.subscriptions.erase(s.get<uint32_t>()) == 0)
            warn(c, "unsubscribe: unknown subscription id " + s.dump() + "; ignored");
        }
      } else if (op == "getParameters") {
        std::vector<std::size_t> which;
        const Json names = j.value("parameterNames", Json::array());
        for (std::size_t i = 0; i < gains.size(); ++i) {
          if (names.empty()) which.push_back(i);
        }
        for (const auto& n : names) {
          const int i = n.is_string() ? gain_index(n.get<std::string>()) : -1;
          if (i >= 0) which.push_back(static_cast<std::size_t>(i));
        }
        send_text(c, parameter_values(which, id));
      } else if (op == "setParameters") {
        set_parameters(c, j.at("parameters"), id);
      } else if (op == "subscribeParameterUpdates" || op == "unsubscribeParameterUpdates") {
        for (const auto& n : j.at("parameterNames")) {
          if (op[0] == 's')
            cl.parameter_updates.insert(n.get<std::string>());
          else
            cl.parameter_updates.erase(n.get<std::string>());
        }
      } else {
        warn(c, "unknown op '" + op + "'; ignored");
      }
    } catch (const std::exception& e) {  // a malformed message of a known op
      warn(c, "'" + op + "': " + e.what() + "; ignored");
    }
  }

  int run();
};

int Bridge::run() {
  Bridge& m = *this;
  rpc::live::init_server(m.ws);
  m.ws.set_validate_handler([&m](Hdl h) {
    auto con = m.ws.get_con_from_hdl(h);
    for (const auto& p : con->get_requested_subprotocols()) {
      if (p == kSubprotocol) {
        std::error_code ec;
        con->select_subprotocol(kSubprotocol, ec);
        return !ec;
      }
    }
    std::fprintf(stderr, "foxglove: a client without the %s subprotocol; refused\n", kSubprotocol);
    return false;
  });
  m.ws.set_open_handler([&m](Hdl h) { m.on_open(h); });
  m.ws.set_close_handler([&m](Hdl h) { m.clients.erase(h); });
  m.ws.set_message_handler([&m](Hdl h, Server::message_ptr msg) { m.on_message(h, msg); });
  m.bus = std::make_unique<rpc::bus::LcmBus>(m.o.lcm_url);
  m.bus->subscribe_raw("", [&m](const rpc::bus::RawMessage& r) { m.take(r); });
  m.reader = std::make_unique<rpc::live::BusReader>(m.ws.get_io_service(), *m.bus);
  if (!rpc::live::listen_loopback(m.ws, m.o.port, "foxglove")) return 1;
  m.ticker = std::make_unique<rpc::live::Ticker>(m.ws.get_io_service(), m.o.rate_hz,
                                                 [&m] { m.on_tick(); });
  m.ticker->start();
  m.signals = rpc::live::stop_on_signals(m.ws, [&m] {
    for (const auto& [c, cl] : m.clients) rpc::live::close_client(m.ws, c, "rpc_foxglove stopping");
  });
  std::printf("foxglove: ws://127.0.0.1:%d (%s, live on %s)\n", m.o.port, kSubprotocol,
              m.bus->url().c_str());
  std::fflush(stdout);
  m.ws.run();
  std::printf("foxglove: stopped (%lld messages sent, %lld client messages ignored)\n",
              static_cast<long long>(m.sent), static_cast<long long>(m.ignored));
  return 0;
}

}  // namespace

int serve(const FoxgloveOptions& o) { return Bridge(o).run(); }

}  // namespace rpc::foxglove
