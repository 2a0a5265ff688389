#include "rpc/wbc/tci_container.hpp"

#include <stdexcept>

namespace rpc::wbc {

namespace {
template <class T>
T* find_by_name(const std::vector<std::unique_ptr<T>>& list, const std::string& name) {
  for (const auto& p : list) {
    if (p->name() == name) return p.get();
  }
  return nullptr;
}
template <class T>
T& add_unique(std::vector<std::unique_ptr<T>>& list, std::unique_ptr<T> p, const char* what) {
  if (!p) throw std::invalid_argument(std::string("rpc::wbc::TCIContainer: null ") + what);
  if (find_by_name(list, p->name())) {
    throw std::invalid_argument(std::string("rpc::wbc::TCIContainer: duplicate ") + what + " '" +
                                p->name() + "'");
  }
  list.push_back(std::move(p));
  return *list.back();
}
}  // namespace

Task& TCIContainer::add_task(std::unique_ptr<Task> task) {
  return add_unique(tasks_, std::move(task), "task");
}

Contact& TCIContainer::add_contact(std::unique_ptr<Contact> contact) {
  return add_unique(contacts_, std::move(contact), "contact");
}

InternalConstraint& TCIContainer::add_internal_constraint(std::unique_ptr<InternalConstraint> c) {
  return add_unique(internal_, std::move(c), "internal constraint");
}

Task* TCIContainer::find_task(const std::string& name) const { return find_by_name(tasks_, name); }
Contact* TCIContainer::find_contact(const std::string& name) const {
  return find_by_name(contacts_, name);
}

Task& TCIContainer::task(const std::string& name) const {
  Task* t = find_task(name);
  if (!t) throw std::out_of_range("rpc::wbc::TCIContainer: no task named '" + name + "'");
  return *t;
}

Contact& TCIContainer::contact(const std::string& name) const {
  Contact* c = find_contact(name);
  if (!c) throw std::out_of_range("rpc::wbc::TCIContainer: no contact named '" + name + "'");
  return *c;
}

void TCIContainer::update_all(const RobotSystem& robot, const VecRef& q, const VecRef& v) {
  for (auto& t : tasks_) t->update(robot, q, v);
  for (auto& c : contacts_) c->update(robot);
  for (auto& c : internal_) c->update(robot);
}

int TCIContainer::total_contact_dim() const {
  int n = 0;
  for (const auto& c : contacts_) n += c->dim();
  return n;
}

int TCIContainer::total_cone_rows() const {
  int n = 0;
  for (const auto& c : contacts_) n += c->num_cone_rows();
  return n;
}

int TCIContainer::total_internal_dim() const {
  int n = 0;
  for (const auto& c : internal_) n += c->dim();
  return n;
}

}  // namespace rpc::wbc
