#include "rpc/operator_console/request.hpp"

#include <sstream>

namespace rpc::operator_console {

std::string Request::describe() const {
  if (channel != Channel::kGains) return command;
  std::ostringstream s;
  s << "set " << task << '.' << field;
  for (double v : values) s << ' ' << v;
  if (ramp_time_s > 0.0) s << " ramp " << ramp_time_s;
  return s.str();
}

}  // namespace rpc::operator_console
