#include "rpc/mpc/contact_cone.hpp"

#include <stdexcept>

namespace rpc::mpc {

void ContactSpec::validate() const {
  const auto fail = [this](const char* what) {
    throw std::invalid_argument("rpc::mpc contact '" + name + "': " + what);
  };
  if (!(mu > 0.0)) fail("mu must be > 0");
  if (!(fz_min >= 0.0)) fail("fz_min must be >= 0");
  if (!(fz_max > fz_min)) fail("fz_max must be > fz_min");
  if (type == ContactType::Surface && !(half_length > 0.0 && half_width > 0.0)) {
    fail("half_length and half_width must be > 0");
  }
}

void local_cone(const ContactSpec& spec, ConeMatrix& A, ConeVector& b) {
  A.setZero();
  b.setZero();
  const double mu = spec.mu;
  int r = 0;
  // Friction pyramid: mu f_z + s f_axis >= 0 for axis x, y and s = -1, +1.
  for (int axis = 0; axis < 2; ++axis) {
    for (const double s : {-1.0, 1.0}) {
      A(r, axis) = s;
      A(r, 2) = mu;
      ++r;
    }
  }
  if (spec.type == ContactType::Surface) {
    const double X = spec.half_length, Y = spec.half_width;
    // CoP: Y f_z + s m_x >= 0 and X f_z + s m_y >= 0.
    for (int axis = 0; axis < 2; ++axis) {
      for (const double s : {-1.0, 1.0}) {
        A(r, 2) = axis == 0 ? Y : X;
        A(r, 3 + axis) = s;
        ++r;
      }
    }
    // Yaw friction, expanded over the signs of the two absolute values.
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        for (const double side : {1.0, -1.0}) {  // +1: m_z >= tau_min, -1: m_z <= tau_max
          A(r, 0) = -sx * Y;
          A(r, 1) = -sy * X;
          A(r, 2) = mu * (X + Y);
          A(r, 3) = side * sx * mu;
          A(r, 4) = side * sy * mu;
          A(r, 5) = side;
          ++r;
        }
      }
    }
  }
  A(r, 2) = -1.0;
  b(r) = -spec.fz_max;
  ++r;
  if (spec.fz_min > 0.0) {
    A(r, 2) = 1.0;
    b(r) = spec.fz_min;
  }
}

}  // namespace rpc::mpc
