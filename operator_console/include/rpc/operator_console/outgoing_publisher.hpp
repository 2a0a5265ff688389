// Publishes one Outgoing message on its channel (OPERATOR, ESTOP or GAINS) on a Bus, signed when
// a key is available (hardware launches verify: rpc::auth). The key: --auth-key FILE, else
// $RPC_AUTH_KEY (the supervisor sets it for what it starts), else ~/.config/rpc/auth.key when it
// exists and loads (`./rpc setup` makes it); signing where nobody verifies costs a few us.
#pragma once

#include <cstdlib>
#include <memory>
#include <string>

#include "rpc/auth/typed.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/operator_console/message_factory.hpp"

namespace rpc::operator_console {

/// A signer from `key_file`, else $RPC_AUTH_KEY (both must load: errors name the file), else the
/// default key when it loads; nullptr when there is none.
inline std::unique_ptr<rpc::auth::Signer> signer_from(const std::string& key_file) {
  std::string f = key_file;
  if (f.empty()) {
    const char* env = std::getenv("RPC_AUTH_KEY");
    if (env != nullptr) f = env;
  }
  if (!f.empty()) return std::make_unique<rpc::auth::Signer>(rpc::auth::load_key(f));
  const char* home = std::getenv("HOME");
  if (home == nullptr) return nullptr;
  try {
    return std::make_unique<rpc::auth::Signer>(rpc::auth::load_key(std::string(home) + "/.config/rpc/auth.key"));
  } catch (const std::exception&) {
    return nullptr;  // no usable default key: unsigned (simulation does not verify)
  }
}

inline void publish_outgoing(rpc::bus::Bus& bus, const Outgoing& out, rpc::auth::Signer* signer = nullptr) {
  switch (out.channel) {
    case Channel::kOperator:
      rpc::auth::publish(bus, channel_name(out.channel), out.op, signer);
      break;
    case Channel::kEstop:
      rpc::auth::publish(bus, channel_name(out.channel), out.estop, signer);
      break;
    case Channel::kGains:
      rpc::auth::publish(bus, channel_name(out.channel), out.gains, signer);
      break;
    case Channel::kTeleop:
      rpc::auth::publish(bus, channel_name(out.channel), out.teleop, signer);
      break;
  }
}

}  // namespace rpc::operator_console
