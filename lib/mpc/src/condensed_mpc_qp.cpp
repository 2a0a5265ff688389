#include "rpc/mpc/condensed_mpc_qp.hpp"

namespace rpc::mpc {

CondensedMpcQp::CondensedMpcQp(const MpcConfig& config)
    : N_(config.horizon),
      nc_(config.num_contacts()),
      dt_(config.dt),
      mass_(config.mass),
      gravity_(config.gravity),
      contacts_(config.contacts),
      cone_A_(contacts_.size()),
      cone_b_(contacts_.size()),
      I_inv_(static_cast<std::size_t>(N_ + 1)),
      skew_(static_cast<std::size_t>(N_ * nc_), Eigen::Matrix3d::Zero()),
      offset_(static_cast<std::size_t>(N_ * nc_), -1),
      first_row_(static_cast<std::size_t>(N_ * nc_), -1),
      H_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(config.max_variables()) *
                               config.max_variables())),
      g_(Eigen::VectorXd::Zero(config.max_variables())),
      rows_(config.max_rows()) {
  for (std::size_t c = 0; c < contacts_.size(); ++c)
    local_cone(contacts_[c], cone_A_[c], cone_b_[c]);
  rot_.resize(N_);
  for (auto& axis : trans_) {
    axis.resize(N_);
    for (int k = 0; k < N_; ++k) {
      axis.A[k] << 1.0, dt_, 0.0, 1.0;
      axis.B[k] << 0.5 * dt_ * dt_ / mass_, dt_ / mass_;
    }
  }
}

bool CondensedMpcQp::inputs_finite(const MpcProblem& p) const {
  if (!p.x0.allFinite() || !p.x_ref.allFinite() || !p.state_weight.allFinite() ||
      !p.input_weight.allFinite() || !p.input_ref.allFinite() || !p.contact_pos.allFinite()) {
    return false;
  }
  if (p.state_weight.minCoeff() < 0.0 || !(p.input_weight.minCoeff() > 0.0)) return false;
  for (const Eigen::Matrix3d& R : p.contact_rot) {
    if (!R.allFinite()) return false;
  }
  return true;
}

bool CondensedMpcQp::build_chains(const MpcProblem& p) {
  for (int k = 0; k <= N_; ++k) {
    Eigen::LLT<Eigen::Matrix3d> llt(p.inertia[static_cast<std::size_t>(k)]);
    if (llt.info() != Eigen::Success || !p.inertia[static_cast<std::size_t>(k)].allFinite()) {
      return false;
    }
    I_inv_[static_cast<std::size_t>(k)] = llt.solve(Eigen::Matrix3d::Identity());
  }
  // Rotation chain s = [Theta; omega] (srbd.hpp), free response from x0.
  Eigen::Matrix<double, 6, 1> s;
  s << p.x0.segment<3>(kTheta), p.x0.segment<3>(kOmega);
  RotationalStep step;
  for (int k = 0; k < N_; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    rotational_step(dt_, p.yaw(k), p.inertia[ku], I_inv_[ku], I_inv_[ku + 1], step);
    rot_.A[ku] = step.A;
    rot_.B[ku] = step.B;
    s = step.A * s;
    rot_.q[ku] << p.state_weight.col(k).segment<3>(kTheta),
        p.state_weight.col(k).segment<3>(kOmega);
    rot_.e[ku] << s.head<3>() - p.x_ref.col(k).segment<3>(kTheta),
        s.tail<3>() - p.x_ref.col(k).segment<3>(kOmega);
  }
  // Translation chains [p_a; v_a], free response with gravity.
  for (int a = 0; a < 3; ++a) {
    const double p0 = p.x0(kPos + a), v0 = p.x0(kVel + a), ga = gravity_(a);
    for (int k = 1; k <= N_; ++k) {
      const double t = k * dt_;
      const auto ku = static_cast<std::size_t>(k - 1);
      trans_[a].q[ku] << p.state_weight(kPos + a, k - 1), p.state_weight(kVel + a, k - 1);
      trans_[a].e[ku] << p0 + t * v0 + 0.5 * t * t * ga - p.x_ref(kPos + a, k - 1),
          v0 + t * ga - p.x_ref(kVel + a, k - 1);
    }
  }
  rot_.condense(N_);
  for (auto& axis : trans_) axis.condense(N_);
  return true;
}

void CondensedMpcQp::build_layout(const MpcProblem& p) {
  n_ = 0;
  int row = 0;
  for (int k = 0; k < N_; ++k) {
    const Eigen::Vector3d p_com = k == 0 ? Eigen::Vector3d(p.x0.segment<3>(kPos))
                                         : Eigen::Vector3d(p.x_ref.col(k - 1).segment<3>(kPos));
    for (int c = 0; c < nc_; ++c) {
      const auto i = static_cast<std::size_t>(p.idx(k, c));
      if (!p.contact(k, c)) {
        offset_[i] = -1;
        first_row_[i] = -1;
        continue;
      }
      offset_[i] = n_;
      first_row_[i] = row;
      n_ += contacts_[static_cast<std::size_t>(c)].dim();
      row += contacts_[static_cast<std::size_t>(c)].num_rows();
      skew_[i] = skew(p.contact_pos.col(p.idx(k, c)) - p_com);
    }
  }
  rows_.count = row;
}

void CondensedMpcQp::assemble_hessian(const MpcProblem& p) {
  Eigen::Map<Eigen::MatrixXd> H(H_.data(), n_, n_);
  for (int j = 0; j < N_; ++j) {
    for (int l = 0; l <= j; ++l) {
      const Eigen::Matrix3d Hr = rot_.H.block<3, 3>(3 * j, 3 * l);
      const Eigen::Vector3d D(trans_[0].H(j, l), trans_[1].H(j, l), trans_[2].H(j, l));
      for (int c2 = 0; c2 < nc_; ++c2) {
        const int o2 = offset(l, c2);
        if (o2 < 0) continue;
        const bool surf2 = contacts_[static_cast<std::size_t>(c2)].dim() == 6;
        const Eigen::Matrix3d HS = Hr * skew_[static_cast<std::size_t>(p.idx(l, c2))];
        for (int c1 = 0; c1 < nc_; ++c1) {
          const int o1 = offset(j, c1);
          if (o1 < 0) continue;
          const bool surf1 = contacts_[static_cast<std::size_t>(c1)].dim() == 6;
          const Eigen::Matrix3d& S1 = skew_[static_cast<std::size_t>(p.idx(j, c1))];
          H.block<3, 3>(o1, o2).noalias() = -S1 * HS;  // S1' = -S1
          H.block<3, 3>(o1, o2).diagonal() += D;
          if (surf2) H.block<3, 3>(o1, o2 + 3).noalias() = -S1 * Hr;
          if (surf1) H.block<3, 3>(o1 + 3, o2) = HS;
          if (surf1 && surf2) H.block<3, 3>(o1 + 3, o2 + 3) = Hr;
        }
      }
    }
  }
  for (int k = 0; k < N_; ++k) {
    for (int c = 0; c < nc_; ++c) {
      const int o = offset(k, c);
      if (o < 0) continue;
      const int d = contacts_[static_cast<std::size_t>(c)].dim();
      H.diagonal().segment(o, d) += p.input_weight.col(p.idx(k, c)).head(d);
    }
  }
}

void CondensedMpcQp::assemble_gradient(const MpcProblem& p) {
  input_constant_ = 0.0;
  for (int k = 0; k < N_; ++k) {
    const Eigen::Vector3d gF(trans_[0].g(0, k), trans_[1].g(0, k), trans_[2].g(0, k));
    const Eigen::Vector3d gtau = rot_.g.col(k);
    for (int c = 0; c < nc_; ++c) {
      const int o = offset(k, c);
      if (o < 0) continue;
      const int d = contacts_[static_cast<std::size_t>(c)].dim();
      g_.segment<3>(o).noalias() = gF - skew_[static_cast<std::size_t>(k * nc_ + c)] * gtau;
      if (d == 6) g_.segment<3>(o + 3) = gtau;
      // Input cost 1/2 (u - u_ref)' R (u - u_ref): gradient -R u_ref, constant.
      const auto R = p.input_weight.col(p.idx(k, c)).head(d);
      const auto u_ref = p.input_ref.col(p.idx(k, c)).head(d);
      g_.segment(o, d) -= R.cwiseProduct(u_ref);
      input_constant_ += 0.5 * u_ref.dot(R.cwiseProduct(u_ref));
    }
  }
}

void CondensedMpcQp::assemble_rows(const MpcProblem& p) {
  for (int k = 0; k < N_; ++k) {
    for (int c = 0; c < nc_; ++c) {
      const int o = offset(k, c);
      if (o < 0) continue;
      const auto cu = static_cast<std::size_t>(c);
      const ContactSpec& spec = contacts_[cu];
      const Eigen::Matrix3d& R = p.contact_rot[static_cast<std::size_t>(p.idx(k, c))];
      const int r0 = first_row(k, c), d = spec.dim();
      for (int r = 0; r < spec.num_rows(); ++r) {
        const int i = r0 + r;
        rows_.offset(i) = o;
        rows_.width(i) = d;
        rows_.lower(i) = cone_b_[cu](r);
        rows_.coeff.col(i).head<3>().noalias() = R * cone_A_[cu].row(r).head<3>().transpose();
        if (d == 6) {
          rows_.coeff.col(i).tail<3>().noalias() = R * cone_A_[cu].row(r).tail<3>().transpose();
        }
      }
    }
  }
}

bool CondensedMpcQp::build(const MpcProblem& p) {
  n_ = 0;
  rows_.count = 0;
  if (p.horizon() != N_ || p.num_contacts() != nc_ || !inputs_finite(p)) return false;
  if (!build_chains(p)) return false;
  x0_ = p.x0;
  build_layout(p);
  if (n_ == 0) return true;  // flight phase over the whole horizon: nothing to decide
  assemble_hessian(p);
  assemble_gradient(p);
  assemble_rows(p);
  return true;
}

double CondensedMpcQp::constant() const {
  return rot_.constant + trans_[0].constant + trans_[1].constant + trans_[2].constant +
         input_constant_;
}

void CondensedMpcQp::unpack(const Eigen::Ref<const Eigen::VectorXd>& u,
                            Eigen::Matrix<double, 6, Eigen::Dynamic>& wrench,
                            Eigen::Matrix<double, 12, Eigen::Dynamic>& states) const {
  states.col(0) = x0_;
  for (int k = 0; k < N_; ++k) {
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), tau = Eigen::Vector3d::Zero();
    for (int c = 0; c < nc_; ++c) {
      const int i = k * nc_ + c, o = offset(k, c);
      wrench.col(i).setZero();
      if (o < 0) continue;
      const int d = contacts_[static_cast<std::size_t>(c)].dim();
      wrench.col(i).head(d) = u.segment(o, d);
      F += wrench.col(i).head<3>();
      tau += skew_[static_cast<std::size_t>(i)] * wrench.col(i).head<3>() + wrench.col(i).tail<3>();
    }
    const auto ku = static_cast<std::size_t>(k);
    Eigen::Matrix<double, 6, 1> s;
    s << states.col(k).segment<3>(kTheta), states.col(k).segment<3>(kOmega);
    s = rot_.A[ku] * s + rot_.B[ku] * tau;
    const Eigen::Vector3d acc = F / mass_ + gravity_;
    states.col(k + 1).segment<3>(kTheta) = s.head<3>();
    states.col(k + 1).segment<3>(kOmega) = s.tail<3>();
    states.col(k + 1).segment<3>(kPos) = states.col(k).segment<3>(kPos) +
                                         dt_ * states.col(k).segment<3>(kVel) +
                                         0.5 * dt_ * dt_ * acc;
    states.col(k + 1).segment<3>(kVel) = states.col(k).segment<3>(kVel) + dt_ * acc;
  }
}

}  // namespace rpc::mpc
