#include "rpc/controller/controller_node.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "rpc/auth/typed.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/codec/codec.hpp"
#include "rpc/controller/manipulation_states.hpp"
#include "rpc/controller/mpc_messages.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/runtime/clock.hpp"

namespace rpc::controller {

using rpc::codec::seconds;
using rpc::runtime::ProcessState;

ControllerNode::ControllerNode(rpc::node::NodeContext& ctx, const ControllerConfig& cfg, Input input)
    : Node(ctx, "controller", 4000),
      arch_(cfg),
      interrupts_(arch_),
      input_(input),
      state_ch_(&bus().stats().channel(input == Input::kState ? "STATE" : "SENSORS")),
      events_ch_(&bus().stats().channel("OPERATOR")) {
  const auto& model = arch_.robot().model();
  nj_ = static_cast<int>(model.joints().size());
  const int nf = static_cast<int>(cfg.contacts.size());
  omega_ = cfg.com_height > 0.0 ? std::sqrt(cfg.gravity / cfg.com_height) : 0.0;
  state_.resize(nj_, nf);
  parked_state_.resize(nj_, nf);
  sensors_.resize(nj_, nf);
  truth_.resize(nf);
  q_ = rpc::model::neutral_configuration(model);
  v_.setZero(model.nv());
  cmd_.resize(nj_);
  rpc::codec::to_msg(cmd_, cmd_msg_);
  if (arch_.walking() != nullptr) incoming_.reserve(cfg.walking.max_steps, 64 * cfg.walking.max_steps + 64);
  status_msg_.wbc = arch_.wbc().name();
  status_msg_.contact_force_des.assign(arch_.tci().contacts().size(), std::vector<double>(3, 0.0));
  {  // hands: sized once (the status is published every tick without allocating)
    const std::size_t nh = arch_.hands().size();
    status_msg_.num_hands = static_cast<int8_t>(nh);
    status_msg_.hand_frame.resize(nh);
    for (std::size_t i = 0; i < nh; ++i) status_msg_.hand_frame[i] = arch_.hand_frame(static_cast<int>(i));
    status_msg_.hand_target_pos.assign(nh, std::vector<double>(3, 0.0));
    status_msg_.hand_target_quat.assign(nh, std::vector<double>(4, 0.0));
    status_msg_.hand_pos.assign(nh, std::vector<double>(3, 0.0));
  }
  if (const MpcCoordinator* mpc = arch_.mpc()) {
    size_mpc_plan(mpc_plan_msg_, mpc->config().horizon, mpc->config().dt, mpc->num_feet());
    if (mpc->remote()) {
      const int nj = mpc->config().predicted_inertia ? static_cast<int>(mpc->joint_plan().rows()) : 0;
      size_mpc_request(mpc_request_msg_, mpc->num_feet(), nj, mpc->config().horizon + 1);
      rpc::bus::subscribe<rpc::mpc_plan_t>(bus(), "MPC_PLAN", [this](const rpc::mpc_plan_t& m) { on_mpc_plan(m); },
                                           rpc::bus::kOnePublisher);
    }
  }
  if (input == Input::kGroundTruth) {
    rpc::bus::subscribe<rpc::sensors_t>(bus(), "SENSORS", [this](const rpc::sensors_t& m) { on_sensors(m); },
                                        rpc::bus::kOnePublisher);
    rpc::bus::subscribe<rpc::ground_truth_t>(bus(), "GROUND_TRUTH", [this](const rpc::ground_truth_t& m) { on_truth(m); },
                                             rpc::bus::kOnePublisher);
  } else {
    rpc::bus::subscribe<rpc::state_t>(bus(), "STATE", [this](const rpc::state_t& m) { on_state(m); },
                                      rpc::bus::kOnePublisher);
  }
  if (ctx.args.has("auth-key")) {
    const rpc::auth::Key key = rpc::auth::load_key(ctx.args.get("auth-key"));
    signer_ = std::make_unique<rpc::auth::Signer>(key);
    operator_auth_ = std::make_unique<rpc::auth::Verifier>(key);
    gains_auth_ = std::make_unique<rpc::auth::Verifier>(key);
    teleop_auth_ = std::make_unique<rpc::auth::Verifier>(key);
  }
  rpc::bus::subscribe<rpc::operator_command_t>(bus(), "OPERATOR", [this](const rpc::operator_command_t& m,
                                                                         const rpc::bus::RawMessage& raw) {
    if (authenticated(operator_auth_.get(), raw)) queue_or_apply(operators_, m, &ControllerNode::apply_operator);
  });
  rpc::bus::subscribe<rpc::task_gains_t>(bus(), "GAINS", [this](const rpc::task_gains_t& m, const rpc::bus::RawMessage& raw) {
    if (authenticated(gains_auth_.get(), raw)) queue_or_apply(gains_, m, &ControllerNode::apply_gains);
  });
  rpc::bus::subscribe<rpc::teleop_target_t>(bus(), "TELEOP", [this](const rpc::teleop_target_t& m,
                                                                    const rpc::bus::RawMessage& raw) {
    if (authenticated(teleop_auth_.get(), raw)) queue_or_apply(teleops_, m, &ControllerNode::apply_teleop);
  });
  rpc::bus::subscribe<rpc::locomotion_plan_t>(bus(), "LOCOMOTION_PLAN", [this](const rpc::locomotion_plan_t& m) { on_plan(m); },
                                                rpc::bus::kOnePublisher);
}

std::unique_ptr<rpc::node::Node> ControllerNode::make(rpc::node::NodeContext& ctx) {
  ControllerConfig cfg = load_controller_config(ctx.args.config);
  if (ctx.args.has("wbc")) {  // --wbc ihwbc|wbic overrides the file
    cfg.wbc = ctx.args.get("wbc");
    if (cfg.wbc != "ihwbc" && cfg.wbc != "wbic") throw std::invalid_argument("--wbc: expected ihwbc or wbic");
  }
  if (ctx.args.has("mpc-inertia")) {  // --mpc-inertia nominal|predicted overrides mpc.inertia
    const std::string i = ctx.args.get("mpc-inertia");
    if (i != "nominal" && i != "predicted") throw std::invalid_argument("--mpc-inertia: expected nominal or predicted");
    cfg.mpc.predicted_inertia = i == "predicted";
  }
  if (ctx.args.has("mpc-process")) {  // --mpc-process true|false overrides mpc.process.enabled
    const std::string p = ctx.args.get("mpc-process");
    if (p != "true" && p != "false") throw std::invalid_argument("--mpc-process: expected true or false");
    if (p == "true" && !cfg.mpc.enabled()) throw std::invalid_argument("--mpc-process: " + cfg.file + " has no mpc: section");
    cfg.mpc.process = p == "true";
  }
  if (ctx.args.has("mpc-plan-timeout")) {  // --mpc-plan-timeout S overrides mpc.process.plan_timeout
    const std::string a = ctx.args.get("mpc-plan-timeout");
    char* end = nullptr;
    const double v = std::strtod(a.c_str(), &end);
    if (end == a.c_str() || *end != '\0' || !(v > 0.0) || v > 1.5) {
      throw std::invalid_argument("--mpc-plan-timeout: expected seconds in (0, 1.5], got '" + a + "'");
    }
    cfg.mpc.process_timeout = v;
  }
  const std::string input = ctx.args.get("input", "state");
  if (input != "state" && input != "ground_truth") throw std::invalid_argument("--input: expected state or ground_truth");
  return std::make_unique<ControllerNode>(ctx, cfg, input == "state" ? Input::kState : Input::kGroundTruth);
}

void ControllerNode::start() {
  status().set_state(ProcessState::kRunning);
  log().info("%s with %s, %d joints; waiting for %s", arch_.config().robot.c_str(), arch_.wbc().name(), nj_,
             input_ == Input::kState ? "STATE" : "SENSORS + GROUND_TRUTH");
}

void ControllerNode::stop() {
  log().info("stopped after %lld ticks (%lld WBC failures, %lld late events)", static_cast<long long>(ticks_),
             static_cast<long long>(arch_.wbc_failures()), static_cast<long long>(late_events_));
  Node::stop();
}

// ---- inputs ----------------------------------------------------------------------------------
void ControllerNode::on_state(const rpc::state_t& m) {
  if (!rpc::codec::from_msg(m, state_)) {
    reject_input(*state_ch_, "STATE rejected: joint or foot count is not the robot's");
    return;
  }
  if (parked_) return;  // the held tick runs first (and this one is its repeat or its successor)
  if (last_utime_ >= 0 && state_.seq == last_seq_ && state_.utime == last_utime_) {
    send_command();  // lockstep repeat of tick k: same answer
    return;
  }
  if (last_utime_ >= 0 && (state_.seq <= last_seq_ || state_.utime <= last_utime_)) {
    reject_input(*state_ch_, "STATE rejected: stale or out of order (seq/utime not increasing)");
    return;
  }
  tick(state_);
}

void ControllerNode::on_sensors(const rpc::sensors_t& m) {
  if (!rpc::codec::from_msg(m, sensors_)) {
    reject_input(*state_ch_, "SENSORS rejected: joint or foot count is not the robot's");
    return;
  }
  have_sensors_ = true;
  try_ground_truth_tick();
}

void ControllerNode::on_truth(const rpc::ground_truth_t& m) {
  if (!rpc::codec::from_msg(m, truth_)) {
    reject_input(bus().stats().channel("GROUND_TRUTH"), "GROUND_TRUTH rejected: foot count is not the robot's");
    return;
  }
  have_truth_ = true;
  try_ground_truth_tick();
}

// The pair SENSORS(k) + GROUND_TRUTH(k) as a RobotState, in the preallocated state_.
void ControllerNode::try_ground_truth_tick() {
  if (!have_sensors_ || !have_truth_ || sensors_.seq != truth_.seq || parked_) return;
  if (last_utime_ >= 0 && sensors_.seq == last_seq_ && sensors_.utime == last_utime_) {
    send_command();
    return;
  }
  if (last_utime_ >= 0 && sensors_.seq <= last_seq_) return;
  state_.utime = sensors_.utime;
  state_.seq = sensors_.seq;
  state_.base_pos_W = truth_.base_pos_W;
  state_.base_quat_WB = truth_.base_quat_WB;
  state_.base_lin_vel_W = truth_.base_lin_vel_W;
  state_.base_ang_vel_W = truth_.base_ang_vel_W;
  state_.q = sensors_.q;
  state_.qd = sensors_.qd;
  state_.foot_contact = truth_.foot_contact;
  state_.com_W = truth_.com_W;
  state_.com_vel_W = truth_.com_vel_W;
  tick(state_);
}

// ---- the tick ---------------------------------------------------------------------------------
void ControllerNode::tick(const rpc::interface::RobotState& s) {
  now_ = seconds(s.utime);
  apply_due_events(s.utime);
  WalkingCoordinator* walk = arch_.walking();
  if (walk != nullptr && walk->plan_due(now_)) {
    parked_state_ = s;  // wait for the plan (lockstep handshake), see the header
    parked_ = true;
    parked_deadline_us_ = rpc::runtime::mono_us() + static_cast<int64_t>(arch_.config().walking.plan_timeout * 1e6);
    return;
  }
  if (MpcCoordinator* mpc = arch_.mpc(); mpc != nullptr && mpc->request_due(now_)) {
    publish_mpc_request(s);  // and wait for its MPC_PLAN (the walking plan's handshake)
    parked_state_ = s;
    parked_ = parked_mpc_ = true;
    parked_deadline_us_ = rpc::runtime::mono_us() + static_cast<int64_t>(mpc->config().process_timeout * 1e6);
    return;
  }
  if (walk != nullptr && s.num_feet() >= 2) walk->set_measured_contacts(s.foot_contact[0] != 0, s.foot_contact[1] != 0);
  if (MpcCoordinator* mpc = arch_.mpc()) mpc->set_measured_contacts(s.foot_contact.data(), s.num_feet());
  if (!s.to_generalized(arch_.robot().model().floating_base(), q_, v_)) {
    reject_input(*state_ch_, "STATE rejected: NaN/Inf or a base quaternion that is not unit");
    return;
  }
  auto& stats = status().stats();
  if (last_seq_ > 0 && s.seq > last_seq_ + 1) stats.add_dropped(s.seq - last_seq_ - 1);
  last_seq_ = s.seq;
  last_utime_ = s.utime;
  stats.tick_begin();
  const bool ok = arch_.update(now_, q_, v_);
  stats.tick_end();
  stats.set_robot_tick(s.utime, s.seq);
  ++ticks_;
  if (!ok) stats.set_error("WBC QP failed: previous command kept");
  publish_command(s);
  if (arch_.mpc() != nullptr && arch_.mpc()->take_plan()) publish_mpc_plan(s);
  if (s.utime >= next_status_utime_) {
    publish_controller_status(s.utime, s.seq);
    next_status_utime_ = s.utime + kStatusPeriodUs;
  }
  publish_plan_request();
}

void ControllerNode::publish_command(const rpc::interface::RobotState& s) {
  cmd_.utime = s.utime;
  cmd_.seq = s.seq;
  cmd_.damping = !arch_.has_command();
  cmd_.q_des = arch_.q_des();
  cmd_.qd_des = arch_.qd_des();
  cmd_.kp = arch_.kp();
  cmd_.kd = arch_.kd();
  cmd_.tau_ff = arch_.tau_ff();
  rpc::codec::to_msg(cmd_, cmd_msg_);
  send_command();
}

void ControllerNode::send_command() { rpc::auth::publish(bus(), "JOINT_COMMAND", cmd_msg_, signer_.get()); }

bool ControllerNode::authenticated(rpc::auth::Verifier* v, const rpc::bus::RawMessage& raw) {
  if (v == nullptr) return true;
  const rpc::auth::Verdict verdict = v->verify(raw.channel, raw.data, raw.size);
  if (verdict == rpc::auth::Verdict::kOk) return true;
  char why[128];
  std::snprintf(why, sizeof(why), "%.*s refused: %s", static_cast<int>(raw.channel.size()), raw.channel.data(),
                rpc::auth::to_string(verdict));
  reject_input(bus().stats().channel(raw.channel), why);
  log().warn("%s", why);
  return false;
}

void ControllerNode::poll(int64_t now_mono_us) {
  if (parked_) run_parked_tick(now_mono_us);
  Node::poll(now_mono_us);
}

int64_t ControllerNode::wakeup_us() const {
  const int64_t w = Node::wakeup_us();
  return parked_ ? std::min(w, parked_deadline_us_) : w;
}

void ControllerNode::run_parked_tick(int64_t now_mono_us) {
  if (parked_mpc_) {
    MpcCoordinator* mpc = arch_.mpc();
    if (mpc->awaiting_plan() && now_mono_us < parked_deadline_us_) return;
    if (mpc->awaiting_plan()) {
      mpc->plan_missed();
      status().stats().set_error("no MPC_PLAN in time: previous MPC forces kept");
      log().warn("no MPC_PLAN for request %d within %.3f s (%d in a row, %lld in all)", mpc->request_id(),
                 mpc->config().process_timeout, mpc->consecutive_misses() + 1, static_cast<long long>(mpc->plan_misses() + 1));
    }
    parked_ = parked_mpc_ = false;
    tick(parked_state_);
    if (mpc->process_lost() && mpc->consecutive_misses() == mpc->config().process_max_misses) {
      status().stats().set_error("rpc_mpc lost: MPC locomotion stopping (feet down, Balance)");
      log().error("%d MPC plans missed in a row: mpc-stop (feet down, Balance)", mpc->consecutive_misses());
    }
    return;
  }
  WalkingCoordinator* walk = arch_.walking();
  if (walk->awaiting_plan() && now_mono_us < parked_deadline_us_) return;
  if (walk->awaiting_plan()) {
    walk->reject("the planner did not answer before the plan start");
    status().stats().set_error("walk refused: no LOCOMOTION_PLAN before the plan start");
    log().warn("no LOCOMOTION_PLAN for request %d: staying in Balance", walk->pending_id());
  }
  parked_ = false;
  tick(parked_state_);
}

// ---- events -----------------------------------------------------------------------------------
template <class Msg>
void ControllerNode::queue_or_apply(rpc::node::EventQueue<Msg>& q, const Msg& m,
                                    void (ControllerNode::*apply)(const Msg&)) {
  if (m.effect_utime <= 0) {
    (this->*apply)(m);
    return;
  }
  if (last_utime_ >= 0 && m.effect_utime <= last_utime_) ++late_events_;  // applies at the next tick
  if (!q.push(m.effect_utime, m)) reject_input(*events_ch_, "event refused: more than 32 events pending");
}

void ControllerNode::apply_due_events(int64_t utime) {
  operators_.pop_due(utime, [this](const rpc::operator_command_t& m) { apply_operator(m); });
  gains_.pop_due(utime, [this](const rpc::task_gains_t& m) { apply_gains(m); });
  teleops_.pop_due(utime, [this](const rpc::teleop_target_t& m) { apply_teleop(m); });
}

void ControllerNode::apply_operator(const rpc::operator_command_t& m) {
  const char* reason = "";
  const int n = std::min<int>(m.num_values, static_cast<int>(m.values.size()));
  const bool ok = interrupts_.handle(m.command, m.values.data(), n, now_, &reason);
  status_msg_.last_operator_id = m.command_id;
  status_msg_.last_operator_command = m.command;
  status_msg_.last_operator_accepted = ok;
  status_msg_.last_operator_reason = reason;
  log().info("operator '%s' (id %d): %s%s%s", m.command.c_str(), m.command_id, ok ? "accepted" : "refused",
             reason[0] != '\0' ? ": " : "", reason);
  publish_controller_status(last_utime_ < 0 ? 0 : last_utime_, last_seq_);  // acknowledge now
  publish_plan_request();
}

void ControllerNode::apply_gains(const rpc::task_gains_t& m) {
  const int n = std::min<int>(m.num_values, static_cast<int>(m.values.size()));
  arch_.gains().apply(m.request_id, m.task, m.field, m.values.data(), n, m.ramp_time, now_);
  status_msg_.last_gains_request_id = arch_.gains().last_request_id();
  status_msg_.last_gains_ok = arch_.gains().last_ok();
  status_msg_.last_gains_reply = arch_.gains().reply();
  log().info("gains request %d: %s", m.request_id, arch_.gains().reply());
  publish_controller_status(last_utime_ < 0 ? 0 : last_utime_, last_seq_);  // acknowledge now
}

void ControllerNode::apply_teleop(const rpc::teleop_target_t& m) {
  // Acknowledged in CONTROLLER_STATUS (last_teleop_*), published now.
  const char* reason = take_teleop(m);
  status_msg_.last_teleop_seq = m.seq;
  status_msg_.last_teleop_accepted = reason == nullptr;
  status_msg_.last_teleop_reason = reason == nullptr ? "" : reason;
  if (reason != nullptr) {
    reject_input(bus().stats().channel("TELEOP"), reason);
    log().warn("TELEOP for '%s' refused: %s", m.frame.c_str(), reason);
  }
  publish_controller_status(last_utime_ < 0 ? 0 : last_utime_, last_seq_);
}

const char* ControllerNode::take_teleop(const rpc::teleop_target_t& m) {
  const int hand = arch_.hand_index(m.frame);
  if (hand < 0) return "TELEOP refused: no such hand";
  HandTrajectoryManager& h = *arch_.hands()[static_cast<std::size_t>(hand)];
  const Eigen::Vector3d p(m.target.pos[0], m.target.pos[1], m.target.pos[2]);
  Eigen::Quaterniond q(m.target.quat[0], m.target.quat[1], m.target.quat[2], m.target.quat[3]);
  // duration < 0: the default (1 s); 0: immediate (one servo tick); else as given.
  const double duration = m.duration < 0.0 ? 1.0 : std::max(m.duration, 1e-3);
  if (!p.allFinite() || !q.coeffs().allFinite() || !std::isfinite(duration)) return "TELEOP refused: NaN/Inf";
  if (m.reference != "world" && m.reference != "torso" && !m.reference.empty())
    return "TELEOP refused: reference must be world or torso";
  const bool keep_orientation = q.coeffs().isZero(0.0);  // quat (0, 0, 0, 0): keep the target's
  // The target's frame (TELEOP.reference; empty: the hand's own) to the hand's reference frame.
  Eigen::Vector3d p_ref = p;
  if (h.torso_reference() && m.reference == "world") {
    world_to_torso(arch_, p_ref, q);
  } else if (!h.torso_reference() && m.reference == "torso") {
    torso_to_world(arch_, p_ref, q);
  }
  if (keep_orientation) q = h.target_ori();
  const char* reason = nullptr;
  if (!reach_to(arch_, hand, p_ref, q, duration, now_, &reason)) return reason;
  if (m.gripper >= 0.0) arch_.set_gripper(m.gripper > 0.5, now_);
  return nullptr;
}

// ---- walking plans ---------------------------------------------------------------------------
void ControllerNode::publish_plan_request() {
  WalkingCoordinator* walk = arch_.walking();
  if (walk == nullptr || !walk->take_request(request_)) return;
  request_.seq = last_seq_;
  rpc::codec::to_msg(request_, request_msg_);
  rpc::bus::publish(bus(), "PLAN_REQUEST", request_msg_);
  log().info("PLAN_REQUEST %d '%s', plan start %.3f s", request_.request_id, rpc::planning::to_string(request_.command),
             request_.t_start);
}

void ControllerNode::on_plan(const rpc::locomotion_plan_t& m) {
  WalkingCoordinator* walk = arch_.walking();
  if (walk == nullptr || !walk->awaiting_plan() || m.request_id != walk->pending_id()) return;
  if (!m.accepted) {
    walk->reject("the planner rejected the request");
    log().warn("plan %d rejected by the planner: %s", m.request_id, m.reason.c_str());
    status_msg_.last_operator_accepted = false;
    plan_reason_ = "planner: " + m.reason;
    status_msg_.last_operator_reason = plan_reason_;
    next_status_utime_ = 0;
    return;
  }
  const char* reason = "";
  if (!rpc::codec::from_msg(m, incoming_)) {
    walk->reject("malformed plan");
    reject_input(bus().stats().channel("LOCOMOTION_PLAN"), "LOCOMOTION_PLAN refused: inconsistent counts");
    return;
  }
  if (!walk->deliver(incoming_, &reason)) {
    walk->reject(reason);
    log().warn("plan %d refused: %s", m.request_id, reason);
    return;
  }
  log().info("plan %d: %d footsteps, %.2f s", m.request_id, static_cast<int>(m.num_footsteps), m.duration);
}

// ---- MPC in its own process -------------------------------------------------------------------
void ControllerNode::publish_mpc_request(const rpc::interface::RobotState& s) {
  request_to_msg(*arch_.mpc(), mpc_request_msg_);
  mpc_request_msg_.utime = s.utime;
  mpc_request_msg_.seq = s.seq;
  rpc::bus::publish(bus(), "MPC_REQUEST", mpc_request_msg_);
}

void ControllerNode::on_mpc_plan(const rpc::mpc_plan_t& m) {
  MpcCoordinator* mpc = arch_.mpc();
  if (!parked_mpc_ || !mpc->awaiting_plan() || m.request_id != mpc->request_id()) return;  // late or not ours
  if (const char* why = plan_from_msg(m, mpc->config().horizon, mpc->num_feet(), mpc->incoming())) {
    reject_input(bus().stats().channel("MPC_PLAN"), why);
    return;  // (the held tick times out)
  }
  mpc->plan_received();
  parked_ = parked_mpc_ = false;
  tick(parked_state_);  // the held tick, now
}

// ---- status -----------------------------------------------------------------------------------
void ControllerNode::publish_controller_status(int64_t utime, int64_t seq) {
  auto& st = status_msg_;
  st.utime = utime;
  st.seq = seq;
  st.locomotion_state = arch_.locomotion().current_name();
  st.manipulation_state = arch_.manipulation().current_name();
  const auto& tci = arch_.tci();
  st.num_feet = static_cast<int8_t>(tci.contacts().size());
  st.contact.resize(tci.contacts().size());
  for (std::size_t i = 0; i < tci.contacts().size(); ++i) st.contact[i] = tci.contacts()[i]->max_normal_force() > 1e-6;
  {  // the WBC's reaction forces: each contact's block starts with its world-frame force
    const Eigen::VectorXd& F = arch_.wbc().reaction_forces();
    Eigen::Index at = 0;
    for (std::size_t i = 0; i < tci.contacts().size(); ++i) {
      const int d = tci.contacts()[i]->dim();
      for (int k = 0; k < 3; ++k) st.contact_force_des[i][static_cast<std::size_t>(k)] = at + d <= F.size() ? F[at + k] : 0.0;
      at += d;
    }
  }
  const Eigen::Vector3d c = arch_.robot().com();
  Eigen::Vector3d cd = c;
  if (auto* fb = arch_.floating_base()) cd.head(fb->com_task().dim()) = fb->com_task().desired_pos();
  // DCM: measured xi = c + cdot / omega (omega from the robot's com_height and the model's
  // gravity); desired = the plan's DCM while walking.
  const Eigen::Vector3d xi = omega_ > 0.0 ? Eigen::Vector3d(c + arch_.robot().com_velocity() / omega_) : c;
  const WalkingCoordinator* walk = arch_.walking();
  const Eigen::Vector3d xi_des = walk != nullptr && walk->walking() ? walk->dcm_des(now_) : cd;
  for (int k = 0; k < 3; ++k) {
    st.com_act[k] = c[k];
    st.com_des[k] = cd[k];
    st.dcm_act[k] = xi[k];
    st.dcm_des[k] = xi_des[k];
  }
  // MPC: the operator's velocity target, and the measured heading-frame CoM velocity and yaw rate
  const MpcCoordinator* mpc = arch_.mpc();
  const Eigen::VectorXd& q = arch_.q();
  if (q.size() >= 7 && arch_.robot().model().floating_base()) {
    const Eigen::Matrix3d R = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    const Eigen::Vector3d vc = arch_.robot().com_velocity();
    const Eigen::Vector3d w_W = R * arch_.v().segment<3>(3);
    st.mpc_velocity_measured[0] = std::cos(yaw) * vc.x() + std::sin(yaw) * vc.y();
    st.mpc_velocity_measured[1] = -std::sin(yaw) * vc.x() + std::cos(yaw) * vc.y();
    st.mpc_velocity_measured[2] = w_W.z();
  }
  for (int k = 0; k < 3; ++k) st.mpc_velocity_command[k] = mpc != nullptr ? mpc->velocity_target()[k] : 0.0;
  for (int i = 0; i < static_cast<int>(arch_.hands().size()); ++i) {
    const HandTrajectoryManager& h = *arch_.hands()[static_cast<std::size_t>(i)];
    Eigen::Vector3d p = h.target_pos();
    Eigen::Quaterniond o = h.target_ori();
    Eigen::Vector3d hand_p;  // measured, in the hand's reference frame
    Eigen::Quaterniond hand_q;
    hand_pose(arch_, i, hand_p, hand_q);
    if (h.torso_reference()) {  // torso -> world at the current torso pose
      torso_to_world(arch_, p, o);
      torso_to_world(arch_, hand_p, hand_q);
    }
    auto& tp = st.hand_target_pos[static_cast<std::size_t>(i)];
    auto& tq = st.hand_target_quat[static_cast<std::size_t>(i)];
    auto& hp = st.hand_pos[static_cast<std::size_t>(i)];
    for (int k = 0; k < 3; ++k) {
      tp[static_cast<std::size_t>(k)] = p[k];
      hp[static_cast<std::size_t>(k)] = hand_p[k];
    }
    tq[0] = o.w();
    tq[1] = o.x();
    tq[2] = o.y();
    tq[3] = o.z();
  }
  st.qp_status = static_cast<int8_t>(arch_.wbc().status());
  st.qp_solve_us = arch_.last_solve_us();
  st.qp_failures = static_cast<int32_t>(arch_.wbc_failures());
  rpc::bus::publish(bus(), "CONTROLLER_STATUS", st);
}

// ---- MPC_PLAN -----------------------------------------------------------------------------------
void ControllerNode::publish_mpc_plan(const rpc::interface::RobotState& s) {
  const MpcCoordinator& mpc = *arch_.mpc();
  fill_mpc_plan(mpc.mpc(), mpc.velocity_command(), mpc_plan_msg_);
  mpc_plan_msg_.utime = s.utime;
  mpc_plan_msg_.seq = s.seq;
  mpc_plan_msg_.request_id = 0;
  rpc::bus::publish(bus(), "MPC_PLAN", mpc_plan_msg_);
}

}  // namespace rpc::controller
