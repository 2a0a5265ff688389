// controller --config config/controller/<robot>.yaml [--input state|ground_truth] [--wbc ihwbc|wbic]
//            [--lcm URL] [--name NAME]
//
// Event-driven: every STATE (or, with --input ground_truth, every matching
// SENSORS + GROUND_TRUTH pair) runs one ControlArchitecture tick and publishes
// JOINT_COMMAND with the tick's seq and utime. OPERATOR -> InterruptHandler,
// GAINS -> TaskGainHandler, TELEOP -> hand targets; CONTROLLER_STATUS every
// 20 ms of robot time, PROCESS_STATUS at 10 Hz.
// Walking: an accepted walk command makes the WalkingCoordinator fill a plan
// request, published here as PLAN_REQUEST (t_plan_start = tick time + margin);
// LOCOMOTION_PLAN with that request_id is delivered to it. Lockstep handshake:
// the first tick with utime >= t_plan_start is held (no JOINT_COMMAND, so the
// sim waits) until the plan arrived or walking.plan_timeout wall seconds passed
// (then the walk is refused and the tick runs in Balance). Every earlier tick
// runs normally, so a run is reproducible whatever the planner's latency.
// Measured foot contacts (STATE / GROUND_TRUTH foot_contact[0] = left, [1] =
// right) feed the early-touchdown detection.
#include <cmath>
#include <cstdio>

#include "rpc/controller/control_architecture.hpp"
#include "rpc/controller/interrupt_handler.hpp"
#include "rpc/controller/locomotion_states.hpp"
#include "rpc/controller/manipulation_states.hpp"
#include "plan_codec.hpp"
#include "rpc/controller_status_t.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/runtime/lcm_node.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/loop_stats.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/shutdown.hpp"
#include "rpc/runtime/status_publisher.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/state_t.hpp"
#include "rpc/task_gains_t.hpp"
#include "rpc/teleop_target_t.hpp"

namespace {

using namespace rpc::runtime;
using rpc::controller::ControlArchitecture;

class ControllerProcess {
 public:
  ControllerProcess(const rpc::controller::ControllerConfig& cfg, const ProcessArgs& args)
      : arch_(cfg), interrupts_(arch_), node_(args.lcm_url), stats_(4000), status_(node_, stats_, args.name) {
    const auto& model = arch_.robot().model();
    q_ = rpc::model::neutral_configuration(model);
    v_.setZero(model.nv());
    nj_ = static_cast<int>(model.joints().size());
    cmd_.num_joints = static_cast<int16_t>(nj_);
    for (auto* f : {&cmd_.q_des, &cmd_.qd_des, &cmd_.kp, &cmd_.kd, &cmd_.tau_ff}) f->assign(static_cast<std::size_t>(nj_), 0.0);
    if (args.get("input", "state") == "ground_truth") {
      node_.subscribe<rpc::sensors_t>("SENSORS", [this](const rpc::sensors_t& s, const RxInfo&) {
        sensors_ = s;
        try_ground_truth_tick();
      });
      node_.subscribe<rpc::ground_truth_t>("GROUND_TRUTH", [this](const rpc::ground_truth_t& g, const RxInfo&) {
        truth_ = g;
        try_ground_truth_tick();
      });
    } else {
      node_.subscribe<rpc::state_t>("STATE", [this](const rpc::state_t& s, const RxInfo&) { on_state(s); });
    }
    node_.subscribe<rpc::operator_command_t>("OPERATOR", [this](const rpc::operator_command_t& m, const RxInfo&) {
      on_operator(m);
    });
    node_.subscribe<rpc::task_gains_t>("GAINS", [this](const rpc::task_gains_t& m, const RxInfo&) { on_gains(m); });
    node_.subscribe<rpc::teleop_target_t>("TELEOP", [this](const rpc::teleop_target_t& m, const RxInfo&) {
      on_teleop(m);
    });
    node_.subscribe<rpc::locomotion_plan_t>("LOCOMOTION_PLAN", [this](const rpc::locomotion_plan_t& m, const RxInfo&) {
      on_plan(m);
    });
    if (arch_.walking() != nullptr) incoming_.reserve(arch_.config().walking.max_steps, 64 * arch_.config().walking.max_steps + 64);
    status_msg_.wbc = arch_.wbc().name();
  }

  int run() {
    stats_.set_state(rpc::process_status_t::STATE_RUNNING);
    log_info("%s with %s, %d joints; waiting for state", arch_.config().robot.c_str(), arch_.wbc().name(), nj_);
    while (!shutdown_requested()) {
      node_.handle_timeout(parked_ ? 2 : 20);
      if (parked_) run_parked_tick();
      status_.maybe_publish();
    }
    stats_.set_state(rpc::process_status_t::STATE_STOPPING);
    status_.publish_now();
    log_info("stopped after %lld ticks (%lld WBC failures)", static_cast<long long>(stats_.ticks()),
             static_cast<long long>(arch_.wbc_failures()));
    return 0;
  }

 private:
  void try_ground_truth_tick() {
    if (sensors_.seq != truth_.seq || sensors_.seq <= last_seq_) return;
    rpc::state_t s;
    s.utime = sensors_.utime;
    s.seq = sensors_.seq;
    for (int k = 0; k < 3; ++k) {
      s.base_pos[k] = truth_.base_pos[k];
      s.base_lin_vel[k] = truth_.base_lin_vel[k];
      s.base_ang_vel[k] = truth_.base_ang_vel[k];
    }
    for (int k = 0; k < 4; ++k) s.base_quat[k] = truth_.base_quat[k];
    s.num_feet = truth_.num_feet;
    s.foot_contact = truth_.foot_contact;
    s.num_joints = sensors_.num_joints;
    s.q = sensors_.q;
    s.qd = sensors_.qd;
    on_state(s);
  }

  bool to_generalized(const rpc::state_t& s) {
    if (s.num_joints != nj_ || static_cast<int>(s.q.size()) != nj_) return false;
    const auto& model = arch_.robot().model();
    int off_q = 0, off_v = 0;
    if (model.floating_base()) {
      Eigen::Quaterniond quat(s.base_quat[0], s.base_quat[1], s.base_quat[2], s.base_quat[3]);
      if (!(std::abs(quat.norm() - 1.0) < 1e-3)) return false;
      quat.normalize();
      const Eigen::Vector3d w_B = quat.toRotationMatrix().transpose() *
                                  Eigen::Vector3d(s.base_ang_vel[0], s.base_ang_vel[1], s.base_ang_vel[2]);
      q_.head<3>() << s.base_pos[0], s.base_pos[1], s.base_pos[2];
      q_.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
      v_.head<3>() << s.base_lin_vel[0], s.base_lin_vel[1], s.base_lin_vel[2];
      v_.segment<3>(3) = w_B;
      off_q = 7;
      off_v = 6;
    }
    for (int j = 0; j < nj_; ++j) {
      q_[off_q + j] = s.q[static_cast<std::size_t>(j)];
      v_[off_v + j] = s.qd[static_cast<std::size_t>(j)];
    }
    return q_.allFinite() && v_.allFinite();
  }

  void on_state(const rpc::state_t& s) {
    rpc::controller::WalkingCoordinator* walk = arch_.walking();
    if (walk != nullptr && walk->plan_due(static_cast<double>(s.utime) * 1e-6)) {
      parked_state_ = s;  // wait for the plan (lockstep handshake), see the file comment
      parked_ = true;
      parked_deadline_us_ = mono_us() + static_cast<int64_t>(arch_.config().walking.plan_timeout * 1e6);
      return;
    }
    if (walk != nullptr && s.num_feet >= 2 && s.foot_contact.size() >= 2) {
      walk->set_measured_contacts(s.foot_contact[0], s.foot_contact[1]);
    }
    if (!to_generalized(s)) {
      stats_.add_rejected(1);
      stats_.set_error("STATE rejected: NaN/Inf, bad quaternion or wrong joint count");
      return;
    }
    if (s.seq > last_seq_ + 1 && last_seq_ > 0) stats_.add_dropped(s.seq - last_seq_ - 1);
    last_seq_ = s.seq;
    now_ = static_cast<double>(s.utime) * 1e-6;
    stats_.tick_begin();
    const bool ok = arch_.update(now_, q_, v_);
    stats_.tick_end();
    stats_.set_robot_tick(s.utime, s.seq);
    if (!ok) stats_.set_error("WBC QP failed: previous command kept");
    fill_command(s);
    node_.publish("JOINT_COMMAND", cmd_);
    last_utime_ = s.utime;
    if (s.utime >= next_status_utime_) {
      publish_controller_status(s.utime, s.seq);
      next_status_utime_ = s.utime + 20000;
    }
  }

  void fill_command(const rpc::state_t& s) {
    cmd_.seq = s.seq;
    cmd_.utime = s.utime;
    cmd_.mode = arch_.has_command() ? rpc::joint_command_t::MODE_RUN : rpc::joint_command_t::MODE_DAMPING;
    for (int j = 0; j < nj_; ++j) {
      const auto k = static_cast<std::size_t>(j);
      cmd_.q_des[k] = arch_.q_des()[j];
      cmd_.qd_des[k] = arch_.qd_des()[j];
      cmd_.kp[k] = arch_.kp()[j];
      cmd_.kd[k] = arch_.kd()[j];
      cmd_.tau_ff[k] = arch_.tau_ff()[j];
    }
  }

  void run_parked_tick() {
    rpc::controller::WalkingCoordinator* walk = arch_.walking();
    if (walk->awaiting_plan() && mono_us() < parked_deadline_us_) return;
    if (walk->awaiting_plan()) {
      walk->reject("the planner did not answer before the plan start");
      stats_.set_error("walk refused: no LOCOMOTION_PLAN before the plan start");
      log_warn("no LOCOMOTION_PLAN for request %d: staying in Balance", walk->pending_id());
    }
    parked_ = false;
    on_state(parked_state_);
  }

  void publish_plan_request() {
    rpc::controller::WalkingCoordinator* walk = arch_.walking();
    rpc::controller::PlanRequest r;
    if (walk == nullptr || !walk->take_request(r)) return;
    node_.publish("PLAN_REQUEST", rpc::controller::to_message(r, last_seq_));
    log_info("PLAN_REQUEST %d '%s', plan start %.3f s", r.request_id, r.command, r.t_start);
  }

  void on_plan(const rpc::locomotion_plan_t& m) {
    rpc::controller::WalkingCoordinator* walk = arch_.walking();
    if (walk == nullptr || !walk->awaiting_plan() || m.request_id != walk->pending_id()) return;
    const char* reason = "";
    if (!m.accepted) {
      walk->reject("the planner rejected the request");
      log_warn("plan %d rejected by the planner: %s", m.request_id, m.reason.c_str());
      status_msg_.last_operator_accepted = false;
      plan_reason_ = "planner: " + m.reason;
      status_msg_.last_operator_reason = plan_reason_;
      next_status_utime_ = 0;
      return;
    }
    rpc::controller::from_message(m, incoming_);
    if (!walk->deliver(incoming_, &reason)) {
      walk->reject(reason);
      log_warn("plan %d refused: %s", m.request_id, reason);
      return;
    }
    log_info("plan %d: %d footsteps, %.2f s", m.request_id, static_cast<int>(m.num_footsteps), m.duration);
  }

  void on_operator(const rpc::operator_command_t& m) {
    const char* reason = "";
    const bool ok = interrupts_.handle(m.command, now_, &reason);
    status_msg_.last_operator_id = m.command_id;
    status_msg_.last_operator_command = m.command;
    status_msg_.last_operator_accepted = ok;
    status_msg_.last_operator_reason = reason;
    log_info("operator '%s' (id %d): %s%s%s", m.command.c_str(), m.command_id, ok ? "accepted" : "refused",
             reason[0] != '\0' ? ": " : "", reason);
    publish_controller_status(last_utime_, last_seq_);  // acknowledge now
    publish_plan_request();
  }

  void on_gains(const rpc::task_gains_t& m) {
    const int n = std::min<int>(m.num_values, static_cast<int>(m.values.size()));
    arch_.gains().apply(m.request_id, m.task, m.field, m.values.data(), n, m.ramp_time, now_);
    status_msg_.last_gains_request_id = arch_.gains().last_request_id();
    status_msg_.last_gains_ok = arch_.gains().last_ok();
    status_msg_.last_gains_reply = arch_.gains().reply();
    log_info("gains request %d: %s", m.request_id, arch_.gains().reply());
    publish_controller_status(last_utime_, last_seq_);  // acknowledge now
  }

  void on_teleop(const rpc::teleop_target_t& m) {
    const int hand = arch_.hand_index(m.frame);
    const Eigen::Vector3d p(m.target.pos[0], m.target.pos[1], m.target.pos[2]);
    const Eigen::Quaterniond q(m.target.quat[0], m.target.quat[1], m.target.quat[2], m.target.quat[3]);
    const char* reason = "";
    const double duration = m.duration > 0.0 ? m.duration : 1.0;
    if (!rpc::controller::reach_to(arch_, hand, p, q, duration, now_, &reason)) {
      stats_.add_rejected(1);
      log_warn("TELEOP for '%s' refused: %s", m.frame.c_str(), reason);
    }
    if (m.gripper >= 0.0) arch_.set_gripper(m.gripper > 0.5, now_);
  }

  void publish_controller_status(int64_t utime, int64_t seq) {
    auto& st = status_msg_;
    st.utime = utime;
    st.seq = seq;
    st.locomotion_state = arch_.locomotion().current_name();
    st.manipulation_state = arch_.manipulation().current_name();
    const auto& tci = arch_.tci();
    st.num_feet = static_cast<int8_t>(tci.contacts().size());
    st.contact.resize(tci.contacts().size());
    for (std::size_t i = 0; i < tci.contacts().size(); ++i) {
      st.contact[i] = tci.contacts()[i]->max_normal_force() > 1e-6;
    }
    const Eigen::Vector3d c = arch_.robot().com();
    Eigen::Vector3d cd = c;
    if (auto* fb = arch_.floating_base()) cd.head(fb->com_task().dim()) = fb->com_task().desired_pos();
    // DCM: measured xi = c + cdot / omega; desired = the plan's DCM while walking.
    const double hz = arch_.config().com_height;
    const Eigen::Vector3d xi = hz > 0.0 ? Eigen::Vector3d(c + arch_.robot().com_velocity() / std::sqrt(9.81 / hz)) : c;
    const rpc::controller::WalkingCoordinator* walk = arch_.walking();
    const Eigen::Vector3d xi_des = walk != nullptr && walk->walking() ? walk->dcm_des(now_) : cd;
    for (int k = 0; k < 3; ++k) {
      st.com_act[k] = c[k];
      st.com_des[k] = cd[k];
      st.dcm_act[k] = xi[k];
      st.dcm_des[k] = xi_des[k];
    }
    st.qp_status = static_cast<int8_t>(arch_.wbc().status());
    st.qp_solve_us = arch_.last_solve_us();
    st.qp_failures = static_cast<int32_t>(arch_.wbc_failures());
    node_.publish("CONTROLLER_STATUS", st);
  }

  ControlArchitecture arch_;
  rpc::controller::InterruptHandler interrupts_;
  LcmNode node_;
  LoopStats stats_;
  StatusPublisher status_;
  rpc::controller_status_t status_msg_;
  rpc::joint_command_t cmd_;
  rpc::sensors_t sensors_;
  rpc::ground_truth_t truth_;
  Eigen::VectorXd q_, v_;
  int nj_ = 0;
  int64_t last_seq_ = 0;
  int64_t last_utime_ = 0;
  int64_t next_status_utime_ = 0;
  double now_ = 0.0;
  rpc::controller::LocomotionPlan incoming_;
  rpc::state_t parked_state_;
  bool parked_ = false;
  int64_t parked_deadline_us_ = 0;
  std::string plan_reason_;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    const ProcessArgs args = parse_process_args(argc, argv, "controller");
    set_log_name(args.name.c_str());
    if (args.help || args.config.empty()) {
      std::fprintf(stderr, "usage: controller --config config/controller/<robot>.yaml [--input state|ground_truth]\n");
      return args.help ? 0 : 2;
    }
    install_shutdown_handlers();
    auto cfg = rpc::controller::load_controller_config(args.config);
    if (args.has("wbc")) cfg.wbc = args.get("wbc");  // --wbc ihwbc|wbic overrides the file
    ControllerProcess p(cfg, args);
    return p.run();
  } catch (const std::exception& e) {
    log_error("%s", e.what());
    return 1;
  }
}
