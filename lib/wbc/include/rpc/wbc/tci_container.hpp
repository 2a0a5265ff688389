// TCIContainer: the Tasks, Contacts and Internal constraints of one controller.
//
// Owns the objects (unique_ptr); the controller's managers and the
// TaskGainHandler look them up by name at configuration time and keep the
// reference (lookups are linear, do not do them per tick). The list order of
// tasks is the WBIC priority order (index 0 = highest priority); IHWBC uses the
// per-task weights instead.
// Contract: build the container completely before constructing an Ihwbc / Wbic
// from it; the WBCs size their workspace from it and assert that it did not change.
// Real-time safety: update_all() and the getters never allocate; add_*() allocate.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rpc/wbc/contact.hpp"
#include "rpc/wbc/internal_constraint.hpp"
#include "rpc/wbc/task.hpp"

namespace rpc::wbc {

class TCIContainer {
 public:
  /// Adds and returns the object; throws std::invalid_argument on a duplicate
  /// name or a null pointer.
  Task& add_task(std::unique_ptr<Task> task);
  Contact& add_contact(std::unique_ptr<Contact> contact);
  InternalConstraint& add_internal_constraint(std::unique_ptr<InternalConstraint> c);

  /// Construct-in-place helpers: tci.emplace_task<CoMTask>(robot, "com").
  template <class T, class... Args>
  T& emplace_task(Args&&... args) {
    return static_cast<T&>(add_task(std::make_unique<T>(std::forward<Args>(args)...)));
  }
  template <class T, class... Args>
  T& emplace_contact(Args&&... args) {
    return static_cast<T&>(add_contact(std::make_unique<T>(std::forward<Args>(args)...)));
  }
  template <class T, class... Args>
  T& emplace_internal_constraint(Args&&... args) {
    return static_cast<T&>(
        add_internal_constraint(std::make_unique<T>(std::forward<Args>(args)...)));
  }

  /// Lookup by name: find_* returns nullptr when missing, task()/contact() throw
  /// std::out_of_range naming the missing element.
  Task* find_task(const std::string& name) const;
  Contact* find_contact(const std::string& name) const;
  Task& task(const std::string& name) const;
  Contact& contact(const std::string& name) const;

  /// Updates every task (with q, v), contact and internal constraint.
  /// Precondition: robot.update(q, v) on the same q, v.
  void update_all(const RobotSystem& robot, const VecRef& q, const VecRef& v);

  const std::vector<std::unique_ptr<Task>>& tasks() const { return tasks_; }
  const std::vector<std::unique_ptr<Contact>>& contacts() const { return contacts_; }
  const std::vector<std::unique_ptr<InternalConstraint>>& internal_constraints() const {
    return internal_;
  }
  int total_contact_dim() const;   ///< sum of contact dims (size of F_r)
  int total_cone_rows() const;     ///< sum of contact cone rows
  int total_internal_dim() const;  ///< sum of internal-constraint dims

 private:
  std::vector<std::unique_ptr<Task>> tasks_;
  std::vector<std::unique_ptr<Contact>> contacts_;
  std::vector<std::unique_ptr<InternalConstraint>> internal_;
};

}  // namespace rpc::wbc
