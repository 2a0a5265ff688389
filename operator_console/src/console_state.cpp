#include "rpc/operator_console/console_state.hpp"

namespace rpc::operator_console {
namespace {

const char* ack_word(AckState s) {
  switch (s) {
    case AckState::kAccepted:
      return "ACCEPTED";
    case AckState::kRefused:
      return "REFUSED";
    case AckState::kPending:
      return "pending";
  }
  return "?";
}

}  // namespace

void ConsoleState::on_process_status(const rpc::process_status_t& s, int64_t now_us) {
  ProcessEntry& e = processes_[s.name];
  e.status = s;
  e.recv_us = now_us;
}

void ConsoleState::on_controller_status(const rpc::controller_status_t& s, int64_t now_us) {
  controller_ = s;
  controller_recv_us_ = now_us;
  for (SentEntry* e : {&last_command_, &last_gains_}) {
    if (!e->valid || e->ack.state != AckState::kPending) continue;
    const Ack a = match_controller_ack(e->sent, s);
    if (a.state == AckState::kPending) continue;
    e->ack = a;
    push_event("ack #" + std::to_string(e->sent.id) + " " + e->sent.text + ": " +
               ack_word(a.state) + (a.text.empty() ? "" : " (" + a.text + ")"));
  }
}

void ConsoleState::on_bridge_mode(int8_t mode, int64_t robot_utime, int64_t now_us) {
  bridge_mode_ = mode;
  bridge_recv_us_ = now_us;
  robot_utime_ = robot_utime;
  if (last_command_.valid && last_command_.ack.state == AckState::kPending) {
    const Ack a = match_bridge_ack(last_command_.sent, mode);
    if (a.state != AckState::kPending) last_command_.ack = a;
  }
}

void ConsoleState::on_sent(const Outgoing& out, int64_t now_us) {
  SentEntry& e = out.channel == Channel::kGains ? last_gains_ : last_command_;
  e.valid = true;
  e.sent = out;
  e.sent_us = now_us;
  e.ack = Ack{};
  push_event("sent #" + std::to_string(out.id) + " " + channel_name(out.channel) + " " + out.text);
}

void ConsoleState::on_refused(const std::string& line, const std::string& reason,
                              int64_t /*now_us*/) {
  last_refusal_ = "'" + line + "': " + reason;
  push_event("REFUSED " + last_refusal_);
}

void ConsoleState::on_notice(const std::string& text, int64_t /*now_us*/) { push_event(text); }

void ConsoleState::push_event(std::string text) {
  events_.push_front(std::move(text));
  while (events_.size() > kMaxEvents) events_.pop_back();
}

}  // namespace rpc::operator_console
