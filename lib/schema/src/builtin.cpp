#include "rpc/schema/schema.hpp"

namespace rpc::schema {

const std::vector<std::pair<std::string, std::string>>& builtin_lcm_sources();  // generated

const Registry& Registry::builtin() {
  static const Registry kRegistry = parse(builtin_lcm_sources());
  return kRegistry;
}

}  // namespace rpc::schema
