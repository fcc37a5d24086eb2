#pragma once
// Helpers for the bullet plugin tests: build a backend from objects, move
// the HIP along a straight line tick by tick.
#include <memory>
#include <vector>

#include "bullet_plugin.hpp"
#include "god_object_backend.hpp"
#include "haptic/config.hpp"

namespace haptic::test::bullet {

inline std::unique_ptr<plugins::bullet::GodObjectBackend> make(std::vector<SceneObject> objects,
                                                               nlohmann::json config = nlohmann::json::object()) {
  const auto* d = plugins::bullet::descriptor();
  const Config c = validate_config(config, d->keys, d->key_count, "test: collision", "bullet");
  return plugins::bullet::make_backend(objects, c, "test: collision");
}

// Moves the HIP from `from` to `to` in `steps` ticks; returns the last
// tick's contact count (contacts in `out`).
inline std::size_t approach(CollisionBackend& b, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                            int steps, std::span<Contact> out) {
  std::size_t n = 0;
  for (int i = 0; i <= steps; ++i) n = b.query(from + (to - from) * (double(i) / steps), out);
  return n;
}

}  // namespace haptic::test::bullet
