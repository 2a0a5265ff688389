// rpc_robot_check URDF [--fixed|--floating]: see robot_report.hpp. Exit status 0
// when the robot loads and simulates in rpc::model, MuJoCo and ODE, 1 on errors,
// 2 on a usage error.
#include <iostream>
#include <string>

#include "robot_report.hpp"

int main(int argc, char** argv) {
  rpc::tools::RobotCheckOptions opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--fixed") {
      opt.floating_base = false;
    } else if (a == "--floating") {
      opt.floating_base = true;
    } else if (a == "-h" || a == "--help" || (!a.empty() && a[0] == '-') || !opt.urdf_path.empty()) {
      std::cerr << "usage: rpc robot check URDF [--fixed|--floating]\n"
                   "  loads the URDF through rpc::model, MuJoCo and ODE and prints bodies, joints,\n"
                   "  frames, mass, couplings and every problem with its fix (exit 1 on errors)\n";
      return a == "-h" || a == "--help" ? 0 : 2;
    } else {
      opt.urdf_path = a;
    }
  }
  if (opt.urdf_path.empty()) {
    std::cerr << "usage: rpc robot check URDF [--fixed|--floating]\n";
    return 2;
  }
  return rpc::tools::check_robot(opt, std::cout) > 0 ? 1 : 0;
}
