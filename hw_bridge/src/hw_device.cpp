#include "rpc/hw_bridge/hw_device.hpp"

#include <algorithm>
#include <cmath>

#include "rpc/hw_bridge/transports.hpp"
#include "rpc/runtime/clock.hpp"

namespace rpc::hw_bridge {

using rpc::can::JointCommand;

HwDevice::HwDevice(const HwBridgeConfig& cfg) : HwDevice(cfg, {}) {}

HwDevice::HwDevice(const HwBridgeConfig& cfg, const std::vector<rpc::can::CanTransport*>& borrowed)
    : cfg_(cfg),
      transports_(borrowed.empty() ? make_transports(cfg, Side::kBridge)
                                   : std::vector<std::unique_ptr<rpc::can::CanTransport>>{}),
      layout_(build_joint_layout(*cfg.description.model, cfg.can, cfg.coupled, cfg.file)),
      bus_(std::make_unique<rpc::can::MotorBus>(cfg.can, borrowed.empty() ? raw_pointers(transports_) : borrowed)),
      guard_(std::make_unique<rpc::can::ExitMotorModeOnSignal>(*bus_)),
      cmd_(cfg.can.motors.size()) {
  imu_.accel_I = Eigen::Vector3d(0.0, 0.0, cfg.description.gravity());
  foot_wrench_.setZero(6, cfg.num_feet);
}

HwDevice::~HwDevice() {
  guard_.reset();
  bus_->stop();
}

bool HwDevice::start(std::string* error) {
  bus_->start(0);
  const int64_t end = rpc::runtime::mono_us() + static_cast<int64_t>(cfg_.startup_timeout_s * 1e6);
  auto all = [this] {
    for (std::size_t i = 0; i < bus_->size(); ++i) {
      if (!bus_->status(i).ever_replied) return false;
    }
    return true;
  };
  // Motors that have not answered get enter-motor-mode again every 100 ms (a lost frame, motors
  // powered, or an emulator started, after the bridge).
  int64_t resend = rpc::runtime::mono_us() + 100000;
  while (!all() && rpc::runtime::mono_us() < end) {
    bus_->collectReplies(2000);
    if (rpc::runtime::mono_us() >= resend) {
      bus_->resendEnterMotorMode();
      resend += 100000;
    }
  }
  if (all()) return true;
  if (error != nullptr) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "motors did not answer enter-motor-mode within %.1f s: ", cfg_.startup_timeout_s);
    *error = buf + missing_motors();
  }
  bus_->stop();
  return false;
}

std::string HwDevice::missing_motors() const {
  std::string out;
  for (std::size_t i = 0; i < bus_->size(); ++i) {
    if (bus_->status(i).ever_replied) continue;
    const auto& m = bus_->motorConfig(i);
    out += (out.empty() ? "" : ", ") + m.joint + " (" + m.bus + " id " + std::to_string(m.can_id) + ")";
  }
  return out;
}

void HwDevice::set_estop(bool engaged) {
  estop_ = engaged;
  bus_->setEstop(estop_ || imu_fault_);
  if (!engaged && bus_->faults() == rpc::can::kFaultEstop && !imu_fault_) bus_->clearFaults();
}

bool HwDevice::on_imu(const ImuSample& s, int64_t robot_now_us) {
  if (!s.quat_WI.coeffs().allFinite() || !s.gyro_I.allFinite() || !s.accel_I.allFinite()) return false;
  imu_ = s;
  imu_us_ = robot_now_us;
  return true;
}

bool HwDevice::on_foot_wrench(const Eigen::Matrix<double, 6, Eigen::Dynamic>& w, int64_t robot_now_us) {
  if (w.cols() != foot_wrench_.cols() || !w.allFinite()) return false;
  foot_wrench_ = w;
  foot_us_ = robot_now_us;
  return true;
}

void HwDevice::check_foot_force(int64_t now_us) {
  if (!cfg_.foot_force.lcm) return;
  foot_stale_ = foot_us_ < 0 || static_cast<double>(now_us - foot_us_) * 1e-6 > cfg_.foot_force.timeout_s;
  if (foot_stale_) foot_wrench_.setZero();
}

void HwDevice::check_imu(int64_t now_us) {
  if (cfg_.imu.source == ImuSource::kNone) return;
  imu_stale_ = imu_us_ < 0 || static_cast<double>(now_us - imu_us_) * 1e-6 > cfg_.imu.timeout_s;
  if (imu_stale_ && cfg_.imu.stale_action == StaleAction::kFault && !imu_fault_) {
    imu_fault_ = true;
    bus_->setEstop(true);
  }
}

void HwDevice::step(const rpc::interface::JointTargets& t, int64_t now_us) {
  for (std::size_t i = 0; i < cmd_.size(); ++i) {
    const auto j = static_cast<Eigen::Index>(layout_.joint_of_motor[i]);
    cmd_[i] = JointCommand{t.q_des[j], t.qd_des[j], t.tau_ff[j], t.kp[j], t.kd[j]};
  }
  bus_->setCommand(cmd_.data(), cmd_.size(), now_us);
  check_imu(now_us);
  check_foot_force(now_us);
  bus_->tick(now_us);
  const double wait = cfg_.lockstep ? cfg_.lockstep_reply_wait_s : cfg_.reply_wait_s;
  if (wait > 0.0) bus_->collectReplies(static_cast<int>(wait * 1e6));
}

void HwDevice::read(rpc::interface::SensorData& out) {
  for (int j = 0; j < layout_.num_joints(); ++j) {
    const auto ju = static_cast<std::size_t>(j);
    const int m = layout_.motor_of_joint[ju];
    if (m >= 0) {
      const auto& s = bus_->status(static_cast<std::size_t>(m)).joint;
      out.q[j] = s.q;
      out.qd[j] = s.qd;
      out.tau[j] = s.tau;
      continue;
    }
    // A coupled joint: its master's motor, through the coupling.
    const auto& s = bus_->status(static_cast<std::size_t>(layout_.motor_of_joint[static_cast<std::size_t>(layout_.driver_of_joint[ju])])).joint;
    out.q[j] = layout_.coupling_ratio[ju] * s.q + layout_.coupling_offset[ju];
    out.qd[j] = layout_.coupling_ratio[ju] * s.qd;
    out.tau[j] = 0.0;
  }
  out.imu_quat_WI = imu_.quat_WI;
  out.imu_gyro_I = imu_.gyro_I;
  out.imu_accel_I = imu_.accel_I;
  out.foot_wrench_S = foot_wrench_;
}

bool HwDevice::fault() const { return bus_->faults() != rpc::can::kFaultNone && !(estop_ && bus_->faults() == rpc::can::kFaultEstop && !imu_fault_); }

std::string HwDevice::describe_fault() const {
  std::string out;
  auto add = [&out](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  const struct {
    std::uint32_t bit;
    const char* name;
  } kinds[] = {{rpc::can::kFaultMotorSilent, "silent"}, {rpc::can::kFaultLimit, "limit"},
               {rpc::can::kFaultMotorError, "motor error"}};
  for (const auto& k : kinds) {
    std::string joints;
    for (std::size_t i = 0; i < bus_->size(); ++i) {
      if (bus_->status(i).faults & k.bit) joints += (joints.empty() ? "" : ", ") + bus_->motorConfig(i).joint;
    }
    if (!joints.empty()) add(std::string("motor fault: ") + k.name + " (" + joints + "), every motor damping");
  }
  if (imu_fault_) {
    add("IMU fault: no imu_t on " + cfg_.imu.channel + " within " + std::to_string(cfg_.imu.timeout_s) +
        " s, every motor damping");
  }
  if (imu_stale_ && !imu_fault_) add("IMU stale on " + cfg_.imu.channel);
  if (foot_stale_) add("foot force stale on " + cfg_.foot_force.channel + ": foot_wrench zeros");
  return out;
}

}  // namespace rpc::hw_bridge
