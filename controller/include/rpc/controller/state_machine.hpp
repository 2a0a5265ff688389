// StateMachine framework of the paper: a state has a declared lifecycle
//   first_visit()  once on entry (plan trajectories from the current state),
//   one_step()     every control tick while active,
//   end_of_state() true when its own termination condition holds,
//   last_visit()   once on exit,
//   next_state()   where it goes when end_of_state() (empty: stays),
// and the machine moves between states by name. Transitions are data: a state
// names its successor, and an interrupt (operator command) may request any
// state that declares it accepts being entered from the current one.
// Real-time safety: step() and request() do not allocate (states are created
// at configuration time; names are compared, never built).
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace rpc::controller {

class State {
 public:
  explicit State(std::string name) : name_(std::move(name)) {}
  virtual ~State() = default;
  State(const State&) = delete;
  State& operator=(const State&) = delete;

  const std::string& name() const { return name_; }
  /// Time since this state was entered [s].
  double elapsed(double now) const { return now - t_enter_; }

  virtual void first_visit(double now) = 0;
  virtual void one_step(double now) = 0;
  virtual bool end_of_state(double now) const = 0;
  virtual void last_visit(double /*now*/) {}
  virtual const std::string& next_state() const { return name_; }
  /// Whether an interrupt may switch from this state to `target` now.
  virtual bool accepts_interrupt(const std::string& /*target*/) const { return false; }

 private:
  friend class StateMachine;
  std::string name_;
  double t_enter_ = 0.0;
};

class StateMachine {
 public:
  explicit StateMachine(std::string name) : name_(std::move(name)) {}

  State& add(std::unique_ptr<State> s);
  /// Sets the initial state (entered on the first step()). Throws if unknown.
  void set_initial(const std::string& name);
  /// Runs one tick: enters the initial/requested state if needed, calls
  /// one_step(), and follows end_of_state() -> next_state().
  void step(double now);
  /// Asks for a transition at the next step(). Returns false (with a reason)
  /// when the target is unknown or the current state does not accept it.
  bool request(const std::string& target, const char** reason);

  const State* current() const { return current_; }
  const std::string& current_name() const;
  const std::string& name() const { return name_; }
  State* find(const std::string& name) const;
  int transitions() const { return transitions_; }

 private:
  void enter(State* s, double now);

  std::string name_;
  std::vector<std::unique_ptr<State>> states_;
  State* current_ = nullptr;
  State* initial_ = nullptr;
  State* requested_ = nullptr;
  int transitions_ = 0;
};

}  // namespace rpc::controller
