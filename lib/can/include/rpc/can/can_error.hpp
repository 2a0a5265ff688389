// Exception thrown by transports at configure time (open, bind, unsupported kernel, ...).
#pragma once

#include <stdexcept>

namespace rpc::can {

class CanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rpc::can
