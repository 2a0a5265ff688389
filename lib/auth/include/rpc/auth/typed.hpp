// Signed publication of a generated type whose encoding ends with the auth trailer
// (auth_counter, auth_mac: see auth.hpp). Verification happens in the receiving node's handler
// (it has the raw bytes, and decides what an unauthenticated message may still do: an ESTOP
// that engages is obeyed from anyone).
#pragma once

#include "rpc/auth/auth.hpp"
#include "rpc/bus/typed.hpp"

namespace rpc::auth {

/// Encodes `msg`, signs it with `signer` when non-null, publishes. False on a transport error.
template <class Msg>
bool publish(rpc::bus::Bus& bus, const std::string& channel, const Msg& msg, Signer* signer) {
  if (signer == nullptr) return rpc::bus::publish(bus, channel, msg);
  const int size = msg.getEncodedSize();
  auto& buf = bus.encode_buffer();
  if (buf.size() < static_cast<std::size_t>(size)) buf.resize(static_cast<std::size_t>(size));
  if (msg.encode(buf.data(), 0, size) != size) return false;
  if (!signer->sign(channel, buf.data(), size)) return false;
  return bus.publish_raw(channel, buf.data(), size);
}

}  // namespace rpc::auth
