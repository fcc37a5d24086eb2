#include "haptic/surface_friction.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace haptic {
namespace {
constexpr double kStickMargin = 0.8;      // k_t <= 0.8 * 2 b_m / T
constexpr double kParallel = 1e-6;        // |n_j - projection| below this: already spanned
constexpr double kRegularization = 1e-12;  // keeps the normal-force split defined for parallel normals
}  // namespace

SurfaceFriction::SurfaceFriction(const DeviceInfo& device) {
  const double b = device.damping_N_s_per_m;
  if (std::isfinite(b) && b > 0.0 && device.rate_hz > 0.0)
    stick_stiffness_limit_N_per_m_ = kStickMargin * 2.0 * b * device.rate_hz;
}

double SurfaceFriction::stiffness(double material_stiffness_N_per_m) const noexcept {
  if (stick_stiffness_limit_N_per_m_ <= 0.0) return material_stiffness_N_per_m;
  return std::min(material_stiffness_N_per_m, stick_stiffness_limit_N_per_m_);
}

void SurfaceFriction::normal_forces(std::span<const Contact> contacts, const Eigen::Vector3d& force_N,
                                    std::span<double> out) noexcept {
  const std::size_t m = std::min({contacts.size(), out.size(), kMaxContacts});
  if (m == 1) {
    out[0] = std::max(0.0, force_N.dot(contacts[0].normal_world));
    return;
  }
  // min |N f - F|^2 + eps |f|^2: exact for independent normals, an even
  // split between parallel ones. Fixed-capacity matrices: no allocation.
  using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxContacts, kMaxContacts>;
  using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxContacts, 1>;
  Gram g(m, m);
  Column rhs(m);
  for (std::size_t i = 0; i < m; ++i) {
    rhs(i) = contacts[i].normal_world.dot(force_N);
    for (std::size_t j = 0; j < m; ++j) g(i, j) = contacts[i].normal_world.dot(contacts[j].normal_world);
    g(i, i) += kRegularization;
  }
  const Column f = g.ldlt().solve(rhs);
  for (std::size_t i = 0; i < m; ++i) out[i] = std::isfinite(f(i)) ? std::max(0.0, f(i)) : 0.0;
}

Eigen::Vector3d SurfaceFriction::update(const Eigen::Vector3d& hip_m, std::span<const Contact> contacts,
                                        const Eigen::Vector3d& stabilizer_force_N) noexcept {
  contacts = contacts.first(std::min(contacts.size(), kMaxContacts));
  double f_n[kMaxContacts] = {};
  bool any = false;
  for (const Contact& c : contacts) any = any || c.material.friction > 0.0;
  if (any) normal_forces(contacts, stabilizer_force_N, f_n);

  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    const double mu = c.material.friction;
    if (!(mu > 0.0)) continue;
    bool seen = false;  // the object's first contact handles all of them
    for (std::size_t j = 0; j < i; ++j) seen = seen || contacts[j].object == c.object;
    if (seen) continue;
    // The object's normal force and tangent space (Gram-Schmidt over its normals).
    double normal_N = 0.0;
    Eigen::Vector3d basis[3];
    int dims = 0;
    for (std::size_t j = i; j < contacts.size(); ++j) {
      if (contacts[j].object != c.object) continue;
      normal_N += f_n[j];
      Eigen::Vector3d q = contacts[j].normal_world;
      for (int k = 0; k < dims; ++k) q -= basis[k].dot(q) * basis[k];
      if (dims < 3 && q.norm() > kParallel) basis[dims++] = q.normalized();
    }
    Eigen::Vector3d a = hip_m;  // a new contact sticks where the HIP is
    for (std::size_t k = 0; k < count_; ++k)
      if (sticks_[k].object == c.object) a = sticks_[k].point_m;
    Eigen::Vector3d d_t = a - hip_m;
    for (int k = 0; k < dims; ++k) d_t -= basis[k].dot(d_t) * basis[k];
    const double k_t = stiffness(c.material.stiffness_N_per_m);
    const double limit_N = mu * normal_N;
    const double spring_N = k_t * d_t.norm();
    if (spring_N > limit_N) d_t *= limit_N / spring_N;  // slip to the rim of the cone
    next_[kept++] = Stick{c.object, hip_m + d_t};
    total += k_t * d_t;
  }
  std::copy(next_, next_ + kept, sticks_);
  count_ = kept;
  return total;
}

}  // namespace haptic
