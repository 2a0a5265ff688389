// The nodes driven without multicast (issue 13): each node on a MemoryBus, fed and read by the
// test — the estimator's repeat / stale / wrong-size handling, the planner's answers, the
// controller's lockstep repeat, out-of-order refusal, plan handshake, timed events and an
// allocation-free tick (ground-truth pairing included), the scenario's event timing and fall
// detection, the supervisor's process monitor. (The bridge node: tests/bridge.)
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <memory>
#include <vector>

#include "../../tools/scenario/scenario_node.hpp"
#include "../../tools/supervisor/process_monitor.hpp"
#include "alloc_counter.hpp"
#include "rpc/bus/memory_bus.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/codec/codec.hpp"
#include "rpc/controller/controller_node.hpp"
#include "rpc/controller/mpc_messages.hpp"
#include "rpc/controller/mpc_node.hpp"
#include "rpc/estimator/estimator_node.hpp"
#include "rpc/planner/plan_builder.hpp"
#include "rpc/planner/planner_node.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/sim_bridge/sim_bridge_node.hpp"

namespace {

using rpc::bus::Reject;

rpc::node::NodeContext context(rpc::bus::Bus& bus, const std::string& name, std::vector<std::string> argv) {
  argv.insert(argv.begin(), name);
  argv.insert(argv.end(), {"--name", name});
  std::vector<char*> v;
  for (auto& a : argv) v.push_back(a.data());
  return rpc::node::NodeContext{bus, rpc::runtime::parse_process_args(static_cast<int>(v.size()), v.data(), name), true};
}

int64_t invalid(rpc::bus::Bus& bus, const std::string& channel) {
  return bus.stats().channel(channel).rejected[static_cast<std::size_t>(Reject::kInvalid)];
}

// Nodes on one MemoryBus, stepped by the test: deliver everything, poll every node.
struct Loop {
  rpc::bus::MemoryBus bus;
  std::vector<std::unique_ptr<rpc::node::Node>> nodes;
  template <class N>
  N& add(std::unique_ptr<rpc::node::Node> n) {
    nodes.push_back(std::move(n));
    return static_cast<N&>(*nodes.back());
  }
  void start() {
    for (auto& n : nodes) n->start();
    bus.handle(0);
  }
  void step() {
    bus.handle(0);
    const int64_t now = rpc::runtime::mono_us();
    for (auto& n : nodes) n->poll(now);
    bus.handle(0);
  }
  bool step_until(const std::function<bool()>& done, int max_steps = 20000) {
    for (int i = 0; i < max_steps && !done(); ++i) step();
    return done();
  }
};

// An OPERATOR command from the test.
void send_operator(rpc::bus::Bus& bus, int id, const std::string& command, const std::vector<double>& values = {}) {
  rpc::operator_command_t op{};
  op.command = command;
  op.command_id = id;
  op.source = "test";
  op.values = values;
  op.num_values = static_cast<int16_t>(values.size());
  rpc::bus::publish(bus, "OPERATOR", op);
}

// A SENSORS sample of the humanoid standing in its initial posture (read from MuJoCo).
rpc::sensors_t standing_sensors(int64_t seq) {
  const auto c = rpc::config::Config::load("config/sim/humanoid_mujoco.yaml");
  const auto robot = rpc::robot::load_robot_of(c);
  rpc::sim::SimRobot sim(rpc::sim::load_sim_config(c, robot));
  rpc::interface::SensorData s;
  s.resize(sim.num_joints(), sim.num_feet());
  sim.read(s);
  s.seq = seq;
  s.utime = (seq - 1) * 1000;
  rpc::sensors_t m{};
  rpc::codec::to_msg(s, m);
  return m;
}

// ---- estimator ---------------------------------------------------------------------------------
TEST(EstimatorNode, RepeatsStaleAndWrongSizes) {
  rpc::bus::MemoryBus bus;
  auto ctx = context(bus, "estimator", {"--config", "config/estimator/humanoid.yaml"});
  auto node = rpc::estimator::EstimatorNode::make(ctx);
  std::vector<rpc::state_t> states;
  rpc::bus::subscribe<rpc::state_t>(bus, "STATE", [&](const rpc::state_t& s) { states.push_back(s); });
  node->start();
  rpc::sensors_t s = standing_sensors(1);
  rpc::bus::publish(bus, "SENSORS", s);
  bus.handle(0);
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].seq, 1);
  rpc::bus::publish(bus, "SENSORS", s);  // the lockstep bridge re-sends SENSORS(1)
  bus.handle(0);
  ASSERT_EQ(states.size(), 2u) << "a repeat re-publishes STATE(1)";
  EXPECT_EQ(states[1].seq, 1);
  EXPECT_EQ(states[1].base_pos[2], states[0].base_pos[2]);
  rpc::sensors_t next = standing_sensors(2);
  rpc::bus::publish(bus, "SENSORS", next);
  bus.handle(0);
  ASSERT_EQ(states.size(), 3u);
  rpc::bus::publish(bus, "SENSORS", s);  // stale: seq 1 after 2
  rpc::sensors_t wrong = standing_sensors(3);
  wrong.num_joints = 5;
  wrong.q.resize(5);
  wrong.qd.resize(5);
  wrong.tau.resize(5);
  rpc::bus::publish(bus, "SENSORS", wrong);
  rpc::sensors_t nan = standing_sensors(4);
  nan.imu_gyro[1] = std::numeric_limits<double>::quiet_NaN();
  rpc::bus::publish(bus, "SENSORS", nan);
  bus.handle(0);
  EXPECT_EQ(states.size(), 3u) << "stale, wrong-size and NaN samples publish nothing";
  EXPECT_EQ(invalid(bus, "SENSORS"), 3);
  rpc::bus::publish(bus, "SENSORS", standing_sensors(5));
  bus.handle(0);
  ASSERT_EQ(states.size(), 4u);
  EXPECT_EQ(states[3].rejected_inputs, 3);
}

// ---- planner -----------------------------------------------------------------------------------
rpc::plan_request_t request(int id, const char* command) {
  rpc::planning::PlanRequest r;
  r.request_id = id;
  r.t_request = 1.0;
  r.t_start = 1.05;
  r.left_pos = Eigen::Vector3d(0, 0.09, 0);
  r.right_pos = Eigen::Vector3d(0, -0.09, 0);
  r.com = r.dcm = Eigen::Vector3d(0, 0, 0.69);
  r.base_pos = Eigen::Vector3d(0, 0, 0.75);
  rpc::plan_request_t m{};
  rpc::codec::to_msg(r, m);
  m.command = command;
  return m;
}

TEST(PlannerNode, AnswersEveryRequestAndNamesWhatItRefuses) {
  rpc::bus::MemoryBus bus;
  auto ctx = context(bus, "planner", {"--config", "config/planner/humanoid.yaml"});
  auto node = rpc::planner::PlannerNode::make(ctx);
  std::vector<rpc::locomotion_plan_t> plans;
  rpc::bus::subscribe<rpc::locomotion_plan_t>(bus, "LOCOMOTION_PLAN", [&](const rpc::locomotion_plan_t& p) { plans.push_back(p); });
  rpc::bus::publish(bus, "PLAN_REQUEST", request(3, "walk-forward"));
  rpc::bus::publish(bus, "PLAN_REQUEST", request(4, "moonwalk"));
  auto nan = request(5, "turn-left");
  nan.com_pos[0] = std::nan("");
  rpc::bus::publish(bus, "PLAN_REQUEST", nan);
  bus.handle(0);
  ASSERT_EQ(plans.size(), 3u);
  EXPECT_EQ(plans[0].request_id, 3);
  EXPECT_TRUE(plans[0].accepted);
  EXPECT_GT(plans[0].num_footsteps, 0);
  EXPECT_EQ(plans[0].t_plan_start_utime, 1050000);
  EXPECT_FALSE(plans[1].accepted);
  EXPECT_EQ(plans[1].reason, "unknown command 'moonwalk'");
  EXPECT_FALSE(plans[2].accepted);
  EXPECT_NE(plans[2].reason.find("non-finite"), std::string::npos);
  EXPECT_EQ(invalid(bus, "PLAN_REQUEST"), 2);
}

// ---- controller ----------------------------------------------------------------------------------
// The humanoid in MuJoCo, the KF estimator and the controller in one loop (no planner: the test
// answers PLAN_REQUEST itself when it wants to).
struct StandingLoop : Loop {
  rpc::sim_bridge::SimBridgeNode* sim = nullptr;
  rpc::controller::ControllerNode* ctl = nullptr;
  std::vector<rpc::joint_command_t> commands;
  std::vector<rpc::plan_request_t> requests;
  std::vector<rpc::controller_status_t> statuses;
  bool record = true;  // the test's own copies allocate: off while counting the nodes' allocations
  explicit StandingLoop(const std::vector<std::string>& controller_args = {}) {
    auto c1 = context(bus, "sim_bridge", {"--config", "config/sim/humanoid_mujoco.yaml"});
    sim = &add<rpc::sim_bridge::SimBridgeNode>(rpc::sim_bridge::SimBridgeNode::make(c1));
    const bool gt = !controller_args.empty();
    if (!gt) {
      auto c2 = context(bus, "estimator", {"--config", "config/estimator/humanoid.yaml"});
      add<rpc::estimator::EstimatorNode>(rpc::estimator::EstimatorNode::make(c2));
    }
    std::vector<std::string> a{"--config", "config/controller/humanoid.yaml"};
    a.insert(a.end(), controller_args.begin(), controller_args.end());
    auto c3 = context(bus, "controller", a);
    ctl = &add<rpc::controller::ControllerNode>(rpc::controller::ControllerNode::make(c3));
    rpc::bus::subscribe<rpc::joint_command_t>(bus, "JOINT_COMMAND", [this](const rpc::joint_command_t& m) {
      if (record) commands.push_back(m);
    });
    rpc::bus::subscribe<rpc::plan_request_t>(bus, "PLAN_REQUEST", [this](const rpc::plan_request_t& m) {
      if (record) requests.push_back(m);
    });
    rpc::bus::subscribe<rpc::controller_status_t>(bus, "CONTROLLER_STATUS",
                                                  [this](const rpc::controller_status_t& m) {
      if (record) statuses.push_back(m);
    });
    start();
  }
  void run_to(double t) {
    ASSERT_TRUE(step_until([&] { return sim->utime() >= static_cast<int64_t>(t * 1e6); }));
  }
};

TEST(ControllerNode, LockstepRepeatAndOutOfOrderState) {
  StandingLoop loop;
  loop.run_to(0.2);
  // Re-publish the newest STATE: the controller answers with the same command, without a tick.
  rpc::state_t last{};
  rpc::bus::subscribe<rpc::state_t>(loop.bus, "STATE", [&](const rpc::state_t& s) { last = s; });
  loop.step();
  const int64_t ticks = loop.ctl->ticks();
  const rpc::joint_command_t answered = loop.commands.back();
  ASSERT_EQ(answered.seq, last.seq);
  rpc::bus::publish(loop.bus, "STATE", last);
  loop.bus.handle(0);
  EXPECT_EQ(loop.ctl->ticks(), ticks) << "a repeat is not a new tick";
  ASSERT_EQ(loop.commands.back().seq, last.seq);
  EXPECT_EQ(loop.commands.back().q_des, answered.q_des);
  // An older STATE (out of order) is refused and counted.
  rpc::state_t old = last;
  old.seq -= 5;
  old.utime -= 5000;
  const auto n = loop.commands.size();
  rpc::bus::publish(loop.bus, "STATE", old);
  loop.bus.handle(0);
  EXPECT_EQ(loop.commands.size(), n);
  EXPECT_EQ(invalid(loop.bus, "STATE"), 1);
}

TEST(ControllerNode, PlanHandshakeHoldsThePlanStartTickUntilThePlanArrives) {
  StandingLoop loop;
  loop.run_to(1.5);  // Balance
  rpc::operator_command_t op{};
  op.command = "walk-forward";
  op.command_id = 9;
  op.source = "test";
  rpc::bus::publish(loop.bus, "OPERATOR", op);
  ASSERT_TRUE(loop.step_until([&] { return !loop.requests.empty(); }, 10));
  const rpc::plan_request_t req = loop.requests.back();
  EXPECT_EQ(req.command, "walk-forward");
  EXPECT_EQ(req.t_plan_start_utime - req.utime, 50000) << "walking.plan_margin";
  // Run up to the plan start: the controller parks that tick, so the lockstep bridge waits.
  ASSERT_TRUE(loop.step_until([&] { return loop.ctl->parked(); }, 200));
  const int64_t held = loop.sim->seq();
  for (int i = 0; i < 20; ++i) loop.step();
  EXPECT_EQ(loop.sim->seq(), held) << "no JOINT_COMMAND for the plan start tick, no step";
  EXPECT_TRUE(loop.ctl->parked());
  // The plan arrives (built here with the planner's algorithm): the held tick runs, walking starts.
  rpc::planner::PlanBuilder builder(rpc::planner::load_planner_config("config/planner/humanoid.yaml"));
  rpc::planning::PlanRequest r;
  ASSERT_TRUE(rpc::codec::from_msg(req, r));
  rpc::planning::LocomotionPlan plan;
  ASSERT_TRUE(builder.build(r, plan)) << plan.reason;
  rpc::locomotion_plan_t msg{};
  rpc::codec::to_msg(plan, msg);
  rpc::bus::publish(loop.bus, "LOCOMOTION_PLAN", msg);
  loop.step();
  EXPECT_FALSE(loop.ctl->parked()) << "the held tick ran on the plan's arrival";
  // Its JOINT_COMMAND reaches the bridge within this step; the bridge steps on its next poll.
  EXPECT_TRUE(loop.step_until([&] { return loop.sim->seq() > held; }, 2));
  loop.run_to(r.t_start + 0.3);
  EXPECT_NE(loop.ctl->arch().locomotion().current_name(), "Balance") << "walking";
}

TEST(ControllerNode, TimedEventAppliesAtItsTick) {
  StandingLoop loop;
  loop.run_to(1.0);
  rpc::task_gains_t g{};
  g.request_id = 77;
  g.task = "com";
  g.field = "kp";
  g.values = {150, 150, 150};
  g.num_values = 3;
  g.effect_utime = 1300000;
  rpc::bus::publish(loop.bus, "GAINS", g);
  loop.run_to(1.29);
  for (const auto& s : loop.statuses) EXPECT_NE(s.last_gains_request_id, 77) << "before its time";
  loop.run_to(1.31);
  int64_t acked_at = -1;
  for (const auto& s : loop.statuses) {
    if (s.last_gains_request_id == 77 && acked_at < 0) acked_at = s.utime;
  }
  EXPECT_EQ(acked_at, 1299000) << "acknowledged with the last tick before the event's tick";
}

TEST(ControllerNode, GroundTruthPairingTickDoesNotAllocate) {
  StandingLoop loop({"--input", "ground_truth"});
  loop.run_to(1.5);  // warm: every buffer at its size, Balance
  std::size_t allocations = 0;
  loop.record = false;
  for (int k = 0; k < 300; ++k) {
    rpc::test::AllocGuard g;
    loop.step();  // bridge step, SENSORS + GROUND_TRUTH, pairing, controller tick, JOINT_COMMAND
    allocations += g.count();
  }
  EXPECT_EQ(allocations, 0u) << "in-process ticks, ground-truth pairing included";
  EXPECT_GE(loop.ctl->ticks(), 1800);
}

// The quadruped in MuJoCo, the KF estimator and the controller trotting with the convex MPC in its
// tick (issue 15): the MPC ticks (solve, MPC_PLAN publication, lift-offs, touchdowns) allocate
// nothing either.
TEST(ControllerNode, MpcTrotTickDoesNotAllocate) {
  Loop loop;
  auto c1 = context(loop.bus, "sim_bridge", {"--config", "config/sim/quadruped_mujoco.yaml"});
  auto& sim = loop.add<rpc::sim_bridge::SimBridgeNode>(rpc::sim_bridge::SimBridgeNode::make(c1));
  auto c2 = context(loop.bus, "estimator", {"--config", "config/estimator/quadruped.yaml", "--mode", "kf"});
  loop.add<rpc::estimator::EstimatorNode>(rpc::estimator::EstimatorNode::make(c2));
  auto c3 = context(loop.bus, "controller", {"--config", "config/controller/quadruped.yaml"});
  auto& ctl = loop.add<rpc::controller::ControllerNode>(rpc::controller::ControllerNode::make(c3));
  int plans = 0;
  rpc::bus::subscribe<rpc::mpc_plan_t>(loop.bus, "MPC_PLAN", [&](const rpc::mpc_plan_t&) { ++plans; });
  loop.start();
  auto run_to = [&](double t) {
    ASSERT_TRUE(loop.step_until([&] { return sim.utime() >= static_cast<int64_t>(t * 1e6); }));
  };
  run_to(1.5);  // Balance
  ASSERT_EQ(ctl.arch().locomotion().current_name(), "Balance");
  send_operator(loop.bus, 1, "mpc-start");
  run_to(1.6);
  send_operator(loop.bus, 2, "mpc-velocity", {0.3, 0.0, 0.0});
  run_to(2.5);  // trotting, every buffer at its size
  ASSERT_EQ(ctl.arch().locomotion().current_name(), "MPCLocomotion");
  const int plans0 = plans;
  std::size_t allocations = 0;
  for (int k = 0; k < 600; ++k) {
    rpc::test::AllocGuard g;
    loop.step();  // bridge step, SENSORS, STATE, controller tick (+ MPC every 30 ms), JOINT_COMMAND
    allocations += g.count();
  }
  EXPECT_EQ(allocations, 0u) << "trotting ticks with the MPC";
  EXPECT_GE(plans - plans0, 15) << "MPC_PLAN at 33 Hz";
  EXPECT_EQ(ctl.arch().mpc()->mpc_failures(), 0);
}

// The same trot with the MPC in its own node (mpc.process, rpc_mpc on the same bus): the MPC
// tick publishes MPC_REQUEST and is held until rpc_mpc's MPC_PLAN; the controller publishes no
// MPC_PLAN of its own; both nodes' handling allocates nothing.
TEST(ControllerNode, MpcProcessTrotTickDoesNotAllocate) {
  Loop loop;
  auto c1 = context(loop.bus, "sim_bridge", {"--config", "config/sim/quadruped_mujoco.yaml"});
  auto& sim = loop.add<rpc::sim_bridge::SimBridgeNode>(rpc::sim_bridge::SimBridgeNode::make(c1));
  auto c2 = context(loop.bus, "estimator", {"--config", "config/estimator/quadruped.yaml", "--mode", "kf"});
  loop.add<rpc::estimator::EstimatorNode>(rpc::estimator::EstimatorNode::make(c2));
  auto c4 = context(loop.bus, "rpc_mpc", {"--config", "config/controller/quadruped.yaml"});
  auto& mpc = loop.add<rpc::controller::MpcNode>(rpc::controller::MpcNode::make(c4));
  auto c3 = context(loop.bus, "controller", {"--config", "config/controller/quadruped.yaml", "--mpc-process", "true"});
  auto& ctl = loop.add<rpc::controller::ControllerNode>(rpc::controller::ControllerNode::make(c3));
  int plans = 0, own = 0, requests = 0;
  rpc::bus::subscribe<rpc::mpc_plan_t>(loop.bus, "MPC_PLAN", [&](const rpc::mpc_plan_t& p) {
    ++plans;
    own += p.request_id <= 0;
  });
  rpc::bus::subscribe<rpc::mpc_request_t>(loop.bus, "MPC_REQUEST", [&](const rpc::mpc_request_t&) { ++requests; });
  loop.start();
  auto run_to = [&](double t) {
    ASSERT_TRUE(loop.step_until([&] { return sim.utime() >= static_cast<int64_t>(t * 1e6); }));
  };
  run_to(1.5);  // Balance
  ASSERT_EQ(ctl.arch().locomotion().current_name(), "Balance");
  EXPECT_EQ(requests, 0) << "no MPC_REQUEST outside MPCLocomotion";
  send_operator(loop.bus, 1, "mpc-start");
  run_to(1.6);
  send_operator(loop.bus, 2, "mpc-velocity", {0.3, 0.0, 0.0});
  run_to(2.5);  // trotting, every buffer at its size
  ASSERT_EQ(ctl.arch().locomotion().current_name(), "MPCLocomotion");
  const int plans0 = plans;
  std::size_t allocations = 0;
  for (int k = 0; k < 600; ++k) {
    rpc::test::AllocGuard g;
    loop.step();  // ... controller tick, every 30 ms MPC_REQUEST -> rpc_mpc -> MPC_PLAN -> the held tick
    allocations += g.count();
  }
  EXPECT_EQ(allocations, 0u) << "trotting ticks with the MPC in its own node";
  EXPECT_GE(plans - plans0, 15) << "MPC_PLAN at 33 Hz";
  EXPECT_EQ(plans, requests) << "every request answered";
  EXPECT_EQ(plans, mpc.plans());
  EXPECT_EQ(own, 0) << "the controller published an MPC_PLAN of its own";
  EXPECT_EQ(ctl.arch().mpc()->plan_misses(), 0);
  EXPECT_EQ(ctl.arch().mpc()->mpc_failures(), 0);
  EXPECT_GE(ctl.arch().mpc()->mpc_updates(), plans - 1);
}

// mpc.process with no rpc_mpc running: every MPC tick waits plan_timeout (wall time) and runs with
// the previous forces (counted); max_misses in a row stop the MPC locomotion (feet down, Balance)
// and no more requests are sent.
TEST(ControllerNode, MpcProcessMissingStopsIntoBalance) {
  Loop loop;
  auto c1 = context(loop.bus, "sim_bridge", {"--config", "config/sim/quadruped_mujoco.yaml"});
  auto& sim = loop.add<rpc::sim_bridge::SimBridgeNode>(rpc::sim_bridge::SimBridgeNode::make(c1));
  auto c2 = context(loop.bus, "estimator", {"--config", "config/estimator/quadruped.yaml", "--mode", "kf"});
  loop.add<rpc::estimator::EstimatorNode>(rpc::estimator::EstimatorNode::make(c2));
  auto c3 = context(loop.bus, "controller", {"--config", "config/controller/quadruped.yaml", "--mpc-process", "true"});
  auto& ctl = loop.add<rpc::controller::ControllerNode>(rpc::controller::ControllerNode::make(c3));
  int requests = 0;
  rpc::bus::subscribe<rpc::mpc_request_t>(loop.bus, "MPC_REQUEST", [&](const rpc::mpc_request_t&) { ++requests; });
  std::vector<rpc::ground_truth_t> truth;
  rpc::bus::subscribe<rpc::ground_truth_t>(loop.bus, "GROUND_TRUTH", [&](const rpc::ground_truth_t& g) { truth.push_back(g); });
  loop.start();
  auto run_to = [&](double t) {
    ASSERT_TRUE(loop.step_until([&] { return sim.utime() >= static_cast<int64_t>(t * 1e6); }, 200000));
  };
  run_to(1.5);
  ASSERT_EQ(ctl.arch().locomotion().current_name(), "Balance");
  send_operator(loop.bus, 1, "mpc-start");
  ASSERT_TRUE(loop.step_until([&] { return ctl.parked(); }, 50)) << "the first MPC tick waits for its plan";
  const int64_t held = sim.seq();
  const rpc::controller::MpcCoordinator& mpc = *ctl.arch().mpc();
  const int max_misses = mpc.config().process_max_misses;
  const double t0 = rpc::runtime::mono_us() * 1e-6;
  while (ctl.parked() && rpc::runtime::mono_us() * 1e-6 - t0 < 5.0) loop.step();
  ASSERT_FALSE(ctl.parked());
  const double waited = rpc::runtime::mono_us() * 1e-6 - t0;
  EXPECT_GT(sim.seq(), held - 1);
  EXPECT_GE(waited, 0.9 * mpc.config().process_timeout) << "held for plan_timeout";
  EXPECT_EQ(mpc.plan_misses(), 1);
  EXPECT_EQ(ctl.arch().locomotion().current_name(), "MPCLocomotion") << "one miss: still walking (previous forces)";
  const double t_lost = rpc::runtime::mono_us() * 1e-6;
  while (!mpc.process_lost() && rpc::runtime::mono_us() * 1e-6 - t_lost < 10.0) loop.step();
  run_to(2.5);
  EXPECT_EQ(mpc.plan_misses(), max_misses);
  EXPECT_TRUE(mpc.process_lost());
  EXPECT_EQ(requests, max_misses) << "no request after the process was declared lost";
  EXPECT_EQ(ctl.arch().locomotion().current_name(), "Balance") << "mpc-stop: feet down, Balance";
  const char* reason = "";
  const double v[3] = {0.3, 0.0, 0.0};
  EXPECT_FALSE(ctl.arch().mpc()->set_velocity(v, 3, false, &reason)) << "not walking any more";
  double min_z = 1e9;
  for (const auto& g : truth) min_z = std::min(min_z, g.base_pos[2]);
  EXPECT_GT(min_z, 0.15) << "stood throughout (the scenario's fall height)";
}

// rpc_mpc refuses (and counts) requests whose counts are not the config's or that are not finite
// (LCM's decode trusts counts: the bus checked the encoding, the node checks the sizes), a zero
// request included, and answers a good one with its request_id.
TEST(MpcNode, RefusesMalformedRequestsAndAnswersGoodOnes) {
  rpc::bus::MemoryBus bus;
  auto ctx = context(bus, "rpc_mpc", {"--config", "config/controller/humanoid.yaml", "--mpc-inertia", "predicted"});
  auto node = rpc::controller::MpcNode::make(ctx);
  node->start();
  std::vector<rpc::mpc_plan_t> plans;
  rpc::bus::subscribe<rpc::mpc_plan_t>(bus, "MPC_PLAN", [&](const rpc::mpc_plan_t& p) { plans.push_back(p); });
  const rpc::controller::ControllerConfig cfg = rpc::controller::load_controller_config("config/controller/humanoid.yaml");
  const int N = cfg.mpc.horizon;
  auto good = [&] {
    rpc::mpc_request_t m{};
    rpc::controller::size_mpc_request(m, 2, 0, 0);
    m.request_id = 1;
    m.time = 2.0;
    m.reset = true;
    m.x0[5] = 0.69;  // CoM z
    m.foot_pos[0] = {0.0, 0.08, 0.0};
    m.foot_pos[1] = {0.0, -0.08, 0.0};
    m.measured_contact = {1, 1};
    return m;
  };
  rpc::mpc_request_t zero{};
  rpc::bus::publish(bus, "MPC_REQUEST", zero);
  rpc::mpc_request_t feet = good();
  rpc::controller::size_mpc_request(feet, 4, 0, 0);
  rpc::bus::publish(bus, "MPC_REQUEST", feet);
  rpc::mpc_request_t nan = good();
  nan.x0[3] = std::numeric_limits<double>::quiet_NaN();
  rpc::bus::publish(bus, "MPC_REQUEST", nan);
  rpc::mpc_request_t joints = good();
  rpc::controller::size_mpc_request(joints, 2, 5, N + 1);  // not nq - 7
  joints.foot_pos = good().foot_pos;
  joints.measured_contact = {1, 1};
  rpc::bus::publish(bus, "MPC_REQUEST", joints);
  rpc::mpc_request_t gait = good();
  gait.gait = 7;
  rpc::bus::publish(bus, "MPC_REQUEST", gait);
  bus.handle(0);
  EXPECT_TRUE(plans.empty()) << "malformed requests are not answered";
  EXPECT_EQ(invalid(bus, "MPC_REQUEST"), 5);
  rpc::bus::publish(bus, "MPC_REQUEST", good());
  rpc::mpc_request_t second = good();
  second.request_id = 2;
  second.reset = false;
  second.time = 2.05;
  rpc::bus::publish(bus, "MPC_REQUEST", second);
  bus.handle(0);
  ASSERT_EQ(plans.size(), 2u);
  EXPECT_EQ(plans[0].request_id, 1);
  EXPECT_EQ(plans[1].request_id, 2);
  EXPECT_EQ(plans[1].status, 0);
  EXPECT_EQ(plans[1].horizon, N);
  EXPECT_EQ(plans[1].num_contacts, 2);
  ASSERT_EQ(plans[1].moment.size(), static_cast<std::size_t>(N));
  ASSERT_EQ(plans[1].com_vel.size(), static_cast<std::size_t>(N));
  EXPECT_GT(plans[1].force[0][0][2], 50.0) << "standing: the weight on both soles";
}

// ---- scenario ------------------------------------------------------------------------------------
TEST(ScenarioNode, SendsEventsAheadWithTheirEffectTimeAndDetectsAFall) {
  rpc::bus::MemoryBus bus;
  const std::string script = testing::TempDir() + "/scenario_test.yaml";
  std::ofstream(script) << "duration: 3\nlead: 0.5\nmin_base_height: 0.4\n"
                           "events:\n  - {t: 1.0, operator: sway}\n  - {t: 2.0, push: {body: pelvis, force: [0, 5, 0], "
                           "duration: 0.1}}\n";
  rpc::node::NodeContext ctx = context(bus, "scenario", {"--script", script});
  auto node = rpc::tools::ScenarioNode::make(ctx);
  std::vector<std::pair<int64_t, rpc::operator_command_t>> ops;
  std::vector<std::pair<int64_t, rpc::wrench_disturbance_t>> pushes;
  int64_t now_utime = 0;
  rpc::bus::subscribe<rpc::operator_command_t>(bus, "OPERATOR", [&](const rpc::operator_command_t& m) { ops.emplace_back(now_utime, m); });
  rpc::bus::subscribe<rpc::wrench_disturbance_t>(bus, "DISTURBANCE",
                                                 [&](const rpc::wrench_disturbance_t& m) { pushes.emplace_back(now_utime, m); });
  node->start();
  rpc::ground_truth_t g{};
  g.num_feet = 0;
  g.base_pos[2] = 0.7;
  for (now_utime = 0; now_utime <= 2500000 && !node->exit_code(); now_utime += 1000) {
    g.utime = now_utime;
    g.seq = now_utime / 1000 + 1;
    rpc::bus::publish(bus, "GROUND_TRUTH", g);
    bus.handle(0);
  }
  ASSERT_EQ(ops.size(), 1u);
  EXPECT_EQ(ops[0].first, 500000) << "sent `lead` early";
  EXPECT_EQ(ops[0].second.effect_utime, 1000000) << "named its effect time";
  ASSERT_EQ(pushes.size(), 1u);
  EXPECT_EQ(pushes[0].second.effect_utime, 2000000);
  EXPECT_FALSE(node->exit_code());
  g.base_pos[2] = 0.3;  // the base dropped below min_base_height
  g.utime += 1000;
  rpc::bus::publish(bus, "GROUND_TRUTH", g);
  bus.handle(0);
  ASSERT_TRUE(node->exit_code());
  EXPECT_EQ(*node->exit_code(), 4);
  std::remove(script.c_str());
}

// ---- supervisor ----------------------------------------------------------------------------------
TEST(ProcessMonitor, ReadinessAndLastHeard) {
  rpc::bus::MemoryBus bus;
  rpc::supervisor::ProcessMonitor monitor(bus);
  EXPECT_FALSE(monitor.ready("controller"));
  rpc::process_status_t s{};
  s.name = "controller";
  s.state = rpc::process_status_t::STATE_RUNNING;
  rpc::bus::publish(bus, "PROCESS_STATUS", s);
  bus.handle(0);
  EXPECT_TRUE(monitor.ready("controller"));
  ASSERT_NE(monitor.find("controller"), nullptr);
  EXPECT_GT(monitor.find("controller")->last_heard_us, 0);
  EXPECT_EQ(monitor.find("controller")->count, 1);
}

}  // namespace
