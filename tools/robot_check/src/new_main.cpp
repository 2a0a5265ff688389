// rpc_robot_new NAME --urdf PATH --kind humanoid|quadruped|arm [options]: see robot_new.hpp.
// Exit status 0 when the files are written and load back, 1 on an error (named, nothing
// overwritten without --force), 2 on a usage error.
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "robot_new.hpp"

namespace {

const char* kUsage =
    "usage: rpc robot new NAME --urdf PATH --kind humanoid|quadruped|arm [--force]\n"
    "                     [--config-root DIR] [--feet a,b[,c,d]] [--crouch R] [--ee FRAME]\n"
    "                     [--reference-urdf] [--templates DIR]\n"
    "  writes config/robots/NAME/robot.yaml (+ a copy of the URDF), config/sim/NAME_{mujoco,ode}.yaml,\n"
    "  config/estimator/NAME.yaml, config/controller/NAME.yaml, config/planner/NAME.yaml (humanoid)\n"
    "  and config/launch/NAME_{mujoco,ode}.yaml under DIR (default: the repository), derived from\n"
    "  the URDF: feet, nominal posture, heights, mass-scaled gains. Existing files are kept\n"
    "  unless --force. --feet: the foot links in order (front-left, front-right, hind-left,\n"
    "  hind-right; humanoid: left, right); --crouch: leg height over its straight height\n"
    "  (quadruped 0.72, humanoid 0.93; 1 = straight); --ee: the arm's end-effector link;\n"
    "  --reference-urdf: name the URDF where it is instead of copying it (automatic with meshes).\n";

}  // namespace

int main(int argc, char** argv) {
  rpc::tools::RobotNewOptions opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "rpc robot new: " << a << " needs a value\n" << kUsage;
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--urdf") {
      opt.urdf = value();
    } else if (a == "--kind") {
      opt.kind = value();
    } else if (a == "--config-root" || a == "--out-dir") {
      opt.config_root = value();
    } else if (a == "--templates") {
      opt.template_dir = value();
    } else if (a == "--feet") {
      std::stringstream ss(value());
      std::string f;
      while (std::getline(ss, f, ',')) {
        if (!f.empty()) opt.feet.push_back(f);
      }
    } else if (a == "--ee") {
      opt.ee = value();
    } else if (a == "--crouch") {
      const std::string s = value();
      char* end = nullptr;
      opt.crouch = std::strtod(s.c_str(), &end);
      if (end == s.c_str() || *end != '\0') {
        std::cerr << "rpc robot new: --crouch: expected a number, got '" << s << "'\n";
        return 2;
      }
    } else if (a == "--force") {
      opt.force = true;
    } else if (a == "--reference-urdf") {
      opt.reference_urdf = true;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "rpc robot new: unknown option " << a << "\n" << kUsage;
      return 2;
    } else if (opt.name.empty()) {
      opt.name = a;
    } else {
      std::cerr << "rpc robot new: one NAME only (got '" << opt.name << "' and '" << a << "')\n" << kUsage;
      return 2;
    }
  }
  if (opt.name.empty() || opt.urdf.empty() || opt.kind.empty()) {
    std::cerr << "rpc robot new: NAME, --urdf and --kind are required\n" << kUsage;
    return 2;
  }
  try {
    rpc::tools::parse_kind(opt.kind);
  } catch (const std::exception& e) {
    std::cerr << "rpc robot new: " << e.what() << "\n";
    return 2;
  }
  try {
    rpc::tools::generate_robot(opt, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "rpc robot new: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
