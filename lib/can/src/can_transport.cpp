#include "rpc/can/can_transport.hpp"

namespace rpc::can {

bool passesFilters(const std::vector<can_filter>& filters, canid_t id) noexcept {
  if (filters.empty()) return true;
  for (const can_filter& f : filters) {
    const bool inverted = (f.can_id & CAN_INV_FILTER) != 0;
    const canid_t want = f.can_id & ~CAN_INV_FILTER;
    const bool match = (id & f.can_mask) == (want & f.can_mask);
    if (match != inverted) return true;
  }
  return false;
}

}  // namespace rpc::can
