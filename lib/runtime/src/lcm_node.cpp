#include "rpc/runtime/lcm_node.hpp"

#include <poll.h>

#include <cstdlib>

namespace rpc::runtime {

std::string resolve_lcm_url(const std::string& url) {
  if (!url.empty()) return url;
  const char* env = std::getenv("LCM_DEFAULT_URL");
  if (env != nullptr && env[0] != '\0') return env;
  return "udpm://239.255.76.67:7667?ttl=0";
}

LcmNode::LcmNode(const std::string& url) : url_(resolve_lcm_url(url)) {
  lcm_ = std::make_unique<lcm::LCM>(url_);
  if (!lcm_->good()) {
    throw std::runtime_error("LCM could not start on '" + url_ +
                             "' (for udpm on loopback: ip link set lo up && "
                             "ip route add 224.0.0.0/4 dev lo)");
  }
}

LcmNode::~LcmNode() = default;

int LcmNode::handle_timeout(int timeout_ms) {
  const int r = lcm_->handleTimeout(timeout_ms);
  return r > 0 ? 1 : r;
}

int LcmNode::handle_pending(int first_timeout_ms) {
  int handled = 0;
  int timeout = first_timeout_ms;
  for (;;) {
    pollfd pfd{lcm_->getFileno(), POLLIN, 0};
    const int r = ::poll(&pfd, 1, timeout);
    if (r <= 0 || !(pfd.revents & POLLIN)) break;
    if (lcm_->handle() != 0) break;
    ++handled;
    timeout = 0;
  }
  return handled;
}

}  // namespace rpc::runtime
