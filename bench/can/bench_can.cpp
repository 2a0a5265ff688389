// CAN layer benchmarks.
//  BM_ProtocolPackUnpack25   : 25 x packCommand + 25 x unpackReply (pure protocol cost).
//  BM_BridgeTick25           : one MotorBus tick for 25 motors: drain + unpack 25 replies, multi-
//                              turn, limit/safety checks, gain blend, pack + send 25 commands, over
//                              the in-process LoopbackCanBus (transport cost included).
//  BM_UdpFramesOneWay        : frames/s through UdpCanTransport on 127.0.0.1 (send 64, receive 64).
//  BM_UdpLinkLockstep25      : full link, MotorBus + MotorEmulator thread over UDP, one tick with
//                              all 25 replies collected per iteration; frames = 50 per tick.
#include <benchmark/benchmark.h>

#include <atomic>
#include <thread>
#include <vector>

#include "rpc/can/loopback_can_bus.hpp"
#include "rpc/can/motor_bus.hpp"
#include "rpc/can/motor_emulator.hpp"
#include "rpc/can/udp_can_transport.hpp"

namespace {

using namespace rpc::can;

constexpr int kMotors = 25;

BridgeConfig config() {
  BridgeConfig c;
  c.buses.push_back(BusConfig{"can0", 0, 8});
  c.safety.gain_ramp_time = 0.0;
  c.safety.command_timeout = 1e9;
  for (int i = 0; i < kMotors; ++i) {
    MotorConfig m;
    m.joint = "j" + std::to_string(i);
    m.bus = "can0";
    m.can_id = static_cast<std::uint32_t>(i + 1);
    m.gear_ratio = 6.0;
    c.motors.push_back(m);
  }
  return c;
}

void BM_ProtocolPackUnpack25(benchmark::State& state) {
  const MotorRanges r;
  std::vector<can_frame> replies(kMotors);
  for (int i = 0; i < kMotors; ++i) {
    MotorReply mr;
    mr.motor_id = static_cast<std::uint8_t>(i + 1);
    mr.position = 0.1 * i;
    packReply(mr, r, 8, 0, replies[i]);
  }
  can_frame f;
  MotorReply out;
  double q = 0.0;
  for (auto _ : state) {
    for (int i = 0; i < kMotors; ++i) {
      packCommand(MotorCommand{q + i, 1.0, 20.0, 0.5, 0.1}, r, static_cast<std::uint32_t>(i + 1),
                  f);
      benchmark::DoNotOptimize(f);
      unpackReply(replies[i], r, out);
      benchmark::DoNotOptimize(out);
    }
    q += 1e-6;
  }
  state.SetItemsProcessed(state.iterations() * kMotors);
}
BENCHMARK(BM_ProtocolPackUnpack25);

void BM_BridgeTick25(benchmark::State& state) {
  LoopbackCanBus loop;
  auto bridge = loop.connect("bridge", 4096), motors = loop.connect("motors", 4096);
  MotorBus bus(config(), {bridge.get()});
  std::vector<can_frame> replies(kMotors);
  for (int i = 0; i < kMotors; ++i) {
    MotorReply mr;
    mr.motor_id = static_cast<std::uint8_t>(i + 1);
    mr.position = 0.05 * i;
    packReply(mr, MotorRanges{}, 8, 0, replies[i]);
  }
  std::vector<JointCommand> cmd(kMotors, JointCommand{0.1, 0.0, 0.5, 30.0, 1.0});
  std::int64_t t = 0;
  bus.start(t);
  can_frame sink;
  for (auto _ : state) {
    for (const can_frame& f : replies) motors->send(f);  // the motors' answers to the last tick
    bus.setCommand(cmd.data(), cmd.size(), t);
    bus.tick(t);
    while (motors->receive(sink, 0)) {
    }
    t += 1000;
  }
  if (bus.faults() != kFaultNone || bus.stats().replies_malformed != 0)
    state.SkipWithError("bus faulted");
  state.SetItemsProcessed(state.iterations() * kMotors);
}
BENCHMARK(BM_BridgeTick25);

void BM_UdpFramesOneWay(benchmark::State& state) {
  UdpCanTransport a("a", 0, 0), b("b", 0, 0);
  a.setRemotePort(b.localPort());
  can_frame f{};
  f.can_id = 1;
  f.can_dlc = 8;
  std::int64_t lost = 0;
  for (auto _ : state) {
    for (int i = 0; i < 64; ++i) a.send(f);
    for (int i = 0; i < 64; ++i) {
      if (!b.receive(f, 10000)) ++lost;
    }
  }
  state.counters["lost"] = static_cast<double>(lost);
  state.SetItemsProcessed(state.iterations() * 64);
}
BENCHMARK(BM_UdpFramesOneWay);

void BM_UdpLinkLockstep25(benchmark::State& state) {
  UdpCanTransport bt("can0", 0, 0);
  UdpCanTransport mt("motors", 0, bt.localPort());
  bt.setRemotePort(mt.localPort());
  const BridgeConfig cfg = config();
  std::vector<EmulatedMotor> em;
  for (const MotorConfig& m : cfg.motors) em.push_back(EmulatedMotor{m.can_id, m.ranges, 8, 0});
  MotorEmulator emu(em, mt, [](std::size_t, const MotorPlantInput& in) {
    return MotorPlantOutput{in.q_des, in.qd_des, in.tau_ff, 30, 0};
  });
  std::atomic<bool> stop{false};
  std::thread th([&] {
    while (!stop.load()) emu.processPending(1000);
  });
  MotorBus bus(cfg, {&bt});
  std::vector<JointCommand> cmd(kMotors, JointCommand{0.1, 0.0, 0.0, 30.0, 1.0});
  std::int64_t t = 0, incomplete = 0;
  bus.start(t);
  bus.collectReplies(100000);
  for (auto _ : state) {
    bus.setCommand(cmd.data(), cmd.size(), t);
    bus.tick(t);
    if (bus.collectReplies(100000) != bus.size()) ++incomplete;
    t += 1000;
  }
  stop.store(true);
  th.join();
  state.counters["incomplete_ticks"] = static_cast<double>(incomplete);
  state.SetItemsProcessed(state.iterations() * 2 * kMotors);  // frames (commands + replies)
}
BENCHMARK(BM_UdpLinkLockstep25)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
