#include "rpc/qp/qp_status.hpp"

namespace rpc::qp {

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::Optimal:
      return "Optimal";
    case QpStatus::Infeasible:
      return "Infeasible";
    case QpStatus::NotPositiveDefinite:
      return "NotPositiveDefinite";
    case QpStatus::MaxIterations:
      return "MaxIterations";
    case QpStatus::InvalidInput:
      return "InvalidInput";
  }
  return "Unknown";
}

}  // namespace rpc::qp
