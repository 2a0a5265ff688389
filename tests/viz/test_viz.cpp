// The viewer (issue 16) in a real browser: Debian's Chromium, headless, driven by playwright-core
// (web/tools/viz_check.mjs), against a running humanoid launch (lockstep paced at real time) and
// rpc_viz. The page is opened in its test mode (robot flat red on black, fixed camera):
//   - live: the red silhouette's centroid is where the estimated base projects on the screen;
//     `walk-forward` sent from the page (the console's command language through rpc_viz) is
//     accepted by the controller, the robot walks, and the silhouette moved with the projected
//     base; a plot series of STATE.com_pos[2] fills live with the CoM height;
//   - replay: rpc_viz --log of the recorded run, scrubbed to the middle of the walk: the page
//     shows the state of the log at that time and the silhouette is there.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <string>

#include "../runtime/test_helpers.hpp"
#include "rpc/schema/json.hpp"
#include "rpc/state_t.hpp"

namespace {

using rpc::test::run_capture;

const std::string kRoot = RPC_SOURCE_DIR;
using rpc::schema::Json;

Json check(const std::string& args) {
  int code = -1;
  const std::string out = run_capture("cd " + kRoot + "/web && timeout 180 node tools/viz_check.mjs " + args, &code);
  EXPECT_EQ(code, 0) << out;
  const auto at = out.rfind("{\"ok\"");  // the script's one JSON line
  if (at == std::string::npos) return Json::object();
  return Json::parse(out.substr(at, out.find('\n', at) - at));
}

double dist(const Json& a, const Json& b) { return std::hypot(a[0].get<double>() - b[0].get<double>(), a[1].get<double>() - b[1].get<double>()); }

TEST(Viz, SilhouetteFollowsTheRobotLiveAndInReplay) {
  ASSERT_EQ(::access("/usr/bin/chromium", X_OK), 0) << "Debian's chromium (scripts/packages.txt)";
  ASSERT_EQ(::access((kRoot + "/web/node_modules/playwright-core").c_str(), F_OK), 0) << "npm ci --prefix web";
  const std::string url = rpc::test::unique_udpm_url(931);
  const int port = 18000 + ::getpid() % 1000;
  const std::string log = testing::TempDir() + "/test_viz_" + std::to_string(::getpid()) + ".lcm";
  const pid_t sup = rpc::test::spawn({rpc::test::bin("rpc_supervisor"), "up", "humanoid_viz", "--launch-dir",
                                      kRoot + "/tests/viz/launch", "--lcm", url, "--log", log});
  const pid_t viz = rpc::test::spawn({rpc::test::bin("rpc_viz"), "--port", std::to_string(port), "--lcm", url});
  const Json live = check("http://127.0.0.1:" + std::to_string(port) + "/ live");
  rpc::test::kill_and_reap(viz);
  ::kill(sup, SIGINT);
  rpc::test::wait_for(sup, 30.0);
  ASSERT_TRUE(live.contains("before") && live.contains("after")) << live.dump();
  const Json& b = live["before"];
  const Json& a = live["after"];
  std::printf("[viz] live: silhouette %d px at (%.0f, %.0f), base projects to (%.0f, %.0f); after walk-forward %d px at "
              "(%.0f, %.0f), base (%.0f, %.0f), base x %.3f -> %.3f m; %d frames; reply %s; status %s\n",
              b["pixels"].get<int>(), b["cx"].get<double>(), b["cy"].get<double>(), b["base_px"][0].get<double>(),
              b["base_px"][1].get<double>(), a["pixels"].get<int>(), a["cx"].get<double>(), a["cy"].get<double>(),
              a["base_px"][0].get<double>(), a["base_px"][1].get<double>(), b["base"][0].get<double>(),
              a["base"][0].get<double>(), live["frames"].get<int>(), live["reply"].dump().c_str(),
              live["status"].dump().c_str());
  EXPECT_TRUE(live["errors"].empty()) << live["errors"].dump();
  EXPECT_GT(b["pixels"].get<int>(), 2000) << "no robot on the screen";
  const Json cb = {b["cx"], b["cy"]}, ca = {a["cx"], a["cy"]};
  // The centroid of the silhouette sits near the pelvis (arms and legs around it): 60 px at this
  // camera distance is ~0.15 m.
  EXPECT_LT(dist(cb, b["base_px"]), 60.0);
  EXPECT_LT(dist(ca, a["base_px"]), 60.0);
  EXPECT_EQ(live["reply"]["type"], "sent");
  EXPECT_NE(live["status"]["ack"].get<std::string>().find("ACCEPTED"), std::string::npos);
  EXPECT_GT(a["base"][0].get<double>() - b["base"][0].get<double>(), 0.3) << "walk-forward from the page walked";
  const double moved_px = dist(ca, cb), base_moved_px = dist(a["base_px"], b["base_px"]);
  EXPECT_GT(moved_px, 30.0) << "the silhouette moved";
  EXPECT_NEAR(moved_px, base_moved_px, 40.0) << "as far as the robot on the screen";
  const Json& plot = live["plot"];
  ASSERT_GT(plot.size(), 10u) << "the plot series filled live";
  for (const auto& row : plot) {
    EXPECT_GT(row[1].get<double>(), 0.55);
    EXPECT_LT(row[1].get<double>(), 0.80);
  }

  // Replay of the recorded run, scrubbed to the middle of the walk (log time).
  double t_walk = -1.0, x_at = 0.0;
  {
    lcm::LogFile f(log, "r");
    ASSERT_TRUE(f.good());
    int64_t t0 = -1;
    double x_first = 0.0;
    while (const lcm::LogEvent* ev = f.readNextEvent()) {
      if (t0 < 0) t0 = ev->timestamp;
      if (ev->channel != "STATE") continue;
      rpc::state_t s;
      if (s.decode(ev->data, 0, ev->datalen) != static_cast<int>(ev->datalen)) continue;
      if (x_first == 0.0) x_first = s.base_pos[0];
      if (t_walk < 0 && s.base_pos[0] > x_first + 0.15) {
        t_walk = static_cast<double>(ev->timestamp - t0) * 1e-6;
        x_at = s.base_pos[0];
      }
    }
  }
  ASSERT_GT(t_walk, 0.0) << "the log holds the walk";
  const pid_t rv = rpc::test::spawn({rpc::test::bin("rpc_viz"), "--port", std::to_string(port + 1), "--log", log});
  char targ[64];
  std::snprintf(targ, sizeof(targ), " replay %.3f", t_walk);
  const Json rep = check("http://127.0.0.1:" + std::to_string(port + 1) + "/" + targ);
  rpc::test::kill_and_reap(rv);
  ASSERT_TRUE(rep.contains("at")) << rep.dump();
  const Json& r = rep["at"];
  std::printf("[viz] replay at %.3f s: silhouette %d px at (%.0f, %.0f), base projects to (%.0f, %.0f); base x %.3f (log %.3f)\n",
              t_walk, r["pixels"].get<int>(), r["cx"].get<double>(), r["cy"].get<double>(), r["base_px"][0].get<double>(),
              r["base_px"][1].get<double>(), r["base"][0].get<double>(), x_at);
  EXPECT_GT(r["pixels"].get<int>(), 2000);
  EXPECT_LT(dist(Json{r["cx"], r["cy"]}, r["base_px"]), 60.0);
  EXPECT_NEAR(r["base"][0].get<double>(), x_at, 0.02) << "the page shows the log's state at the scrubbed time";
  std::remove(log.c_str());
}

}  // namespace

// The hand handle: a real mouse drag on the handle in the page (the arm's end effector) sends
// TELEOP through rpc_viz; the controller takes the target (CONTROLLER_STATUS hand_target_pos is
// where the handle was left) and the simulated hand gets there within 1 cm. (The arm's state is
// the simulator's joint angles, so the controller's hand position is the simulated hand's, by
// the URDF both use.)
TEST(Viz, DraggingTheHandHandleMovesTheHand) {
  ASSERT_EQ(::access("/usr/bin/chromium", X_OK), 0) << "Debian's chromium (scripts/packages.txt)";
  const std::string url = rpc::test::unique_udpm_url(933);
  const int port = 18500 + ::getpid() % 400;
  const pid_t sup = rpc::test::spawn({rpc::test::bin("rpc_supervisor"), "up", "arm_viz", "--launch-dir",
                                      kRoot + "/tests/viz/launch", "--lcm", url});
  const pid_t viz = rpc::test::spawn({rpc::test::bin("rpc_viz"), "--port", std::to_string(port), "--lcm", url});
  const Json r = check("http://127.0.0.1:" + std::to_string(port) + "/ drag");
  rpc::test::kill_and_reap(viz);
  ::kill(sup, SIGINT);
  rpc::test::wait_for(sup, 30.0);
  ASSERT_TRUE(r.contains("before") && r.contains("after") && r.contains("target")) << r.dump();
  auto v3 = [](const Json& a) { return std::array<double, 3>{a[0].get<double>(), a[1].get<double>(), a[2].get<double>()}; };
  auto d3 = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  };
  const auto t0 = v3(r["before"]["target"]), t1 = v3(r["target"]);
  const auto hand = v3(r["after"]["pos"]), status_target = v3(r["after"]["target"]);
  std::printf("[viz] drag: %s handle (%.3f %.3f %.3f) -> (%.3f %.3f %.3f), %.1f cm, %d TELEOP sent; controller target "
              "(%.3f %.3f %.3f); hand 3 s later (%.3f %.3f %.3f): %.1f mm from the handle; reply %s\n",
              r["after"]["frame"].get<std::string>().c_str(), t0[0], t0[1], t0[2], t1[0], t1[1], t1[2], 100 * d3(t0, t1),
              r["teleops"].get<int>(), status_target[0], status_target[1], status_target[2], hand[0], hand[1], hand[2],
              1e3 * d3(hand, t1), r["reply"].dump().c_str());
  EXPECT_TRUE(r["errors"].empty()) << r["errors"].dump();
  EXPECT_FALSE(r["dragging_after"].get<bool>());
  EXPECT_GT(d3(t0, t1), 0.05) << "the drag moved the handle (so the test means something)";
  EXPECT_GE(r["teleops"].get<int>(), 2) << "streamed while dragging, and the release";
  EXPECT_EQ(r["reply"]["type"], "sent");
  EXPECT_LT(d3(status_target, t1), 1e-3) << "the controller's target is where the handle was left";
  EXPECT_LT(d3(hand, t1), 0.01) << "the simulated hand is within 1 cm of the handle";
}
