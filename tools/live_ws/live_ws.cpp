#include "live_ws.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "rpc/operator_console/outgoing_publisher.hpp"

namespace rpc::live {

LatestChannels::Channel& LatestChannels::take(std::string_view channel, const uint8_t* data,
                                              int size, int64_t t_us) {
  Channel& ch = channels[std::string(channel)];
  ch.latest.assign(data, data + size);
  ch.fresh = true;
  ch.t_us = t_us;
  return ch;
}

void LatestChannels::refresh_all() {
  for (auto& [name, ch] : channels) ch.fresh = !ch.latest.empty();
}

const rpc::schema::Struct* schema_of(const uint8_t* data, int size) {
  const auto* s =
      rpc::schema::Registry::builtin().by_fingerprint(rpc::schema::read_fingerprint(data, size));
  if (s == nullptr || !rpc::schema::validate(*s, data, size).ok()) return nullptr;
  return s;
}

std::string described_robot(const uint8_t* data, int size) {
  const auto* s = rpc::schema::Registry::builtin().find("robot_description_t");
  if (s == nullptr || !rpc::schema::validate(*s, data, size).ok()) return "";
  return rpc::schema::to_json(*s, data, size)["robot"].get<std::string>();
}

CommandSender::CommandSender(const std::string& source, const std::string& auth_key) {
  namespace oc = rpc::operator_console;
  console_ = oc::load_console_config(oc::default_console_config_path());
  table_ = std::make_unique<oc::CommandTable>(console_.mpc);
  parser_ = std::make_unique<oc::CommandParser>(*table_, console_.gains);
  factory_ =
      std::make_unique<oc::MessageFactory>(source, oc::MessageFactory::first_id_from_clock());
  signer_ = oc::signer_from(auth_key);
}

CommandSender::~CommandSender() = default;

CommandSender::Result CommandSender::send(rpc::bus::Bus& bus, const std::string& line) {
  Result r;
  const auto parsed = parser_->parse(line);
  if (!parsed.ok) {
    r.error = parsed.error;
    return r;
  }
  const auto out = factory_->make(parsed.request);
  rpc::operator_console::publish_outgoing(bus, out, signer_.get());
  r.ok = true;
  r.id = out.id;
  r.text = out.text;
  return r;
}

BusReader::BusReader(asio::io_service& io, rpc::bus::Bus& bus)
    : bus_(bus), fd_(io, ::dup(bus.fileno())) {
  wait();
}

void BusReader::wait() {
  fd_.async_wait(asio::posix::stream_descriptor::wait_read, [this](const std::error_code& ec) {
    if (ec) return;
    bus_.handle(0);
    wait();
  });
}

Ticker::Ticker(asio::io_service& io, double rate_hz, std::function<void()> fn)
    : timer_(io), period_us_(static_cast<int64_t>(1e6 / rate_hz)), fn_(std::move(fn)) {}

void Ticker::start() {
  fn_();
  timer_.expires_after(std::chrono::microseconds(period_us_));
  timer_.async_wait([this](const std::error_code& ec) {
    if (!ec) start();
  });
}

void init_server(Server& s) {
  s.clear_access_channels(websocketpp::log::alevel::all);
  s.clear_error_channels(websocketpp::log::elevel::all);
  s.init_asio();
  s.set_reuse_addr(true);
}

bool listen_loopback(Server& s, int port, const char* tag) {
  std::error_code ec;
  s.listen(asio::ip::tcp::endpoint(asio::ip::address_v4::loopback(), static_cast<uint16_t>(port)),
           ec);
  if (ec) {
    std::fprintf(stderr, "%s: cannot listen on 127.0.0.1:%d: %s\n", tag, port,
                 ec.message().c_str());
    return false;
  }
  s.start_accept();
  return true;
}

std::unique_ptr<asio::signal_set> stop_on_signals(Server& s, std::function<void()> close_clients) {
  auto sig = std::make_unique<asio::signal_set>(s.get_io_service(), SIGINT, SIGTERM);
  sig->async_wait([&s, close_clients](const std::error_code&, int) {
    s.stop_listening();
    close_clients();
    s.stop();
  });
  return sig;
}

void close_client(Server& s, const Hdl& c, const std::string& why) {
  std::error_code e;
  s.close(c, websocketpp::close::status::going_away, why, e);
}

}  // namespace rpc::live
