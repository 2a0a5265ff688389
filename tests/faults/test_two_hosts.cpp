// Two hosts (issue 14): two network namespaces joined by a veth pair make a two-host LAN. The
// robot side (motor_emulator + hw_bridge) runs in one, the control side (KF estimator, IHWBC
// controller, scenario) in the other; LCM crosses the pair with ttl=1 and a multicast route, the
// commands authenticated (both sides share the key). The humanoid must balance through a push
// (the scenario fails on a fall). The control side's lcm-logger gives the figures: the lockstep
// real-time factor, and per tick the hop JOINT_COMMAND(k) -> SENSORS(k+1) as seen on the control
// host (wire both ways + bridge + emulator) next to SENSORS(k) -> JOINT_COMMAND(k) there.
// Needs root (namespaces, veth); skipped otherwise.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <string>
#include <vector>

#include "../runtime/test_helpers.hpp"

namespace {

const std::string kRoot = RPC_SOURCE_DIR;

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

// A process sleeping in a network namespace of its own (the namespace lives as long as it does).
struct Namespace {
  pid_t pid = -1;
  explicit Namespace() { pid = rpc::test::spawn({"/usr/bin/unshare", "-n", "/bin/sleep", "600"}); }
  ~Namespace() { rpc::test::kill_and_reap(pid); }
  std::string enter() const { return "nsenter -t " + std::to_string(pid) + " -n "; }
};

int64_t be64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return static_cast<int64_t>(v);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

TEST(TwoHosts, HumanoidBalancesAcrossAVethPair) {
  if (::geteuid() != 0 || sh("unshare -n true") != 0) GTEST_SKIP() << "needs root and unshare";
  Namespace robot_host, control_host;
  usleep(200000);
  const std::string tag = std::to_string(::getpid() % 10000);
  const std::string va = "rpcA" + tag, vb = "rpcB" + tag;
  ASSERT_EQ(sh("ip link add " + va + " type veth peer name " + vb), 0);
  ASSERT_EQ(sh("ip link set " + va + " netns " + std::to_string(robot_host.pid)), 0);
  ASSERT_EQ(sh("ip link set " + vb + " netns " + std::to_string(control_host.pid)), 0);
  for (const auto& [ns, dev, addr] : {std::make_tuple(&robot_host, va, "10.77.0.1/24"),
                                      std::make_tuple(&control_host, vb, "10.77.0.2/24")}) {
    const std::string e = ns->enter();
    ASSERT_EQ(sh(e + "ip link set lo up && " + e + "ip addr add " + addr + " dev " + dev + " && " + e + "ip link set " +
                 dev + " up && " + e + "ip route add 224.0.0.0/4 dev " + dev),
              0);
  }

  const std::string key = testing::TempDir() + "/two_hosts_" + tag + ".key";
  std::ofstream(key, std::ios::binary) << std::string(32, 't');
  ::chmod(key.c_str(), 0600);
  const std::string url = "udpm://239.255.76.67:" + std::to_string(21000 + ::getpid() % 9000) + "?ttl=1";
  const std::string log = testing::TempDir() + "/two_hosts_" + tag + ".lcm";
  const std::string env = "RPC_AUTH_KEY=" + key + " RPC_NO_REALTIME=1 ";
  const std::string sup = rpc::test::bin("rpc_supervisor");
  const std::string launch_dir = kRoot + "/tests/faults/launch";
  const pid_t robot = rpc::test::spawn({"/bin/sh", "-c", "cd " + kRoot + " && exec " + robot_host.enter() + "env " + env + sup + " up two_hosts_robot_hw --launch-dir " +
                                                   launch_dir + " --lcm '" + url + "' > " + log + ".robot.txt 2>&1"});
  usleep(1500000);  // the robot side is up (enter-motor-mode done) before the control side starts
  const int control = sh("cd " + kRoot + " && " + control_host.enter() + "env " + env + sup + " up two_hosts_control_hw --launch-dir " + launch_dir +
                         " --lcm '" + url + "' --log " + log + " > " + log + ".control.txt 2>&1");
  ::kill(robot, SIGINT);
  rpc::test::wait_for(robot, 20.0);
  std::ifstream rtxt(log + ".robot.txt"), ctxt(log + ".control.txt");
  const std::string robot_out((std::istreambuf_iterator<char>(rtxt)), std::istreambuf_iterator<char>());
  const std::string control_out((std::istreambuf_iterator<char>(ctxt)), std::istreambuf_iterator<char>());
  sh("ip link del " + va + " 2> /dev/null");  // (gone with its namespace anyway)
  EXPECT_TRUE(WIFEXITED(control) && WEXITSTATUS(control) == 0)
      << "the scenario saw a fall or a process failed\n--- control host\n" << control_out << "\n--- robot host\n" << robot_out;
  EXPECT_NE(control_out.find("commands authenticated"), std::string::npos) << control_out;

  // Per tick on the control host's clock: SENSORS(k) -> JOINT_COMMAND(k) and JOINT_COMMAND(k) -> SENSORS(k+1).
  std::map<int64_t, int64_t> sensors, commands, sensors_utime;
  {
    lcm::LogFile f(log, "r");
    ASSERT_TRUE(f.good());
    while (const lcm::LogEvent* ev = f.readNextEvent()) {
      if (ev->datalen < 24) continue;
      const auto* d = static_cast<const uint8_t*>(ev->data);
      if (ev->channel == "SENSORS") {
        sensors.emplace(be64(d + 16), ev->timestamp);
        sensors_utime.emplace(be64(d + 16), be64(d + 8));
      }
      if (ev->channel == "JOINT_COMMAND") commands.emplace(be64(d + 16), ev->timestamp);
    }
  }
  std::vector<double> local, across;
  for (const auto& [k, t] : commands) {
    if (sensors.count(k)) local.push_back(static_cast<double>(t - sensors.at(k)));
    if (sensors.count(k + 1)) across.push_back(static_cast<double>(sensors.at(k + 1) - t));
  }
  ASSERT_GT(sensors.size(), 3000u);
  const double robot_s = static_cast<double>(sensors_utime.rbegin()->second - sensors_utime.begin()->second) * 1e-6;
  const double wall_s = static_cast<double>(sensors.rbegin()->second - sensors.begin()->second) * 1e-6;
  std::printf("[two hosts] %zu ticks, %.2f s robot in %.2f s wall (lockstep RTF %.2f); control host: SENSORS -> "
              "JOINT_COMMAND p50 %.0f / p99 %.0f us; JOINT_COMMAND(k) -> SENSORS(k+1) across the pair p50 %.0f / p99 "
              "%.0f us\n",
              sensors.size(), robot_s, wall_s, robot_s / wall_s, percentile(local, 0.5), percentile(local, 0.99),
              percentile(across, 0.5), percentile(across, 0.99));
  std::remove(log.c_str());
  std::remove(key.c_str());
}

}  // namespace
