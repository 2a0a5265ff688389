// can_link_test: MotorBus (bridge side) and MotorEmulator (motor side) on two independent
// transports of one CAN medium, in two threads. Used on the host with the user-space UDP transport
// and inside QEMU with two CanSocket(vcan0) (real SocketCAN).
//
// Phase 1: `seconds` of 1 kHz ticks for `motors` motors. Asserts: every command frame reached the
//          emulator and every reply reached the bridge (no lost frames), no malformed frames, no
//          fault. Reports round-trip latency p50/p99/max (bridge send -> reply decoded).
// Phase 2: the emulator goes silent; asserts every motor is commanded damping within 5 ticks
//          (5 ms of robot time at 1 kHz), checked on the wire (last command the emulator decoded).
// Modes:   lockstep  - robot time advances one servo_dt per tick; each tick waits (<= 50 ms) for
//                      all replies: reproducible, independent of host speed (QEMU TCG).
//          realtime  - ticks on an absolute CLOCK_MONOTONIC deadline (clock_nanosleep); replies
//                      are collected until 0.8 dt; deadline misses and late replies are reported.
// Prints one line starting with "CAN_LINK_RESULT PASS" or "CAN_LINK_RESULT FAIL"; exit 0 on PASS.
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "rpc/can/can_error.hpp"
#include "rpc/can/can_socket.hpp"
#include "rpc/can/motor_bus.hpp"
#include "rpc/can/motor_emulator.hpp"
#include "rpc/can/udp_can_transport.hpp"

namespace {

using namespace rpc::can;

struct Options {
  std::string transport = "udp";  // udp | vcan
  std::string interface = "vcan0";
  int motors = 12;
  double seconds = 2.0;
  bool realtime = false;
  bool require_no_miss = true;  // realtime: fail on any missed reply
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--transport")
      o.transport = v;
    else if (k == "--interface")
      o.interface = v;
    else if (k == "--motors")
      o.motors = std::stoi(v);
    else if (k == "--seconds")
      o.seconds = std::stod(v);
    else if (k == "--mode")
      o.realtime = (v == "realtime");
    else if (k == "--require-no-miss")
      o.require_no_miss = (v != "0");
  }
  return o;
}

BridgeConfig makeConfig(int n) {
  BridgeConfig c;
  c.source = "can_link_test";
  c.buses.push_back(BusConfig{"can0", 0, 8});
  c.safety.max_missed_replies = 3;
  c.safety.gain_ramp_time = 0.2;
  c.safety.command_timeout = 0.05;
  for (int i = 0; i < n; ++i) {
    MotorConfig m;
    m.joint = "joint" + std::to_string(i);
    m.bus = "can0";
    m.can_id = static_cast<std::uint32_t>(i + 1);
    m.gear_ratio = 6.0;
    m.direction = (i % 2) ? -1 : 1;
    m.damping_kd = 1.0;
    m.limits = JointLimits{-2.0, 2.0, 8.0, 30.0};
    c.motors.push_back(m);
  }
  return c;
}

/// Motor-side rigid rotor per motor: J qdd = tau, tau = tau_ff + kp(q_des-q) + kd(qd_des-qd),
/// semi-implicit Euler with one step of dt per received command.
struct RotorPlant {
  std::vector<double> q, qd;
  std::vector<double> damping_kd;               // motor side, per motor
  std::unique_ptr<std::atomic<bool>[]> damped;  // last command seen was damping (wire level)
  double dt = 0.001, inertia = 0.002;
  MotorPlantOutput operator()(std::size_t i, const MotorPlantInput& in) {
    damped[i].store(in.enabled && in.kp == 0.0 &&
                    std::fabs(in.kd - damping_kd[i]) <= quantStep(0, 5.0, 12));
    double tau = 0.0;
    if (in.enabled) tau = in.tau_ff + in.kp * (in.q_des - q[i]) + in.kd * (in.qd_des - qd[i]);
    tau = std::clamp(tau, -18.0, 18.0);
    qd[i] += dt * tau / inertia;
    q[i] += dt * qd[i];
    return MotorPlantOutput{q[i], qd[i], tau, 35, 0};
  }
};

struct Link {
  std::unique_ptr<CanTransport> bridge, motors;
};

Link openLink(const Options& o) {
  Link l;
  if (o.transport == "vcan") {
    l.bridge = std::make_unique<CanSocket>(o.interface);
    l.motors = std::make_unique<CanSocket>(o.interface);
    return l;
  }
  auto b = std::make_unique<UdpCanTransport>("can0", 0, 0);
  auto m = std::make_unique<UdpCanTransport>("can0-motors", 0, b->localPort());
  b->setRemotePort(m->localPort());
  l.bridge = std::move(b);
  l.motors = std::move(m);
  return l;
}

std::int64_t monoNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

struct Results {
  std::vector<std::int64_t> rtt_ns;
  std::uint64_t ticks = 0, deadline_misses = 0, incomplete_ticks = 0;
  int damping_after_ticks = -1;
  bool fault_in_phase1 = false;
  bool wire_damped = false;
  double wall_s = 0.0;
};

/// Runs one tick at robot time t_us and collects replies; returns true when all replied.
bool oneTick(MotorBus& bus, std::vector<JointCommand>& cmd, std::int64_t t_us, int wait_us) {
  const double t = static_cast<double>(t_us) * 1e-6;
  for (std::size_t i = 0; i < cmd.size(); ++i) {
    cmd[i] = JointCommand{0.3 * std::sin(2.0 * M_PI * 1.0 * t + 0.1 * i), 0.0, 0.0, 30.0, 1.0};
  }
  bus.setCommand(cmd.data(), cmd.size(), t_us);
  bus.tick(t_us);
  return bus.collectReplies(wait_us) == bus.size();
}

/// Absolute-deadline pacing for realtime mode; returns true if the deadline was already missed.
bool sleepUntil(std::int64_t deadline_ns) {
  if (monoNs() > deadline_ns) return true;
  timespec ts{static_cast<time_t>(deadline_ns / 1000000000LL),
              static_cast<long>(deadline_ns % 1000000000LL)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
  return false;
}

void runPhase1(const Options& o, MotorBus& bus, Results& r) {
  const std::int64_t dt_us = 1000;
  const long ticks = std::lround(o.seconds * 1000.0);
  std::vector<JointCommand> cmd(bus.size());
  r.rtt_ns.reserve(static_cast<std::size_t>(ticks) * bus.size());
  const std::int64_t t0_ns = monoNs();
  for (long k = 0; k < ticks; ++k) {
    const std::int64_t t_us = k * dt_us;
    // realtime: collect for 0.8 dt after sending; lockstep: wait (bounded) for every reply.
    const int wait_us = o.realtime ? static_cast<int>(dt_us * 8 / 10) : 50000;
    if (!oneTick(bus, cmd, t_us, wait_us)) {
      ++r.incomplete_ticks;
    }
    for (std::size_t i = 0; i < bus.size(); ++i) {
      if (bus.status(i).replied) r.rtt_ns.push_back(bus.status(i).last_rtt_ns);
    }
    ++r.ticks;
    if (o.realtime && sleepUntil(t0_ns + (k + 1) * dt_us * 1000)) ++r.deadline_misses;
  }
  r.fault_in_phase1 = bus.faults() != kFaultNone;
}

/// Emulator silent from now on; counts ticks until the bus commands damping (sent that tick).
void runPhase2(const Options& o, MotorBus& bus, MotorEmulator& emu, Results& r) {
  std::vector<JointCommand> cmd(bus.size());
  bus.clearFaults();
  emu.setSilent(true);
  const std::int64_t t_base = static_cast<std::int64_t>(r.ticks) * 1000;
  for (int k = 1; k <= 20; ++k) {
    oneTick(bus, cmd, t_base + k * 1000, o.realtime ? 800 : 2000);
    if (bus.mode() == CommandMode::kDamping && r.damping_after_ticks < 0) r.damping_after_ticks = k;
  }
}

/// Best effort SCHED_FIFO + locked memory (root only); realtime mode only.
void makeRealtime(int priority) {
  sched_param sp{};
  sp.sched_priority = priority;
  if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) != 0)
    std::fprintf(stderr, "note: no SCHED_FIFO\n");
  mlockall(MCL_CURRENT | MCL_FUTURE);
}

double percentile(std::vector<std::int64_t> v, double p) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const std::size_t idx =
      std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5));
  return static_cast<double>(v[idx]) * 1e-3;
}

bool wireDamped(const RotorPlant& plant, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!plant.damped[i].load()) return false;
  }
  return true;
}

/// Frame accounting after the emulator thread joined; prints the result line. True on PASS.
bool judgeAndPrint(const Options& o, const Results& r, const MotorBusStats& s1, const MotorBus& bus,
                   const MotorEmulator& emu, const Link& link) {
  // Totals over both phases, read after the emulator thread has joined (no race). Phase 2 is
  // silent, so every reply was sent in phase 1 and drained by the bus by the end of phase 2.
  const MotorBusStats& st = bus.stats();
  const std::int64_t lost_cmd =
      static_cast<std::int64_t>(st.frames_sent) -
      static_cast<std::int64_t>(emu.stats().commands + emu.stats().special_frames);
  const std::int64_t lost_reply =
      static_cast<std::int64_t>(emu.stats().replies_sent) - static_cast<std::int64_t>(st.replies);
  const std::uint64_t malformed = st.replies_malformed + st.replies_unknown_motor +
                                  link.bridge->stats().rx_malformed +
                                  link.motors->stats().rx_malformed +
                                  link.bridge->stats().rx_dropped + link.motors->stats().rx_dropped;
  bool pass = lost_cmd == 0 && lost_reply == 0 && malformed == 0 && !r.fault_in_phase1 &&
              st.send_failures == 0 && r.damping_after_ticks > 0 && r.damping_after_ticks <= 5 &&
              r.wire_damped;
  if (o.realtime && o.require_no_miss && s1.missed_replies != 0) pass = false;
  std::printf(
      "CAN_LINK_RESULT %s transport=%s mode=%s motors=%d ticks=%llu wall_s=%.3f rate_hz=%.1f "
      "frames_tx=%llu frames_rx=%llu lost_cmd=%lld lost_reply=%lld malformed=%llu "
      "missed_replies=%llu "
      "incomplete_ticks=%llu deadline_misses=%llu fault_phase1=%d rtt_us_p50=%.1f rtt_us_p99=%.1f "
      "rtt_us_max=%.1f damping_after_ticks=%d wire_damped=%d\n",
      pass ? "PASS" : "FAIL", o.transport.c_str(), o.realtime ? "realtime" : "lockstep", o.motors,
      static_cast<unsigned long long>(r.ticks), r.wall_s, static_cast<double>(r.ticks) / r.wall_s,
      static_cast<unsigned long long>(s1.frames_sent), static_cast<unsigned long long>(s1.replies),
      static_cast<long long>(lost_cmd), static_cast<long long>(lost_reply),
      static_cast<unsigned long long>(malformed),
      static_cast<unsigned long long>(s1.missed_replies),
      static_cast<unsigned long long>(r.incomplete_ticks),
      static_cast<unsigned long long>(r.deadline_misses), r.fault_in_phase1 ? 1 : 0,
      percentile(r.rtt_ns, 0.5), percentile(r.rtt_ns, 0.99), percentile(r.rtt_ns, 1.0),
      r.damping_after_ticks, r.wire_damped ? 1 : 0);
  return pass;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  Link link;
  try {
    link = openLink(o);
  } catch (const CanError& e) {
    std::printf("CAN_LINK_RESULT FAIL transport=%s error=\"%s\"\n", o.transport.c_str(), e.what());
    return 1;
  }
  const BridgeConfig cfg = makeConfig(o.motors);
  std::vector<EmulatedMotor> em;
  for (const MotorConfig& m : cfg.motors) em.push_back(EmulatedMotor{m.can_id, m.ranges, 8, 0});
  RotorPlant plant;
  plant.q.assign(cfg.motors.size(), 0.0);
  plant.qd.assign(cfg.motors.size(), 0.0);
  plant.damped = std::make_unique<std::atomic<bool>[]>(cfg.motors.size());
  for (const MotorConfig& m : cfg.motors)
    plant.damping_kd.push_back(m.damping_kd / (m.gear_ratio * m.gear_ratio));
  MotorEmulator emu(em, *link.motors,
                    [&plant](std::size_t i, const MotorPlantInput& in) { return plant(i, in); });
  MotorBus bus(cfg, {link.bridge.get()});

  std::atomic<bool> stop{false};
  std::thread motor_thread([&] {
    if (o.realtime) makeRealtime(80);
    while (!stop.load()) emu.processPending(2000);
  });
  if (o.realtime) makeRealtime(70);
  bus.start(0);
  Results r;
  const std::int64_t wall0 = monoNs();
  runPhase1(o, bus, r);
  r.wall_s = static_cast<double>(monoNs() - wall0) * 1e-9;
  const MotorBusStats s1 = bus.stats();
  runPhase2(o, bus, emu, r);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // let the last frames land
  r.wire_damped = wireDamped(plant, cfg.motors.size());
  bus.stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  stop.store(true);
  motor_thread.join();

  return judgeAndPrint(o, r, s1, bus, emu, link) ? 0 : 1;
}
