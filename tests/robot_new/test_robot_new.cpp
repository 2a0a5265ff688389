// `rpc robot new` (issue 18): a quadruped URDF written for this test (urdf/dog_test.urdf: other
// link names, dimensions and masses than config/robots/quadruped, knees bending the other way)
// is onboarded into a temporary config root by the real tool, and the generated MuJoCo launch
// runs under the real supervisor in lockstep with a scenario that only watches: the robot must
// stand up and balance on its four feet from the generated files alone. Then the error paths.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../runtime/test_helpers.hpp"
#include "robot_new.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/robot/robot_description.hpp"

namespace {

const std::string kUrdf = std::string(RPC_SOURCE_DIR) + "/tests/robot_new/urdf/dog_test.urdf";

struct Result {
  int status = -1;
  std::string out, err;
  int code() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0;
}

/// Runs argv in `cwd` (stdout/stderr captured), waits up to timeout_s.
Result run(const std::vector<std::string>& args, const std::string& cwd, double timeout_s) {
  static int counter = 0;
  const std::string base = testing::TempDir() + "/robot_new_cmd_" + std::to_string(::getpid()) + "_" + std::to_string(++counter);
  const std::string out = base + ".out", err = base + ".err";
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  Result r;
  r.status = rpc::test::wait_for(pid, timeout_s);
  if (r.status == -1) rpc::test::kill_and_reap(pid);
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

std::string fresh_root(const std::string& tag) {
  const std::string root = testing::TempDir() + "/robot_new_" + tag + "_" + std::to_string(::getpid());
  (void)std::system(("rm -rf '" + root + "'").c_str());
  ::mkdir(root.c_str(), 0755);
  return root;
}

Result robot_new(const std::vector<std::string>& extra) {
  std::vector<std::string> argv{rpc::test::bin("rpc_robot_new")};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run(argv, "", 60.0);
}

/// The generated launch with the bridge in lockstep (the sim config's own mode) and a watching
/// scenario appended; everything else as generated.
std::string lockstep_launch(const std::string& root, const std::string& name, const std::string& script) {
  YAML::Node launch = YAML::LoadFile(root + "/config/launch/" + name + ".yaml");
  YAML::Node procs(YAML::NodeType::Sequence);
  for (const auto& p : launch["processes"]) {
    YAML::Node q = YAML::Clone(p);
    YAML::Node args(YAML::NodeType::Sequence);
    const auto& a = p["args"];
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i].as<std::string>() == "--mode" && i + 1 < a.size()) {
        ++i;  // realtime -> the sim config's lockstep
        continue;
      }
      args.push_back(a[i].as<std::string>());
    }
    q["args"] = args;
    procs.push_back(q);
  }
  YAML::Node scenario;
  scenario["name"] = "scenario";
  scenario["exec"] = "rpc_scenario";
  scenario["args"].push_back("--script");
  scenario["args"].push_back(script);
  scenario["role"] = "scenario";
  procs.push_back(scenario);
  launch["processes"] = procs;
  const std::string dir = root + "/test_launch";
  ::mkdir(dir.c_str(), 0755);
  std::ofstream(dir + "/" + name + "_lockstep.yaml") << YAML::Dump(launch) << "\n";
  return dir;
}

std::vector<rpc::ground_truth_t> run_launch(const std::string& root, const std::string& launch_dir,
                                            const std::string& launch, int salt, Result& sup,
                                            std::vector<rpc::sensors_t>* sensors = nullptr) {
  const std::string log = testing::TempDir() + "/robot_new_" + launch + "_" + std::to_string(::getpid()) + ".lcm";
  ::setenv("RPC_NO_REALTIME", "1", 1);
  sup = run({rpc::test::bin("rpc_supervisor"), "up", launch, "--launch-dir", launch_dir, "--lcm",
             rpc::test::unique_udpm_url(salt), "--log", log},
            root, 120.0);
  std::vector<rpc::ground_truth_t> truth;
  lcm::LogFile file(log, "r");
  if (!file.good()) return truth;
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    if (ev->channel == "SENSORS" && sensors != nullptr) {
      rpc::sensors_t m;
      if (m.decode(ev->data, 0, ev->datalen) == ev->datalen) sensors->push_back(m);
      continue;
    }
    if (ev->channel != "GROUND_TRUTH") continue;
    rpc::ground_truth_t g;
    if (g.decode(ev->data, 0, ev->datalen) == ev->datalen) truth.push_back(g);
  }
  std::remove(log.c_str());
  return truth;
}

double t_of(const rpc::ground_truth_t& g) { return static_cast<double>(g.utime) * 1e-6; }

}  // namespace

TEST(RobotNew, TemplatePlaceholdersAndBlocks) {
  using rpc::tools::render_template;
  EXPECT_EQ(render_template("a: {{x}} {{y}}\n", {{"x", "1"}, {"y", "b"}}, "t"), "a: 1 b\n");
  EXPECT_EQ(render_template("feet:\n  {{feet}}\nz: 1\n", {{"feet", "- a\n- b\n"}}, "t"), "feet:\n  - a\n  - b\nz: 1\n");
  EXPECT_EQ(render_template("x:\n  {{empty}}\ny: 2\n", {{"empty", ""}}, "t"), "x:\ny: 2\n");
  try {
    render_template("a: 1\nb: {{nope}}\n", {}, "tpl.yaml");
    FAIL();
  } catch (const rpc::tools::RobotNewError& e) {
    EXPECT_NE(std::string(e.what()).find("tpl.yaml: line 2: unknown placeholder {{nope}}"), std::string::npos) << e.what();
  }
}

TEST(RobotNew, QuadrupedStandsAndBalancesFromTheGeneratedFiles) {
  const std::string root = fresh_root("dog");
  const Result gen = robot_new({"dog", "--urdf", kUrdf, "--kind", "quadruped", "--config-root", root});
  ASSERT_EQ(gen.code(), 0) << gen.out << gen.err;
  std::printf("%s", gen.out.c_str());
  for (const char* f : {"config/robots/dog/robot.yaml", "config/robots/dog/dog.urdf", "config/sim/dog_mujoco.yaml",
                        "config/sim/dog_ode.yaml", "config/estimator/dog.yaml", "config/controller/dog.yaml",
                        "config/launch/dog_mujoco.yaml", "config/launch/dog_ode.yaml"}) {
    EXPECT_TRUE(exists(root + "/" + f)) << f;
  }
  EXPECT_FALSE(exists(root + "/config/planner/dog.yaml")) << "a quadruped balances without a planner";

  // What was derived: feet in order (the lidar leaf on the chassis is no foot), their radius,
  // a crouch with the knees bent the way their limits allow, IMU = base link.
  const auto robot = rpc::robot::load_robot(root + "/config/robots/dog/robot.yaml");
  ASSERT_EQ(robot.feet.size(), 4u);
  const char* order[] = {"lf_toe", "rf_toe", "lh_toe", "rh_toe"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(robot.feet[static_cast<std::size_t>(i)].frame, order[i]);
    EXPECT_EQ(robot.feet[static_cast<std::size_t>(i)].type, rpc::robot::FootType::kPoint);
    EXPECT_DOUBLE_EQ(robot.feet[static_cast<std::size_t>(i)].ground_height, 0.022);
  }
  EXPECT_EQ(robot.imu_frame, "chassis");
  EXPECT_EQ(robot.torso_frame, "chassis");
  const double kfe = robot.nominal_q[robot.model->joint_index("lf_kfe")];
  const double hfe = robot.nominal_q[robot.model->joint_index("lf_hfe")];
  EXPECT_LT(kfe, -0.5) << "knee limits [-2.7, 0]: the knee bends negative";
  EXPECT_GT(hfe, 0.2);
  EXPECT_NEAR(robot.nominal_q[robot.model->joint_index("rh_kfe")], kfe, 1e-9);
  // Crouched to 0.72 of the 0.44 m leg: the toe centre 0.317 m under the hip, base 0.339 m high.
  rpc::tools::RobotNewOptions opt;
  opt.name = "dog";
  opt.urdf = kUrdf;
  opt.kind = "quadruped";
  const auto derived = rpc::tools::derive_robot(opt);
  EXPECT_NEAR(derived.base_height, 0.72 * 0.44 + 0.022, 2e-3);
  EXPECT_NEAR(derived.mass, 11.84, 1e-9);

  // Run the generated launch (lockstep) with a scenario that only watches for 5 s of robot time.
  const double duration = 5.0;
  const std::string script = root + "/watch.yaml";
  std::ofstream(script) << "duration: " << duration << "\nwall_timeout: 60\nmin_base_height: "
                        << 0.6 * derived.base_height << "\nmax_other_contacts: 0\nevents: []\n";
  const std::string dir = lockstep_launch(root, "dog_mujoco", script);
  Result sup;
  const auto truth = run_launch(root, dir, "dog_mujoco_lockstep", 61, sup);
  ASSERT_EQ(sup.code(), 0) << "the generated quadruped fell or a process failed:\n" << sup.out << sup.err;
  ASSERT_FALSE(truth.empty());
  EXPECT_GE(t_of(truth.back()), duration - 0.01);

  // Stands: from 2 s (StandUp ends at 1 s) the base height is steady and where the generator put
  // it, less the MuJoCo contact penetration; only the feet touch the ground, all four of them.
  // The xy drift is measured from 2 s: StandUp moves the CoM over the feet's centre first.
  double zmin = 1e9, zmax = -1e9, zsum = 0.0, tilt = 0.0, drift = 0.0, x2 = 0.0, y2 = 0.0;
  int n = 0, other = 0, feet_down = 4;
  for (const auto& g : truth) {
    other = std::max<int>(other, g.num_other_contacts);
    const double t = t_of(g);
    if (t < 2.0) continue;
    if (n == 0) {
      x2 = g.base_pos[0];
      y2 = g.base_pos[1];
    }
    zmin = std::min(zmin, g.base_pos[2]);
    zmax = std::max(zmax, g.base_pos[2]);
    zsum += g.base_pos[2];
    ++n;
    int down = 0;
    for (int i = 0; i < g.num_feet; ++i) down += g.foot_contact[i] ? 1 : 0;
    feet_down = std::min(feet_down, down);
    const Eigen::Quaterniond q(g.base_quat[0], g.base_quat[1], g.base_quat[2], g.base_quat[3]);
    tilt = std::max(tilt, std::acos(std::clamp((q * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0)));
    drift = std::max(drift, std::hypot(g.base_pos[0] - x2, g.base_pos[1] - y2));
  }
  ASSERT_GT(n, 2500);
  const double zmean = zsum / n;
  std::printf("base height over [2, %.0f] s: mean %.5f m (generated %.5f), min %.5f, max %.5f; tilt %.5f rad, drift %.5f m\n",
              duration, zmean, derived.base_height, zmin, zmax, tilt, drift);
  EXPECT_EQ(other, 0) << "only the feet may touch the ground";
  EXPECT_EQ(feet_down, 4);
  // Steady: nothing pushes it, so over 3 s the base moves by much less than the 2 mm allowed
  // (measured: below 0.1 mm). Where: the generated height less the soft contacts' penetration
  // (MuJoCo's default solref 0.02 s, ~29 N per foot) and the leg lean after StandUp moved the CoM
  // 2.5 cm over the feet's centre; measured 5.4 mm below the generated 0.339 m, 1 cm allowed.
  EXPECT_LT(zmax - zmin, 0.002) << "standing still: the base height must be steady";
  EXPECT_NEAR(zmean, derived.base_height, 0.01);
  EXPECT_LT(tilt, 0.02);
  EXPECT_LT(drift, 0.002);
  (void)std::system(("rm -rf '" + root + "'").c_str());
}

// An arm written for this test (4 DoF, the elbow's limits exclude zero): the generated MuJoCo
// launch holds the nominal posture (zero moved inside the limits) on the controller alone.
TEST(RobotNew, ArmHoldsItsPostureFromTheGeneratedFiles) {
  const std::string root = fresh_root("arm");
  const std::string urdf = std::string(RPC_SOURCE_DIR) + "/tests/robot_new/urdf/arm4_test.urdf";
  const Result gen = robot_new({"arm4", "--urdf", urdf, "--kind", "arm", "--config-root", root});
  ASSERT_EQ(gen.code(), 0) << gen.out << gen.err;
  EXPECT_FALSE(exists(root + "/config/estimator/arm4.yaml")) << "a fixed-base arm runs on joint sensors";
  const auto robot = rpc::robot::load_robot(root + "/config/robots/arm4/robot.yaml");
  EXPECT_FALSE(robot.floating_base);
  const int elbow = robot.model->joint_index("elbow");
  EXPECT_NEAR(robot.nominal_q[elbow], 0.1 + 0.05 * 2.5, 1e-9) << "zero, moved 5 % of the range inside [0.1, 2.6]";
  EXPECT_NE(slurp(root + "/config/controller/arm4.yaml").find("frame: tool"), std::string::npos) << "end effector = tool";

  const std::string script = root + "/watch.yaml";
  std::ofstream(script) << "duration: 3\nwall_timeout: 60\nmin_base_height: 0\nevents: []\n";
  const std::string dir = lockstep_launch(root, "arm4_mujoco", script);
  Result sup;
  std::vector<rpc::sensors_t> sensors;
  run_launch(root, dir, "arm4_mujoco_lockstep", 62, sup, &sensors);
  ASSERT_EQ(sup.code(), 0) << sup.out << sup.err;
  ASSERT_FALSE(sensors.empty());
  double worst = 0.0, worst_qd = 0.0;
  int n = 0;
  for (const auto& m : sensors) {
    if (static_cast<double>(m.utime) * 1e-6 < 1.0) continue;
    ++n;
    for (int j = 0; j < m.num_joints; ++j) {
      worst = std::max(worst, std::abs(m.q[static_cast<std::size_t>(j)] - robot.nominal_q[j]));
      worst_qd = std::max(worst_qd, std::abs(m.qd[static_cast<std::size_t>(j)]));
    }
  }
  std::printf("arm over [1, 3] s: worst joint error %.5f rad, worst rate %.5f rad/s\n", worst, worst_qd);
  EXPECT_GT(n, 1500);
  EXPECT_LT(worst, 0.01) << "holds the nominal posture";
  EXPECT_LT(worst_qd, 0.01);
  (void)std::system(("rm -rf '" + root + "'").c_str());
}

TEST(RobotNew, ErrorsNameTheOptionOrFile) {
  const std::string root = fresh_root("errors");
  // Unknown kind: a usage error naming --kind.
  Result r = robot_new({"dog", "--urdf", kUrdf, "--kind", "biped", "--config-root", root});
  EXPECT_EQ(r.code(), 2);
  EXPECT_NE(r.err.find("--kind: expected humanoid, quadruped or arm, got 'biped'"), std::string::npos) << r.err;
  // Missing URDF: named.
  r = robot_new({"dog", "--urdf", root + "/nope.urdf", "--kind", "quadruped", "--config-root", root});
  EXPECT_EQ(r.code(), 1);
  EXPECT_NE(r.err.find("--urdf: cannot open URDF file '" + root + "/nope.urdf'"), std::string::npos) << r.err;
  // Wrong --feet: the count, then a link that does not exist.
  r = robot_new({"dog", "--urdf", kUrdf, "--kind", "quadruped", "--config-root", root, "--feet", "lf_toe,rf_toe"});
  EXPECT_EQ(r.code(), 1);
  EXPECT_NE(r.err.find("--feet: a quadruped has 4 feet, got 2"), std::string::npos) << r.err;
  r = robot_new({"dog", "--urdf", kUrdf, "--kind", "quadruped", "--config-root", root, "--feet", "lf_toe,rf_toe,lh_toe,paw"});
  EXPECT_NE(r.err.find("--feet: no link 'paw'"), std::string::npos) << r.err;
  // A humanoid from a quadruped URDF: four leaves equally low -> ambiguous feet, asks for --feet.
  r = robot_new({"dog", "--urdf", kUrdf, "--kind", "humanoid", "--config-root", root});
  EXPECT_EQ(r.code(), 1);
  EXPECT_NE(r.err.find("the feet are ambiguous; give the feet in order with --feet a,b (left, right)"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(root + "/config")) << "nothing is written on an error";

  // Existing files: refused without --force, naming them, nothing changed; --force rewrites.
  r = robot_new({"dog", "--urdf", kUrdf, "--kind", "quadruped", "--config-root", root});
  ASSERT_EQ(r.code(), 0) << r.err;
  const std::string ctrl = root + "/config/controller/dog.yaml";
  std::ofstream(ctrl, std::ios::app) << "# edited by hand\n";
  const std::string edited = slurp(ctrl);
  r = robot_new({"dog", "--urdf", kUrdf, "--kind", "quadruped", "--config-root", root});
  EXPECT_EQ(r.code(), 1);
  EXPECT_NE(r.err.find("refusing to overwrite " + root + "/config/robots/dog/robot.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(ctrl), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pass --force"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(ctrl), edited);
  r = robot_new({"dog", "--urdf", kUrdf, "--kind", "quadruped", "--config-root", root, "--force"});
  EXPECT_EQ(r.code(), 0) << r.err;
  EXPECT_EQ(slurp(ctrl).find("# edited by hand"), std::string::npos);
  (void)std::system(("rm -rf '" + root + "'").c_str());
}
