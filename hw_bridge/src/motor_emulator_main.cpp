// motor_emulator --config config/hw/<robot>_emulator.yaml [--udp-port-base N] [--silent-after S]
//                [--report FILE] [--lcm URL] [--name NAME]
//
// Plays every motor of a robot on its CAN transport(s) with the MIT protocol (rpc::can::
// MotorEmulator, one per bus), backed by MuJoCo physics (EmulatedRobot: one physics tick per
// command round on the bus, see emulated_robot.hpp). Publishes, per physics tick, IMU (imu_t from
// the simulated IMU), GROUND_TRUTH and EMULATOR_SENSORS (a sensors_t of the TRUE joint state, what
// sim_bridge would publish as SENSORS: for tests), the foot force channel if configured (a
// sensors_t with only num_feet / foot_wrench, like a foot F/T sensor driver); IMU also every
// imu_idle_period while no command arrives; PROCESS_STATUS at 10 Hz (last_error: the latest silence
// / exit-motor-mode event). Silence (every reply suppressed, commands still consumed and the
// physics still ticking): after
// --silent-after S of robot time, or OPERATOR "motor-emulator-silent" / "motor-emulator-resume".
// After silence it watches the wire: the first round whose commands are all damping (kp = 0) gives
// the bridge's reaction time in ticks. Exit-motor-mode frames are counted per motor.
// --fingerprint-round N: hash of the true joint state after physics tick N (reproducibility tests).
// --report FILE: at exit, writes "key: value" lines: rounds, fingerprint, silent_from_round,
// all_damping_round, damping_latency_ticks, motors, enter_motor_mode_motors,
// exit_motor_mode_motors, exit_motor_mode_frames, commands, replies_sent, replies_suppressed.
#include <poll.h>

#include <cstdio>
#include <cstring>
#include <memory>

#include "rpc/ground_truth_t.hpp"
#include "rpc/hw_bridge/emulated_robot.hpp"
#include "rpc/hw_bridge/transports.hpp"
#include "rpc/imu_t.hpp"
#include "rpc/model/model.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/runtime/lcm_node.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/loop_stats.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/rate_loop.hpp"
#include "rpc/runtime/shutdown.hpp"
#include "rpc/runtime/status_publisher.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/wrench_disturbance_t.hpp"

namespace {

using namespace rpc::runtime;
using rpc::can::SpecialFrame;
using rpc::hw_bridge::EmulatorConfig;

rpc::hw_bridge::JointLayout layout_of(const EmulatorConfig& cfg) {
  const auto& b = cfg.bridge;
  const auto model = rpc::model::Model::from_urdf(
      b.urdf, b.floating_base ? rpc::model::BaseType::kFloating : rpc::model::BaseType::kFixed);
  return rpc::hw_bridge::build_joint_layout(model, b.can, b.coupled, b.file);
}

class MotorEmulatorProcess {
 public:
  MotorEmulatorProcess(const EmulatorConfig& cfg, const ProcessArgs& args)
      : cfg_(cfg),
        robot_(cfg, layout_of(cfg)),
        transports_(rpc::hw_bridge::make_transports(cfg.bridge, rpc::hw_bridge::Side::kMotors)),
        node_(args.lcm_url),
        stats_(2000),
        status_(node_, stats_, args.name),
        report_path_(args.get("report")),
        fingerprint_round_(std::stoll(args.get("fingerprint-round", "0"))),
        name_(args.name) {
    build_emulators();
    node_.subscribe<rpc::operator_command_t>(
        "OPERATOR", [this](const rpc::operator_command_t& o, const RxInfo&) {
          if (o.command == "motor-emulator-silent") set_silent(true);
          if (o.command == "motor-emulator-resume") set_silent(false);
        });
  }

  int run() {
    log_info("%s: %zu motors on %zu bus(es); physics ticks on command rounds",
             cfg_.sim.robot.c_str(), robot_.num_motors(), emulators_.size());
    // The emulator stands in for motor drivers (hardware with its own MCU): it asks for SCHED_FIFO
    // so a loaded host does not starve it into looking like silent motors. It never busy-waits.
    try_enable_realtime(name_.c_str(), 79);
    stats_.set_state(rpc::process_status_t::STATE_RUNNING);
    status_.publish_now();
    while (!shutdown_requested()) {
      receive(2000);
      stats_.tick_begin();  // compute time = one physics servo tick (MuJoCo substeps)
      if (robot_.step_if_round_complete()) stats_.tick_end();
      if (robot_.rounds() != last_round_) after_round();
      node_.handle_pending(0);
      if (cfg_.imu_channel.size() &&
          mono_us() - last_imu_us_ > static_cast<int64_t>(cfg_.imu_idle_period_s * 1e6)) {
        publish_imu();
      }
      watch_special_frames();
      status_.maybe_publish();
    }
    stats_.set_state(rpc::process_status_t::STATE_STOPPING);
    status_.publish_now();
    write_report();
    return 0;
  }

 private:
  void build_emulators() {
    const auto& can = cfg_.bridge.can;
    for (std::size_t b = 0; b < can.buses.size(); ++b) {
      std::vector<rpc::can::EmulatedMotor> motors;
      std::vector<std::size_t> global;
      for (std::size_t m = 0; m < can.motors.size(); ++m) {
        if (can.motors[m].bus != can.buses[b].name) continue;
        motors.push_back({can.motors[m].can_id, can.motors[m].ranges, can.buses[b].reply_length,
                          can.buses[b].reply_can_id});
        global.push_back(m);
      }
      auto plant = [this, global](std::size_t i, const rpc::can::MotorPlantInput& in) {
        return robot_.on_frame(global[i], in);
      };
      emulators_.push_back(
          std::make_unique<rpc::can::MotorEmulator>(std::move(motors), *transports_[b], plant));
    }
    for (const auto& t : transports_) pollfds_.push_back(pollfd{t->pollFd(), POLLIN, 0});
  }

  void receive(int timeout_us) {
    if (emulators_.size() == 1) {
      emulators_[0]->processPending(timeout_us);
      return;
    }
    timespec ts{0, static_cast<long>(timeout_us) * 1000};
    if (::ppoll(pollfds_.data(), pollfds_.size(), &ts, nullptr) <= 0) return;
    for (auto& e : emulators_) e->processPending(0);
  }

  void set_silent(bool silent) {
    if (silent == silent_) return;
    silent_ = silent;
    for (auto& e : emulators_) e->setSilent(silent);
    char buf[160];
    if (silent) {
      silent_from_round_ = robot_.rounds() + 1;
      all_damping_round_ = -1;
      std::snprintf(buf, sizeof(buf), "silent from tick %lld (t = %.3f s): no replies",
                    static_cast<long long>(silent_from_round_), robot_.app().utime() * 1e-6);
    } else {
      std::snprintf(buf, sizeof(buf), "replying again from tick %lld",
                    static_cast<long long>(robot_.rounds() + 1));
    }
    log_info("%s", buf);
    stats_.set_error(buf);
  }

  // FNV-1a over the bits of the true joint q and qd: equal fingerprints = bit-identical states.
  void take_fingerprint() {
    robot_.app().fill_sensors(true_sensors_);
    std::uint64_t h = 1469598103934665603ull;
    for (const auto* v : {&true_sensors_.q, &true_sensors_.qd}) {
      for (double x : *v) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &x, sizeof(bits));
        for (int b = 0; b < 8; ++b) h = (h ^ ((bits >> (8 * b)) & 0xffu)) * 1099511628211ull;
      }
    }
    fingerprint_ = static_cast<long long>(h & 0x7fffffffffffffffull);
  }

  void after_round() {
    last_round_ = robot_.rounds();
    if (fingerprint_round_ > 0 && last_round_ == fingerprint_round_) take_fingerprint();
    auto& app = robot_.app();
    stats_.set_robot_tick(app.utime(), app.seq());
    if (cfg_.ground_truth) {
      app.fill_truth(truth_);
      app.fill_sensors(true_sensors_);
      node_.publish("GROUND_TRUTH", truth_);
      node_.publish("EMULATOR_SENSORS", true_sensors_);
    }
    if (!cfg_.imu_channel.empty()) publish_imu();  // also refreshes true_sensors_
    if (!cfg_.foot_wrench_channel.empty()) {
      if (cfg_.imu_channel.empty()) app.fill_sensors(true_sensors_);
      foot_.utime = true_sensors_.utime;
      foot_.seq = true_sensors_.seq;
      foot_.num_feet = true_sensors_.num_feet;
      foot_.foot_wrench = true_sensors_.foot_wrench;
      node_.publish(cfg_.foot_wrench_channel, foot_);
    }
    if (cfg_.silent_after_s > 0 && !silent_ && silent_from_round_ < 0 &&
        static_cast<double>(app.utime()) * 1e-6 >= cfg_.silent_after_s) {
      set_silent(true);
    }
    if (silent_ && all_damping_round_ < 0 && last_round_ >= silent_from_round_) check_damping();
  }

  void check_damping() {
    for (std::size_t m = 0; m < robot_.num_motors(); ++m) {
      const auto& in = robot_.round_input(m);
      if (!in.enabled || in.kp != 0.0 || !(in.kd > 0.0)) return;
    }
    all_damping_round_ = last_round_;
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "every motor commanded damping at tick %lld: %lld ticks after silence",
                  static_cast<long long>(all_damping_round_),
                  static_cast<long long>(all_damping_round_ - silent_from_round_));
    log_info("%s", buf);
    stats_.set_error(buf);
  }

  void publish_imu() {
    auto& app = robot_.app();
    app.fill_sensors(true_sensors_);
    imu_.utime = app.utime();
    imu_.seq = app.seq();
    for (int k = 0; k < 4; ++k) imu_.quat[k] = true_sensors_.imu_quat[k];
    for (int k = 0; k < 3; ++k) {
      imu_.gyro[k] = true_sensors_.imu_gyro[k];
      imu_.accel[k] = true_sensors_.imu_accel[k];
    }
    node_.publish(cfg_.imu_channel, imu_);
    last_imu_us_ = mono_us();
  }

  struct SpecialCounts {
    std::uint64_t enter_motors = 0, exit_motors = 0, exit_frames = 0;
  };
  SpecialCounts special_counts() const {
    SpecialCounts c;
    for (const auto& e : emulators_) {
      for (std::size_t i = 0; i < e->size(); ++i) {
        c.enter_motors += e->specialCount(i, SpecialFrame::kEnterMotorMode) > 0 ? 1 : 0;
        c.exit_motors += e->specialCount(i, SpecialFrame::kExitMotorMode) > 0 ? 1 : 0;
        c.exit_frames += e->specialCount(i, SpecialFrame::kExitMotorMode);
      }
    }
    return c;
  }

  void watch_special_frames() {
    const SpecialCounts c = special_counts();
    if (c.exit_frames == exit_frames_seen_) return;
    exit_frames_seen_ = c.exit_frames;
    char buf[160];
    std::snprintf(
        buf, sizeof(buf), "exit-motor-mode received by %llu/%zu motors (%llu frames) at tick %lld",
        static_cast<unsigned long long>(c.exit_motors), robot_.num_motors(),
        static_cast<unsigned long long>(c.exit_frames), static_cast<long long>(robot_.rounds()));
    log_info("%s", buf);
    stats_.set_error(buf);
    status_.publish_now();
  }

  void write_report() const {
    const SpecialCounts c = special_counts();
    rpc::can::MotorEmulatorStats s;
    for (const auto& e : emulators_) {
      s.commands += e->stats().commands;
      s.replies_sent += e->stats().replies_sent;
      s.replies_suppressed += e->stats().replies_suppressed;
    }
    log_info(
        "%lld ticks; exit-motor-mode received by %llu/%zu motors (%llu frames); damping %lld ticks "
        "after silence",
        static_cast<long long>(robot_.rounds()), static_cast<unsigned long long>(c.exit_motors),
        robot_.num_motors(), static_cast<unsigned long long>(c.exit_frames),
        static_cast<long long>(all_damping_round_ < 0 ? -1
                                                      : all_damping_round_ - silent_from_round_));
    if (report_path_.empty()) return;
    FILE* f = std::fopen(report_path_.c_str(), "w");
    if (f == nullptr) {
      log_error("cannot write %s", report_path_.c_str());
      return;
    }
    std::fprintf(
        f,
        "rounds: %lld\nsilent_from_round: %lld\nall_damping_round: %lld\ndamping_latency_ticks: "
        "%lld\n",
        static_cast<long long>(robot_.rounds()), static_cast<long long>(silent_from_round_),
        static_cast<long long>(all_damping_round_),
        static_cast<long long>(all_damping_round_ < 0 ? -1
                                                      : all_damping_round_ - silent_from_round_));
    std::fprintf(f,
                 "motors: %zu\nenter_motor_mode_motors: %llu\nexit_motor_mode_motors: "
                 "%llu\nexit_motor_mode_frames: %llu\n",
                 robot_.num_motors(), static_cast<unsigned long long>(c.enter_motors),
                 static_cast<unsigned long long>(c.exit_motors),
                 static_cast<unsigned long long>(c.exit_frames));
    std::fprintf(f, "fingerprint: %lld\n", fingerprint_);
    std::fprintf(f, "commands: %llu\nreplies_sent: %llu\nreplies_suppressed: %llu\n",
                 static_cast<unsigned long long>(s.commands),
                 static_cast<unsigned long long>(s.replies_sent),
                 static_cast<unsigned long long>(s.replies_suppressed));
    std::fclose(f);
  }

  EmulatorConfig cfg_;
  rpc::hw_bridge::EmulatedRobot robot_;
  std::vector<std::unique_ptr<rpc::can::CanTransport>> transports_;
  std::vector<std::unique_ptr<rpc::can::MotorEmulator>> emulators_;
  std::vector<pollfd> pollfds_;
  LcmNode node_;
  LoopStats stats_;
  StatusPublisher status_;
  std::string report_path_;
  int64_t fingerprint_round_ = 0;
  long long fingerprint_ = -1;
  std::string name_;
  rpc::ground_truth_t truth_;
  rpc::sensors_t true_sensors_;
  rpc::imu_t imu_;
  rpc::sensors_t foot_;  // foot force "sensor" message: num_joints 0, only foot_wrench
  int64_t last_round_ = 0;
  int64_t last_imu_us_ = 0;
  int64_t silent_from_round_ = -1;
  int64_t all_damping_round_ = -1;
  std::uint64_t exit_frames_seen_ = 0;
  bool silent_ = false;
};

EmulatorConfig load(const ProcessArgs& args) {
  EmulatorConfig cfg = rpc::hw_bridge::load_emulator_config(args.config);
  if (args.has("udp-port-base"))
    cfg.bridge.transport.udp_port_base = std::stoi(args.get("udp-port-base"));
  if (args.has("silent-after")) cfg.silent_after_s = std::stod(args.get("silent-after"));
  return cfg;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const ProcessArgs args = parse_process_args(argc, argv, "motor_emulator");
    set_log_name(args.name.c_str());
    if (args.help || args.config.empty()) {
      std::fprintf(
          stderr,
          "usage: motor_emulator --config config/hw/<robot>_emulator.yaml [--udp-port-base N] "
          "[--silent-after S] [--report FILE] [--lcm URL] [--name NAME]\n");
      return args.help ? 0 : 2;
    }
    install_shutdown_handlers();
    MotorEmulatorProcess p(load(args), args);
    return p.run();
  } catch (const std::exception& e) {
    log_error("%s", e.what());
    return 1;
  }
}
