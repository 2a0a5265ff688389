#include "rpc/controller/state_machine.hpp"

#include <stdexcept>

namespace rpc::controller {
namespace {
const std::string kNone = "none";
}

State& StateMachine::add(std::unique_ptr<State> s) {
  if (!s) throw std::invalid_argument("StateMachine " + name_ + ": null state");
  if (find(s->name()) != nullptr) throw std::invalid_argument("StateMachine " + name_ + ": duplicate state " + s->name());
  states_.push_back(std::move(s));
  return *states_.back();
}

State* StateMachine::find(const std::string& name) const {
  for (const auto& s : states_) {
    if (s->name() == name) return s.get();
  }
  return nullptr;
}

void StateMachine::set_initial(const std::string& name) {
  initial_ = find(name);
  if (initial_ == nullptr) throw std::invalid_argument("StateMachine " + name_ + ": no state named " + name);
}

const std::string& StateMachine::current_name() const { return current_ != nullptr ? current_->name() : kNone; }

bool StateMachine::request(const std::string& target, const char** reason) {
  State* t = find(target);
  if (t == nullptr) {
    if (reason != nullptr) *reason = "no such state in this machine";
    return false;
  }
  if (current_ == nullptr || !current_->accepts_interrupt(target)) {
    if (reason != nullptr) *reason = "not accepted in the current state";
    return false;
  }
  requested_ = t;
  return true;
}

void StateMachine::enter(State* s, double now) {
  if (current_ != nullptr) current_->last_visit(now);
  current_ = s;
  s->t_enter_ = now;
  s->first_visit(now);
  ++transitions_;
}

void StateMachine::step(double now) {
  if (current_ == nullptr) {
    if (initial_ == nullptr) return;
    enter(initial_, now);
  }
  if (requested_ != nullptr) {
    State* r = requested_;
    requested_ = nullptr;
    enter(r, now);
  }
  current_->one_step(now);
  if (current_->end_of_state(now)) {
    State* next = find(current_->next_state());
    if (next != nullptr && next != current_) enter(next, now);
  }
}

}  // namespace rpc::controller
