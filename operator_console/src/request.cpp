#include "rpc/operator_console/request.hpp"

#include <sstream>

namespace rpc::operator_console {

std::string Request::describe() const {
  if (channel == Channel::kTeleop) {
    std::ostringstream s;
    s << "hand " << frame << ' ' << reference << ' ' << pos[0] << ' ' << pos[1] << ' ' << pos[2];
    if (has_rpy) s << ' ' << rpy[0] << ' ' << rpy[1] << ' ' << rpy[2];
    if (duration_s >= 0.0) s << ' ' << duration_s;
    return s.str();
  }
  if (channel == Channel::kOperator && !values.empty() && (command == "mpc-velocity" || command == "walk-velocity")) {
    std::ostringstream s;
    s << command;
    for (double v : values) s << ' ' << v;
    return s.str();
  }
  if (channel != Channel::kGains) return command;
  std::ostringstream s;
  s << "set " << task << '.' << field;
  for (double v : values) s << ' ' << v;
  if (ramp_time_s > 0.0) s << " ramp " << ramp_time_s;
  return s.str();
}

}  // namespace rpc::operator_console
