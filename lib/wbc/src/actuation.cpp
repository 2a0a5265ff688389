#include "rpc/wbc/actuation.hpp"

namespace rpc::wbc {

Actuation::Actuation(const rpc::model::Model& model)
    : nv_(model.nv()), num_floating_(model.floating_base() ? 6 : 0) {
  const auto& joints = model.joints();
  for (int j = 0; j < static_cast<int>(joints.size()); ++j) {
    const auto& jt = joints[j];
    bool slave = false;
    for (const auto& c : model.couplings()) slave = slave || c.slave == jt.name;
    if (jt.effort_limit > 0.0 && !slave) {
      act_v_.push_back(jt.idx_v);
      act_q_.push_back(jt.idx_q);
      act_joint_.push_back(j);
      act_names_.push_back(jt.name);
      effort_.push_back(jt.effort_limit);
    } else {
      passive_v_.push_back(jt.idx_v);
    }
  }
}

}  // namespace rpc::wbc
