// Issue 5 end to end, through the real processes (sim_bridge -> ground truth
// -> controller, lockstep): the humanoid stands up and balances for 30 s with
// IHWBC and WBIC in MuJoCo and ODE, keeps its CoM within 1 cm of the command,
// survives 50 N lateral pushes of 0.2 s and tracks the commanded sway; the
// quadruped balances with WBIC in both engines; a stiffer CoM task sent over
// GAINS is echoed and visibly reduces the push response.
#include <gtest/gtest.h>

#include <algorithm>
#include <Eigen/Core>
#include <cmath>
#include <cstdio>

#include "../common/launch_log.hpp"

namespace {

const std::string kLaunchDir = std::string(RPC_SOURCE_DIR) + "/tests/controller/launch";

Eigen::Vector3d vec(const double* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// Largest |GT CoM - commanded CoM| over status samples with t in [t0, t1).
double max_com_error(const rpc::test::LaunchLog& r, double t0, double t1, int* samples) {
  // Ground truth indexed by seq for pairing with the controller's status.
  double worst = 0.0;
  *samples = 0;
  std::size_t k = 0;
  for (const auto& s : r.status) {
    const double t = rpc::test::seconds(s.utime);
    if (t < t0 || t >= t1) continue;
    while (k < r.truth.size() && r.truth[k].seq < s.seq) ++k;
    if (k >= r.truth.size() || r.truth[k].seq != s.seq) continue;
    worst = std::max(worst, (vec(r.truth[k].com_pos) - vec(s.com_des)).norm());
    ++*samples;
  }
  return worst;
}

std::string state_at(const rpc::test::LaunchLog& r, double t) {
  for (const auto& s : r.status) {
    if (rpc::test::seconds(s.utime) >= t) return s.locomotion_state;
  }
  return "";
}

void check_humanoid_balance(const std::string& launch, int salt, rpc::test::LaunchMode mode) {
  const auto r = rpc::test::run_launch(kLaunchDir, launch, salt, 400.0, mode);
  ASSERT_TRUE(r.exited_ok()) << launch << ": the robot fell or a process failed";
  ASSERT_GT(r.status.size(), 1000u);
  ASSERT_GT(r.truth.size(), 20000u);
  EXPECT_EQ(state_at(r, 5.0), "Balance");
  EXPECT_EQ(state_at(r, 25.0), "Swaying");
  // Steady state before the pushes, and again after them.
  int n = 0;
  const double steady = max_com_error(r, 3.0, 10.0, &n);
  EXPECT_LT(steady, 0.01) << launch;
  EXPECT_GT(n, 200);
  const double after1 = max_com_error(r, 13.0, 15.0, &n), after2 = max_com_error(r, 18.0, 20.0, &n);
  EXPECT_LT(after1, 0.01) << launch << ": no recovery after the first push";
  EXPECT_LT(after2, 0.01) << launch << ": no recovery after the second push";
  // The push moved the robot (so the test means something), within bounds.
  double dev = 0.0;
  for (const auto& g : r.truth) {
    const double t = rpc::test::seconds(g.utime);
    if (t >= 10.0 && t < 12.0) dev = std::max(dev, std::abs(g.com_pos[1]));
  }
  EXPECT_GT(dev, 0.002) << "a 10 N s push must move the CoM";
  // The controller's reaction forces (CONTROLLER_STATUS.contact_force_des, what the viewer draws)
  // carry the robot as the simulator's contacts do: standing still, their vertical sums agree.
  double des = 0.0, meas = 0.0;
  int nd = 0, nm = 0;
  for (const auto& s : r.status) {
    const double t = rpc::test::seconds(s.utime);
    if (t < 3.0 || t >= 10.0 || s.contact_force_des.size() != 2) continue;
    des += s.contact_force_des[0][2] + s.contact_force_des[1][2];
    ++nd;
  }
  for (const auto& m : r.sensors) {
    const double t = rpc::test::seconds(m.utime);
    if (t < 3.0 || t >= 10.0 || m.foot_wrench.size() != 2) continue;
    meas += m.foot_wrench[0][2] + m.foot_wrench[1][2];
    ++nm;
  }
  ASSERT_GT(nd, 100);
  ASSERT_GT(nm, 100);
  std::printf("[balance] %s: WBC vertical reaction force %.1f N, measured %.1f N (3-10 s means)\n", launch.c_str(),
              des / nd, meas / nm);
  EXPECT_NEAR(des / nd, meas / nm, 0.05 * meas / nm) << launch;
  // Sway: the CoM follows the commanded sinusoid (3 cm, 0.4 Hz).
  double err2 = 0.0, ymin = 1e9, ymax = -1e9;
  int m = 0;
  std::size_t k = 0;
  for (const auto& s : r.status) {
    const double t = rpc::test::seconds(s.utime);
    if (t < 22.0 || t >= 30.0) continue;
    while (k < r.truth.size() && r.truth[k].seq < s.seq) ++k;
    if (k >= r.truth.size() || r.truth[k].seq != s.seq) continue;
    const double y = r.truth[k].com_pos[1];
    err2 += std::pow(y - s.com_des[1], 2);
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
    ++m;
  }
  ASSERT_GT(m, 100);
  std::printf("[balance] %s: max CoM error %.1f mm (3-10 s), %.1f / %.1f mm after the pushes; push excursion %.1f mm;"
              " sway RMS error %.1f mm, amplitude %.1f mm\n",
              launch.c_str(), 1e3 * steady, 1e3 * after1, 1e3 * after2, 1e3 * dev, 1e3 * std::sqrt(err2 / m),
              1e3 * (ymax - ymin) / 2.0);
  EXPECT_LT(std::sqrt(err2 / m), 0.005) << launch << ": sway tracking RMS error";
  EXPECT_NEAR((ymax - ymin) / 2.0, 0.03, 0.006) << launch << ": sway amplitude";
}

class BalanceE2E : public ::testing::TestWithParam<rpc::test::LaunchMode> {};
class BalanceE2EInProcess : public ::testing::TestWithParam<rpc::test::LaunchMode> {};  // in process only (launch_mode.hpp)

}  // namespace

TEST_P(BalanceE2E, HumanoidMujocoIhwbc) { check_humanoid_balance("humanoid_mujoco_ihwbc_gt", 41, GetParam()); }
TEST_P(BalanceE2E, HumanoidMujocoWbic) { check_humanoid_balance("humanoid_mujoco_wbic_gt", 42, GetParam()); }
// ODE needs the sim's joint armature (0.01 kg m^2, as MuJoCo's dof_armature): without it the
// wrist joints' explicit 1 kHz PD (kd 1 on ~1e-4 kg m^2) chattered at the effort limit and the
// humanoid sagged 2.5 cm over 30 s with IHWBC. See OdeBackend.ArmatureAndDampingMatchMujocosEulerStep.
TEST_P(BalanceE2EInProcess, HumanoidOdeIhwbc) { check_humanoid_balance("humanoid_ode_ihwbc_gt", 43, GetParam()); }
TEST_P(BalanceE2EInProcess, HumanoidOdeWbic) { check_humanoid_balance("humanoid_ode_wbic_gt", 44, GetParam()); }

TEST_P(BalanceE2EInProcess, QuadrupedWbicBothEngines) {
  int salt = 45;
  for (const char* launch : {"quadruped_mujoco_wbic_gt", "quadruped_ode_wbic_gt"}) {
    const auto r = rpc::test::run_launch(kLaunchDir, launch, salt++, 300.0, GetParam());
    ASSERT_TRUE(r.exited_ok()) << launch << ": the quadruped fell or a process failed";
    EXPECT_EQ(state_at(r, 3.0), "Balance") << launch;
    int n = 0;
    EXPECT_LT(max_com_error(r, 2.0, 5.0, &n), 0.01) << launch;
    EXPECT_GT(n, 50);
    EXPECT_LT(max_com_error(r, 7.0, 10.0, &n), 0.01) << launch << ": no recovery after the push";
  }
}

TEST_P(BalanceE2EInProcess, GainChangeIsEchoedAndStiffensTheCoM) {
  const auto r = rpc::test::run_launch(kLaunchDir, "humanoid_mujoco_gains", 47, 300.0, GetParam());
  ASSERT_TRUE(r.exited_ok());
  bool echoed_kp = false, echoed_kd = false;
  for (const auto& s : r.status) {
    if (s.last_gains_request_id == 1001 && s.last_gains_ok &&
        s.last_gains_reply.find("com.kp = 400 400 400") != std::string::npos) {
      echoed_kp = true;
    }
    if (s.last_gains_request_id == 1002 && s.last_gains_ok) echoed_kd = true;
  }
  EXPECT_TRUE(echoed_kp) << "CONTROLLER_STATUS must acknowledge the GAINS request";
  EXPECT_TRUE(echoed_kd);
  auto peak = [&](double t0, double t1) {
    double p = 0.0;
    for (const auto& g : r.truth) {
      const double t = rpc::test::seconds(g.utime);
      if (t >= t0 && t < t1) p = std::max(p, std::abs(g.com_pos[1]));
    }
    return p;
  };
  const double soft = peak(3.0, 5.0), stiff = peak(9.0, 11.0);
  EXPECT_GT(soft, 0.002);
  EXPECT_LT(stiff, 0.8 * soft) << "4x kp must visibly reduce the CoM excursion (soft " << soft << ", stiff " << stiff
                               << ")";
}

// Issue 6: the same balance criteria with the controller on the KF estimator
// (sim_bridge -> estimator -> controller), not on ground truth.
TEST_P(BalanceE2E, HumanoidMujocoIhwbcOnKfEstimator) { check_humanoid_balance("humanoid_mujoco_ihwbc_kf", 49, GetParam()); }

INSTANTIATE_TEST_SUITE_P(Modes, BalanceE2E, rpc::test::kBothModes, rpc::test::mode_name);
INSTANTIATE_TEST_SUITE_P(Modes, BalanceE2EInProcess, rpc::test::kInProcessOnly, rpc::test::mode_name);
