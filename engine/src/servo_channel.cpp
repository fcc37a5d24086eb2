#include "haptic/servo_channel.hpp"

#include <cstring>
#include <type_traits>

namespace haptic {

namespace {
// TickRecord holds Eigen vectors, which are not trivially copyable; the
// seqlock copies this flat image instead.
void pack(const TickRecord& r, ServoChannel::Packed& p) noexcept {
  double* d = p.values;
  *d++ = r.time_s;
  for (const Eigen::Vector3d* v : {&r.device.position_m, &r.device.velocity_m_per_s, &r.proxy_m,
                                   &r.commanded_force_N, &r.applied_force_N})
    for (int i = 0; i < 3; ++i) *d++ = (*v)[i];
  *d++ = r.device.time_s;
  *d++ = r.penetration_m;
  p.contact_count = r.contact_count;
  p.buttons = r.device.buttons;
}

TickRecord unpack(const ServoChannel::Packed& p) noexcept {
  TickRecord r;
  const double* d = p.values;
  r.time_s = *d++;
  for (Eigen::Vector3d* v : {&r.device.position_m, &r.device.velocity_m_per_s, &r.proxy_m,
                             &r.commanded_force_N, &r.applied_force_N})
    for (int i = 0; i < 3; ++i) (*v)[i] = *d++;
  r.device.time_s = *d++;
  r.penetration_m = *d++;
  r.contact_count = p.contact_count;
  r.device.buttons = p.buttons;
  return r;
}
}  // namespace

static_assert(std::is_trivially_copyable_v<ServoChannel::Packed>);

ServoChannel::~ServoChannel() {
  Command c;
  while (commands_.pop(c)) delete c.stabilizer;
  collect();
}

bool ServoChannel::request_swap(std::unique_ptr<Stabilizer> next) {
  if (!next) return false;
  Command c;
  c.type = Command::Type::swap;
  c.stabilizer = next.get();
  if (!commands_.push(c)) return false;
  next.release();  // the queue owns it now
  return true;
}

bool ServoChannel::request_material(std::size_t object, const Material& material) {
  Command c;
  c.type = Command::Type::material;
  c.object = object;
  c.material = material;
  return commands_.push(c);
}

bool ServoChannel::request_stop() {
  stop_.store(true, std::memory_order_release);
  Command c;
  c.type = Command::Type::stop;
  commands_.push(c);
  return true;
}

std::size_t ServoChannel::collect() {
  std::size_t n = 0;
  Stabilizer* s = nullptr;
  while (retired_.pop(s)) {
    delete s;
    ++n;
  }
  return n;
}

void ServoChannel::apply(Engine& engine) noexcept {
  Command c;
  while (commands_.pop(c)) {
    switch (c.type) {
      case Command::Type::swap:
        retire(engine.swap_stabilizer(std::unique_ptr<Stabilizer>(c.stabilizer)));
        break;
      case Command::Type::material:
        engine.collision().set_material(c.object, c.material);
        break;
      case Command::Type::stop:
        stop_.store(true, std::memory_order_release);
        break;
    }
  }
  retire(engine.take_retired());
}

void ServoChannel::retire(std::unique_ptr<Stabilizer> stabilizer) noexcept {
  // Deleted by collect() on the application thread; only when 64 retired
  // stabilizers were never collected is one deleted here instead.
  if (stabilizer && retired_.push(stabilizer.get())) stabilizer.release();
}

void ServoChannel::publish(const TickRecord& record) noexcept {
  const std::uint64_t s = sequence_.load(std::memory_order_relaxed);
  sequence_.store(s + 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  Packed image;
  pack(record, image);
  std::memcpy(&record_, &image, sizeof image);
  std::atomic_thread_fence(std::memory_order_release);
  sequence_.store(s + 2, std::memory_order_release);
}

TickRecord ServoChannel::latest(std::uint64_t* sequence) const {
  Packed copy;
  for (;;) {
    const std::uint64_t before = sequence_.load(std::memory_order_acquire);
    if (before & 1) continue;  // a write is in progress
    std::memcpy(&copy, &record_, sizeof copy);
    std::atomic_thread_fence(std::memory_order_acquire);
    if (sequence_.load(std::memory_order_relaxed) == before) {
      if (sequence) *sequence = before / 2;
      return unpack(copy);
    }
  }
}

}  // namespace haptic
