#include "rpc/model/data.hpp"

namespace rpc::model {

Data::Data(const Model& model)
    : X_WB(model.num_bodies()),
      X_WF(model.num_frames()),
      V_WB(model.num_bodies()),
      A_WB_bias(model.num_bodies()),
      S_W(Matrix6Xd::Zero(6, model.nv())),
      Y_W(model.num_bodies()),
      Ycrb_W(model.num_bodies()),
      F_W(Matrix6Xd::Zero(6, model.nv())),
      A_W(model.num_bodies()),
      f_W(model.num_bodies()),
      M(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      tau(Eigen::VectorXd::Zero(model.nv())),
      nle(Eigen::VectorXd::Zero(model.nv())),
      g(Eigen::VectorXd::Zero(model.nv())),
      mass(model.total_mass()),
      J_com(Matrix3Xd::Zero(3, model.nv())),
      A_g(Matrix6Xd::Zero(6, model.nv())) {}

}  // namespace rpc::model
