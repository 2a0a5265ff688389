// ExitMotorModeOnSignal: a crashing bridge process still sends exit-motor-mode to every motor.
// A forked child runs a MotorBus over UDP to this process, installs the guard and crashes
// (SIGSEGV via raise, SIGABRT via abort); the parent receives the frames and checks the child
// died by the original signal. SIGTERM must only set the shutdown flag.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <set>

#include "rpc/can/exit_motor_mode_on_signal.hpp"
#include "rpc/can/udp_can_transport.hpp"

namespace rpc::can {
namespace {

constexpr int kMotors = 5;

BridgeConfig config() {
  BridgeConfig c;
  c.buses.push_back(BusConfig{"can0", 0, 8});
  for (int i = 0; i < kMotors; ++i) {
    MotorConfig m;
    m.joint = "j" + std::to_string(i);
    m.bus = "can0";
    m.can_id = static_cast<std::uint32_t>(10 + i);
    c.motors.push_back(m);
  }
  return c;
}

/// Child body: bus on UDP towards `port`, guard installed, then `crash` (never returns).
[[noreturn]] void child(std::uint16_t port, int crash) {
  UdpCanTransport t("can0", 0, port);
  MotorBus bus(config(), {&t});
  ExitMotorModeOnSignal guard(bus);
  bus.start(0);
  if (crash == SIGABRT) std::abort();
  raise(crash);
  _exit(ExitMotorModeOnSignal::shutdownRequested() &&
                ExitMotorModeOnSignal::shutdownSignal() == crash
            ? 42
            : 1);  // the destructor of `bus` would send exit frames too: bypass it with _exit
}

/// Motor ids that received exit-motor-mode from the child.
std::set<std::uint32_t> exitFramesReceived(UdpCanTransport& rx) {
  std::set<std::uint32_t> ids;
  can_frame f;
  while (rx.receive(f, 200000)) {
    if (specialFrameKind(f) == SpecialFrame::kExitMotorMode) ids.insert(f.can_id);
  }
  return ids;
}

class SignalGuard : public ::testing::TestWithParam<int> {};

TEST_P(SignalGuard, FatalSignalSendsExitMotorModeAndDiesBySignal) {
  UdpCanTransport rx("motors", 0, 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) child(rx.localPort(), GetParam());
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
  EXPECT_EQ(WTERMSIG(status), GetParam());
  const std::set<std::uint32_t> ids = exitFramesReceived(rx);
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(kMotors));
  for (int i = 0; i < kMotors; ++i) EXPECT_TRUE(ids.count(10u + i)) << "motor id " << 10 + i;
}

INSTANTIATE_TEST_SUITE_P(Fatal, SignalGuard, ::testing::Values(SIGSEGV, SIGABRT, SIGBUS),
                         [](const auto& info) { return "sig" + std::to_string(info.param); });

TEST(SignalGuardShutdown, SigtermOnlySetsFlag) {
  UdpCanTransport rx("motors", 0, 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) child(rx.localPort(), SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 42);
  EXPECT_TRUE(exitFramesReceived(rx).empty());
}

TEST(SignalGuardShutdown, OnlyOneInstance) {
  UdpCanTransport t("can0", 0, 9);
  MotorBus bus(config(), {&t});
  ExitMotorModeOnSignal a(bus);
  EXPECT_THROW(ExitMotorModeOnSignal b(bus), std::logic_error);
}

}  // namespace
}  // namespace rpc::can
