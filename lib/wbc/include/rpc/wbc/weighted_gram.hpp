// WeightedGram: G += J' diag(w) J and g += J' diag(w) r for a task-like block
// (d x nv Jacobian J, weights w, residual r), touching only the columns in which
// J has non-zeros. Whole-body Jacobians are sparse by structure (a foot's frame
// Jacobian has the floating base and its leg's columns, a joint task one entry
// per row), so the d x k x k product on the k non-zero columns replaces the
// dense d x nv x nv one. Rows with a single non-zero in distinct columns (joint
// selection tasks) add to the diagonal directly. The columns are found by a scan
// of J each call (O(d nv), no assumption on the task type). Same result as the
// dense product up to round-off order.
// Sizes fixed at construction (max rows, nv); add() never allocates.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace rpc::wbc {

class WeightedGram {
 public:
  WeightedGram(int max_rows, int nv);
  /// G: nv x nv (only touched entries change), g: nv. J: d x nv with d <= max_rows,
  /// w and r: d. `scale` multiplies w (e.g. a contact weight).
  void add(const Eigen::MatrixXd& J, const Eigen::Ref<const Eigen::VectorXd>& w,
           const Eigen::Ref<const Eigen::VectorXd>& r, Eigen::Ref<Eigen::MatrixXd> G,
           Eigen::Ref<Eigen::VectorXd> g, double scale = 1.0);

 private:
  static constexpr int kFewRows = 6;  ///< up to this many rows: direct dot products
  int nv_;
  std::vector<int> cols_, row_col_;
  Eigen::MatrixXd Jc_, WJc_, Gc_;
  Eigen::VectorXd gc_;
};

}  // namespace rpc::wbc
