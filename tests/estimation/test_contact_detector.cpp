// Contact hysteresis, the schedule override, the velocity filter and config
// validation (errors name file and key).
#include <gtest/gtest.h>

#include "rpc/estimation/contact_detector.hpp"
#include "rpc/estimation/contact_schedule.hpp"
#include "rpc/estimation/estimator_config.hpp"
#include "rpc/estimation/velocity_filter.hpp"
#include "rpc/planning/locomotion_plan.hpp"
#include "rpc/config/config.hpp"

namespace re = rpc::estimation;

TEST(ContactDetector, TwoThresholdHysteresis) {
  re::ContactDetector c(1, 60.0, 25.0);
  struct Step {
    double f;
    bool contact;
    bool touchdown;
  };
  const Step steps[] = {{0, false, false},    {40, false, false}, {59.9, false, false},
                        {61, true, true},     {40, true, false},  {26, true, false},
                        {24.9, false, false}, {50, false, false}, {60.1, true, true},
                        {60.1, true, false}};
  int k = 0;
  for (const Step& s : steps) {
    c.update(&s.f);
    EXPECT_EQ(c.contact(0), s.contact) << "step " << k << " f = " << s.f;
    EXPECT_EQ(c.touchdown(0), s.touchdown) << "step " << k;
    ++k;
  }
}

TEST(ContactDetector, ScheduleOverridesForcesAndClearResumes) {
  re::ContactDetector c(2, 60.0, 25.0);
  const double loaded[2] = {200.0, 200.0};
  c.update(loaded);
  EXPECT_EQ(c.num_contacts(), 2);
  const bool sched[2] = {false, true};
  c.set_schedule(sched);
  c.update(loaded);
  EXPECT_FALSE(c.contact(0));
  EXPECT_TRUE(c.contact(1));
  c.clear_schedule();
  c.update(loaded);
  EXPECT_TRUE(c.contact(0));
  EXPECT_TRUE(c.touchdown(0));
}

TEST(ContactDetector, RejectsBadThresholds) {
  EXPECT_THROW(re::ContactDetector(2, 20.0, 30.0), std::invalid_argument);
  EXPECT_THROW(re::ContactDetector(5, 60.0, 30.0), std::invalid_argument);
}

TEST(ContactSchedule, PlanPhasesGiveBipedContacts) {
  rpc::planning::LocomotionPlan plan;
  plan.accepted = true;
  plan.t_start = 1.0;
  plan.duration = 1.0;
  plan.phases.resize(2);
  plan.phases[0].t_start = 0.0;
  plan.phases[0].duration = 0.5;
  plan.phases[0].type = rpc::planning::PhaseType::DoubleSupport;
  plan.phases[1].t_start = 0.5;
  plan.phases[1].duration = 0.5;
  plan.phases[1].type = rpc::planning::PhaseType::LeftSwing;
  re::ContactSchedule sched(2);
  sched.set_plan(plan);
  re::ContactDetector c(2, 60.0, 25.0);
  const double none[2] = {0.0, 0.0};
  sched.apply(1200000, c);
  c.update(none);
  EXPECT_TRUE(c.contact(0) && c.contact(1));
  sched.apply(1700000, c);
  c.update(none);
  EXPECT_FALSE(c.contact(0));
  EXPECT_TRUE(c.contact(1));
  sched.apply(2500000, c);  // after the plan: forces decide
  c.update(none);
  EXPECT_FALSE(c.schedule_active());
  EXPECT_EQ(c.num_contacts(), 0);
}

TEST(VelocityFilter, LowPassAndMovingAverage) {
  re::SimpleConfig lp;
  lp.filter = re::VelocityFilterType::kLowPass;
  lp.cutoff_hz = 10.0;
  re::VelocityFilter f(lp);
  f.update(Eigen::Vector3d::Zero(), 0.001);
  const double a = 0.001 / (0.001 + 1.0 / (2 * M_PI * 10.0));
  EXPECT_NEAR(f.update(Eigen::Vector3d::Ones(), 0.001).x(), a, 1e-15);
  EXPECT_NEAR(f.update(Eigen::Vector3d::Ones(), 0.001).x(), a + a * (1 - a), 1e-15);
  re::SimpleConfig ma;
  ma.filter = re::VelocityFilterType::kMovingAverage;
  ma.window = 3;
  re::VelocityFilter m(ma);
  EXPECT_DOUBLE_EQ(m.update(Eigen::Vector3d::Constant(3.0), 0.001).x(), 3.0);
  EXPECT_DOUBLE_EQ(m.update(Eigen::Vector3d::Constant(6.0), 0.001).x(), 4.5);
  EXPECT_DOUBLE_EQ(m.update(Eigen::Vector3d::Constant(9.0), 0.001).x(), 6.0);
  EXPECT_DOUBLE_EQ(m.update(Eigen::Vector3d::Constant(12.0), 0.001).x(), 9.0);  // 3 dropped
}

namespace {

std::string error_of(const std::string& yaml) {
  try {
    re::parse_estimator_config(yaml, "est.yaml");
  } catch (const rpc::config::ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* kBase = "robot: humanoid\nmode: kf\n";

}  // namespace

TEST(EstimatorConfig, ShippedConfigsLoad) {
  for (const char* robot : {"humanoid", "quadruped"}) {
    const auto c = re::load_estimator_config(std::string(RPC_SOURCE_DIR) + "/config/estimator/" +
                                             robot + ".yaml");
    EXPECT_LT(c.contact.force_off, c.contact.force_on);
    EXPECT_EQ(c.mode, re::EstimatorMode::kKf);
  }
}

TEST(EstimatorConfig, ErrorsNameFileAndKey) {
  EXPECT_EQ(error_of(kBase), "");
  EXPECT_NE(error_of(std::string(kBase) + "contact: {force_on: 20, force_off: 30}\n")
                .find("est.yaml: contact.force_off"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "kf: {accel_sdt: 1}\n").find("accel_sdt"),
            std::string::npos);
  EXPECT_NE(error_of("robot: humanoid\nmode: fancy\n").find("est.yaml: mode"), std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "simple: {velocity_filter: kalman}\n")
                .find("simple.velocity_filter"),
            std::string::npos);
  EXPECT_NE(error_of("robot: no_such_robot\nmode: kf\n").find("est.yaml: robot: no robot file"), std::string::npos);
  EXPECT_NE(error_of("robot: arm\nmode: kf\n").find("est.yaml: robot: arm has a fixed base"), std::string::npos);
  EXPECT_NE(error_of("mode: kf\n").find("est.yaml: robot: missing"), std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "urdf: x.urdf\n").find("est.yaml: urdf: unknown key"), std::string::npos)
      << "robot facts live in the robot file";
}
