#include "rpc/hw_bridge/hw_bridge_node.hpp"

#include "rpc/bus/typed.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/runtime/shutdown.hpp"

namespace rpc::hw_bridge {

HwBridgeNode::HwBridgeNode(rpc::node::NodeContext& ctx, const HwBridgeConfig& cfg)
    : HwBridgeNode(ctx, cfg, std::make_unique<HwDevice>(cfg)) {}

HwBridgeNode::HwBridgeNode(rpc::node::NodeContext& ctx, const HwBridgeConfig& cfg, std::unique_ptr<HwDevice> device)
    : BridgeNode(ctx, "hw_bridge", cfg.description, cfg.bridge, std::move(device), !cfg.bridge.lockstep),
      cfg_(cfg) {
  feet_.setZero(6, cfg.num_feet);
  if (cfg.imu.source == ImuSource::kLcm) {
    rpc::bus::subscribe<rpc::imu_t>(bus(), cfg.imu.channel, [this](const rpc::imu_t& m) {
      ImuSample s;
      s.quat_WI = Eigen::Quaterniond(m.quat[0], m.quat[1], m.quat[2], m.quat[3]);
      s.gyro_I = Eigen::Vector3d(m.gyro[0], m.gyro[1], m.gyro[2]);
      s.accel_I = Eigen::Vector3d(m.accel[0], m.accel[1], m.accel[2]);
      if (!hw().on_imu(s, robot_now())) reject_input(bus().stats().channel(cfg_.imu.channel), "imu_t with NaN/Inf ignored");
    }, rpc::bus::kOnePublisher);
  }
  if (cfg.foot_force.lcm) {
    rpc::bus::subscribe<rpc::sensors_t>(bus(), cfg.foot_force.channel, [this](const rpc::sensors_t& m) {
      bool ok = m.num_feet == feet_.cols() && static_cast<int>(m.foot_wrench.size()) >= m.num_feet;
      for (int f = 0; ok && f < m.num_feet; ++f) {
        const auto& w = m.foot_wrench[static_cast<std::size_t>(f)];
        ok = w.size() == 6;
        for (int k = 0; ok && k < 6; ++k) feet_(k, f) = w[static_cast<std::size_t>(k)];
      }
      if (!ok || !hw().on_foot_wrench(feet_, robot_now())) {
        reject_input(bus().stats().channel(cfg_.foot_force.channel), "foot force message refused (count or NaN)");
      }
    }, rpc::bus::kOnePublisher);
  }
}

std::unique_ptr<rpc::node::Node> HwBridgeNode::make(rpc::node::NodeContext& ctx) {
  HwBridgeConfig cfg = load_hw_config(ctx.args.config);
  if (ctx.args.has("mode")) {
    const std::string mode = ctx.args.get("mode");
    if (mode != "lockstep" && mode != "realtime") throw std::invalid_argument("--mode: expected lockstep or realtime");
    cfg.bridge.lockstep = cfg.lockstep = mode == "lockstep";
  }
  if (ctx.args.has("udp-port-base")) cfg.transport.udp_port_base = std::stoi(ctx.args.get("udp-port-base"));
  return std::make_unique<HwBridgeNode>(ctx, cfg);
}

int64_t HwBridgeNode::robot_now() const { return robot_now_us(); }

void HwBridgeNode::start() {
  BridgeNode::start();
  if (exit_code() || cfg_.imu.source != ImuSource::kLcm) return;
  // First IMU sample before any motor moves (the device holds damping until commands come).
  const int64_t end = rpc::runtime::mono_us() + static_cast<int64_t>(cfg_.startup_timeout_s * 1e6);
  while (!hw().imu_received() && rpc::runtime::mono_us() < end) bus().handle(20000);
  if (!hw().imu_received()) log().warn("no imu_t on %s within %.1f s", cfg_.imu.channel.c_str(), cfg_.startup_timeout_s);
}

void HwBridgeNode::poll(int64_t now) {
  if (rpc::can::ExitMotorModeOnSignal::shutdownRequested()) rpc::runtime::request_shutdown();
  BridgeNode::poll(now);
}

void HwBridgeNode::after_publish(bool) {
  const bool stale = hw().imu_stale() || hw().foot_force_stale();
  if (stale == last_stale_) return;
  last_stale_ = stale;
  if (stale) {
    const std::string text = hw().describe_fault();
    status().stats().set_error(text.c_str());
    status().set_state(rpc::runtime::ProcessState::kDegraded);
    log().warn("%s", text.c_str());
  }
}

}  // namespace rpc::hw_bridge
