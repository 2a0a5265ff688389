// Lockstep real-time factor of the full LCM loop: sim_bridge (lockstep) and
// rpc_pd_hold as two real processes over udpm; N ticks, sim time / wall time.
//   bench_lockstep_rtf [sim_config] [ticks]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../../tests/runtime/test_helpers.hpp"
#include "rpc/runtime/clock.hpp"

int main(int argc, char** argv) {
  const std::string cfg = argc >= 2 ? argv[1] : "config/sim/humanoid_mujoco.yaml";
  const int ticks = argc >= 3 ? std::atoi(argv[2]) : 10000;
  const std::string url = rpc::test::unique_udpm_url(77);
  const std::string bin = std::string(RPC_BINARY_DIR) + "/bin/";
  const pid_t hold = rpc::test::spawn({bin + "rpc_pd_hold", "--lcm", url, "--kp", "300", "--kd", "5",
                                       "--exit-after-ticks", std::to_string(ticks)});
  usleep(300000);
  const int64_t t0 = rpc::runtime::mono_us();
  const pid_t sim = rpc::test::spawn({bin + "sim_bridge", "--config", cfg, "--lcm", url});
  const int st = rpc::test::wait_for(hold, 600.0);
  const double wall = static_cast<double>(rpc::runtime::mono_us() - t0) * 1e-6;
  ::kill(sim, SIGTERM);
  rpc::test::wait_for(sim, 5.0);
  const double sim_time = ticks * 0.001;
  std::printf("| %s | %d ticks | %.2f s wall (incl. start-up) | RTF %.1f | pd_hold exit %d |\n", cfg.c_str(), ticks,
              wall, sim_time / wall, WIFEXITED(st) ? WEXITSTATUS(st) : -1);
  return 0;
}
