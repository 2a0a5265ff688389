// Test helper process: publishes COUNT sensors_t messages on CHANNEL at RATE Hz
// over URL, skipping every SKIP-th seq (0: none) so drop counting can be checked.
//   rpc_test_publisher URL CHANNEL COUNT RATE SKIP
#include <cstdlib>
#include <string>

#include "rpc/bus/lcm_bus.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/runtime/rate_loop.hpp"
#include "rpc/sensors_t.hpp"

int main(int argc, char** argv) {
  if (argc != 6) return 2;
  rpc::bus::LcmBus node(argv[1]);
  const std::string channel = argv[2];
  const int count = std::atoi(argv[3]);
  const double rate = std::atof(argv[4]);
  const int skip = std::atoi(argv[5]);
  rpc::runtime::RateLoop loop(1.0 / rate);
  rpc::sensors_t m{};
  m.num_joints = 27;
  m.q.assign(27, 0.5);
  m.qd.assign(27, 0.0);
  m.tau.assign(27, 0.0);
  m.num_feet = 2;
  m.foot_wrench.assign(2, std::vector<double>(6, 0.0));
  loop.start();
  for (int i = 1; i <= count; ++i) {
    m.seq = i;
    m.utime = i * 1000;
    if (skip == 0 || i % skip != 0) rpc::bus::publish(node, channel, m);
    loop.wait();
  }
  return 0;
}
