#include "rpc/runtime/status_publisher.hpp"

#include <unistd.h>

#include <cmath>

namespace rpc::runtime {

StatusPublisher::StatusPublisher(LcmNode& node, LoopStats& stats, std::string name, double rate_hz,
                                 std::string channel)
    : node_(node),
      stats_(stats),
      channel_(std::move(channel)),
      period_us_(static_cast<int64_t>(std::llround(1e6 / rate_hz))) {
  msg_.name = std::move(name);
  msg_.pid = static_cast<int32_t>(::getpid());
}

bool StatusPublisher::maybe_publish() {
  const int64_t now = mono_us();
  if (now < next_us_) return false;
  next_us_ = now + period_us_;
  publish_now();
  return true;
}

void StatusPublisher::publish_now() {
  stats_.fill(msg_);
  node_.publish(channel_, msg_);
}

}  // namespace rpc::runtime
