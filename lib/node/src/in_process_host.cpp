#include "rpc/node/in_process_host.hpp"

#include <time.h>

#include <algorithm>

#include "rpc/runtime/clock.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/shutdown.hpp"

namespace rpc::node {

InProcessHost::InProcessHost(const std::string& mirror_url) {
  if (!mirror_url.empty()) {
    rpc::bus::LcmBusOptions o;
    o.deliver_own = false;
    mirror_ = std::make_unique<rpc::bus::LcmBus>(mirror_url, o);
    mirror_sender_ = std::make_unique<rpc::bus::AsyncPublisher>(*mirror_);
  }
  bus_ = std::make_unique<rpc::bus::MemoryBus>(mirror_sender_.get());
  if (mirror_) {
    rpc::bus::MemoryBus* mem = bus_.get();
    mirror_->subscribe_raw("", [mem](const rpc::bus::RawMessage& m) { mem->inject(m.channel, m.data, m.size, m.source); });
  }
}

InProcessHost::~InProcessHost() {
  nodes_.clear();  // nodes hold references to the bus
}

void InProcessHost::add(std::unique_ptr<Node> node) { nodes_.push_back(std::move(node)); }

int InProcessHost::run(double duration_s) {
  const rpc::runtime::Logger log("in-process");
  const int64_t end = duration_s > 0.0 ? rpc::runtime::mono_us() + static_cast<int64_t>(duration_s * 1e6) : kNever;
  int code = 0;
  try {
    for (auto& n : nodes_) n->start();
    for (;;) {
      bus_->handle(0);
      const int64_t now = rpc::runtime::mono_us();
      bool finished = false;
      for (auto& n : nodes_) {
        n->poll(now);
        if (n->exit_code()) {
          code = *n->exit_code();
          finished = true;
          log.info("%s finished with %d", n->name().c_str(), code);
          break;
        }
      }
      // The servo chain of this round is delivered: now the mirror may send it.
      if (mirror_sender_) mirror_sender_->flush();
      if (finished || rpc::runtime::shutdown_requested() || now >= end) break;
      if (bus_->queued() > 0) continue;
      int64_t wake = end;
      for (auto& n : nodes_) wake = std::min(wake, n->wakeup_us());
      const int64_t wait = std::clamp<int64_t>(wake - rpc::runtime::mono_us(), 0, 20000);
      if (wait <= 0) continue;
      if (wait_mode_ == rpc::runtime::WaitMode::kSpin) {  // (rpc/runtime/spin_wait.hpp), looking at the mirror
        rpc::bus::LcmBus* mirror = mirror_.get();
        rpc::runtime::spin_wait_until_ns(rpc::runtime::mono_ns() + wait * 1000,
                                         [mirror] { return mirror != nullptr ? mirror->handle(0) : 0; });
        if (mirror_) mirror_->handle(0);  // (what came since the last look)
      } else if (mirror_) {
        mirror_->handle(wait);
      } else {
        const int64_t t = rpc::runtime::mono_us() + wait;
        timespec ts{static_cast<time_t>(t / 1000000), static_cast<long>((t % 1000000) * 1000)};
        clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
      }
    }
  } catch (const std::exception& e) {
    log.error("%s", e.what());
    code = 1;
  }
  for (auto it = nodes_.rbegin(); it != nodes_.rend(); ++it) (*it)->stop();
  bus_->handle(0);
  if (mirror_sender_) {
    mirror_sender_->close();  // everything published so far is on LCM when run() returns
    if (mirror_sender_->dropped() > 0)
      log.warn("mirror: %lld of %lld messages not mirrored on LCM (its send queue was full)",
               static_cast<long long>(mirror_sender_->dropped()),
               static_cast<long long>(mirror_sender_->dropped() + mirror_sender_->queued_total()));
  }
  return code;
}

}  // namespace rpc::node
