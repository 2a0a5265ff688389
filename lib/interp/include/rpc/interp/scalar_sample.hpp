// Value and time derivatives of a scalar curve at one instant.
#pragma once

namespace rpc::interp {

struct ScalarSample {
  double pos = 0.0;  ///< value
  double vel = 0.0;  ///< d/dt  (value units per second)
  double acc = 0.0;  ///< d2/dt2 (value units per second^2)
};

}  // namespace rpc::interp
