#include "rpc/node/node.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "rpc/bus/typed.hpp"
#include "rpc/runtime/clock.hpp"

namespace rpc::node {

Node::Node(NodeContext& ctx, const char* kind, int stats_window)
    : bus_(ctx.bus),
      name_(ctx.args.name.empty() ? std::string(kind) : ctx.args.name),
      in_process_(ctx.in_process),
      log_(name_.c_str()),
      status_(ctx.bus, name_, stats_window) {}

void Node::poll(int64_t now_mono_us) { status_.maybe_publish(now_mono_us); }

void Node::reject_input(rpc::bus::ChannelStats& channel, const char* why) {
  bus_.stats().count(channel, rpc::bus::Reject::kInvalid);
  status_.stats().set_error(why);
  status_.urgent();
}

void Node::stop() {
  status_.set_state(rpc::runtime::ProcessState::kStopping);
  status_.publish();
}

StatusReporter::StatusReporter(rpc::bus::Bus& bus, std::string name, int window, double rate_hz)
    : bus_(bus), stats_(window), period_us_(static_cast<int64_t>(std::llround(1e6 / rate_hz))) {
  msg_.name = std::move(name);
  msg_.pid = static_cast<int32_t>(::getpid());
}

void StatusReporter::set_state(rpc::runtime::ProcessState s) {
  if (s != stats_.state()) urgent_ = true;
  stats_.set_state(s);
}

bool StatusReporter::maybe_publish(int64_t now) {
  if (now < next_due_us()) return false;
  publish();
  return true;
}

void StatusReporter::publish() {
  const int64_t now = rpc::runtime::mono_us();
  stats_.fill(snapshot_);
  msg_.utime = snapshot_.utime;
  msg_.seq = snapshot_.seq;
  msg_.wall_utime = rpc::runtime::wall_us();
  msg_.state = static_cast<int8_t>(snapshot_.state);
  msg_.loop_rate_hz = snapshot_.loop_rate_hz;
  msg_.compute_p50_us = snapshot_.compute_p50_us;
  msg_.compute_p99_us = snapshot_.compute_p99_us;
  msg_.compute_max_us = snapshot_.compute_max_us;
  msg_.ticks = snapshot_.ticks;
  msg_.deadline_misses = snapshot_.deadline_misses;
  msg_.messages_dropped = snapshot_.dropped;
  msg_.last_error = snapshot_.last_error;
  int64_t transport_rejected = 0;
  msg_.rejection_channel.clear();
  msg_.rejection_reason.clear();
  msg_.rejection_count.clear();
  for (const auto& ch : bus_.stats().all()) {
    for (std::size_t r = 0; r < rpc::bus::kNumRejects; ++r) {
      if (ch->rejected[r] == 0) continue;
      transport_rejected += ch->rejected[r];
      msg_.rejection_channel.push_back(ch->channel);
      msg_.rejection_reason.push_back(rpc::bus::to_string(static_cast<rpc::bus::Reject>(r)));
      msg_.rejection_count.push_back(ch->rejected[r]);
    }
  }
  msg_.num_rejections = static_cast<int16_t>(msg_.rejection_count.size());
  msg_.messages_rejected = snapshot_.rejected + transport_rejected;
  rpc::bus::publish(bus_, "PROCESS_STATUS", msg_);
  last_us_ = now;
  next_us_ = now + period_us_;
  urgent_ = false;
}

}  // namespace rpc::node
