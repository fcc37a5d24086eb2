#include "haptic/servo_channel.hpp"

#include <algorithm>
#include <cstring>
#include <thread>
#include <type_traits>

namespace haptic {

namespace {
// TickRecord holds Eigen vectors, which are not trivially copyable; the
// seqlock copies this flat image instead.
void copy_label(char (&out)[ServoChannel::kLabelBytes], std::string_view label) noexcept {
  const std::size_t n = std::min(label.size(), sizeof out - 1);
  if (n) std::memcpy(out, label.data(), n);  // an empty view's data() may be null
  out[n] = '\0';
}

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

// (1 - w) a + w b, field by field.
Material mix(const Material& a, const Material& b, double w) noexcept {
  Material m;
  m.stiffness_N_per_m = a.stiffness_N_per_m + w * (b.stiffness_N_per_m - a.stiffness_N_per_m);
  m.damping_N_s_per_m = a.damping_N_s_per_m + w * (b.damping_N_s_per_m - a.damping_N_s_per_m);
  m.friction = a.friction + w * (b.friction - a.friction);
  return m;
}

// The deepest contacts, the stabilizer's signals and the swap state.
void pack_display(const Engine& engine, ServoChannel::Packed& p) noexcept {
  const auto contacts = engine.contacts();
  std::array<std::size_t, 16> order{};
  const std::size_t n = std::min(contacts.size(), order.size());
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  const std::size_t shown = std::min(n, ServoSnapshot::kMaxContacts);
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(shown),
                    order.begin() + static_cast<std::ptrdiff_t>(n),
                    [&](std::size_t a, std::size_t b) { return contacts[a].depth_m > contacts[b].depth_m; });
  for (std::size_t i = 0; i < shown; ++i) {
    const Contact& c = contacts[order[i]];
    p.contact_object[i] = c.object;
    double* v = p.contact_values[i];
    for (int k = 0; k < 3; ++k) v[k] = c.point_world_m[k];
    for (int k = 0; k < 3; ++k) v[3 + k] = c.normal_world[k];
    v[6] = c.depth_m;
  }
  p.contacts_shown = shown;
  const Stabilizer& stabilizer = engine.stabilizer();
  p.signal_count = std::min(stabilizer.signal_names().size(), ServoSnapshot::kMaxSignals);
  stabilizer.read_signals(std::span<double>(p.signals, p.signal_count));
  p.blend = engine.blend_fraction();
  p.running = engine.running();
}
}  // namespace

static_assert(std::is_trivially_copyable_v<ServoChannel::Packed>);

ServoChannel::~ServoChannel() {
  Command c;
  while (commands_.pop(c)) delete c.stabilizer;
  collect();
}

bool ServoChannel::request_swap(std::unique_ptr<Stabilizer> next, std::string_view label) {
  if (!next) return false;
  Command c;
  c.type = Command::Type::swap;
  c.stabilizer = next.get();
  copy_label(c.label, label);
  if (!commands_.push(c)) return false;
  next.release();  // the queue owns it now
  return true;
}

bool ServoChannel::request_material(std::size_t object, const Material& material, const Material* from) {
  Command c;
  c.type = Command::Type::material;
  c.object = object;
  c.material = material;
  if (from) {
    c.from = *from;
    c.ramp = true;
  }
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
  // The retired queue has one consumer: whoever holds `collecting_`.
  if (collecting_.exchange(true, std::memory_order_acquire)) return 0;
  std::size_t n = 0;
  Stabilizer* s = nullptr;
  while (retired_.pop(s)) {
    delete s;
    ++n;
  }
  collecting_.store(false, std::memory_order_release);
  return n;
}

void ServoChannel::set_label(std::string_view label) noexcept { copy_label(label_, label); }

void ServoChannel::apply(Engine& engine) noexcept {
  Command c;
  while (commands_.pop(c)) {
    switch (c.type) {
      case Command::Type::swap:
        retire(engine.swap_stabilizer(std::unique_ptr<Stabilizer>(c.stabilizer)));
        std::memcpy(label_, c.label, sizeof label_);
        ++swaps_;
        break;
      case Command::Type::material:
        if (c.ramp && engine.options().swap_blend_s > 0.0) {
          start_ramp(engine, c);
        } else {
          for (auto& r : ramps_)
            if (r.object == c.object) r.active = false;  // a step ends a ramp under way
          engine.collision().set_material(c.object, c.material);
        }
        break;
      case Command::Type::stop:
        stop_.store(true, std::memory_order_release);
        break;
    }
  }
  retire(engine.take_retired());
  advance_ramps(engine);
}

void ServoChannel::start_ramp(Engine& engine, const Command& c) noexcept {
  MaterialRamp* slot = nullptr;
  for (auto& r : ramps_)
    if (r.active && r.object == c.object) slot = &r;  // a new target for a ramping object
  for (auto& r : ramps_)
    if (!slot && !r.active) slot = &r;
  if (!slot) {
    engine.collision().set_material(c.object, c.material);
    return;
  }
  // From where a ramp under way has got to, else from the caller's material.
  const Material from = slot->active
                            ? mix(slot->from, slot->to, std::min(1.0, slot->elapsed_s / engine.options().swap_blend_s))
                            : c.from;
  *slot = MaterialRamp{c.object, from, c.material, 0.0, true};
}

void ServoChannel::advance_ramps(Engine& engine) noexcept {
  const double blend_s = engine.options().swap_blend_s;
  const double period_s = 1.0 / engine.device().info().rate_hz;  // apply() runs once per tick
  for (auto& r : ramps_) {
    if (!r.active) continue;
    r.elapsed_s += period_s;
    const double w = std::min(1.0, r.elapsed_s / blend_s);
    engine.collision().set_material(r.object, mix(r.from, r.to, w));
    if (w >= 1.0) r.active = false;
  }
}

void ServoChannel::retire(std::unique_ptr<Stabilizer> stabilizer) noexcept {
  // Deleted by collect() on the application thread; only when 64 retired
  // stabilizers were never collected is one deleted here instead.
  if (stabilizer && retired_.push(stabilizer.get())) stabilizer.release();
}

void ServoChannel::publish(const Engine& engine) noexcept {
  Packed image;
  pack(engine.last(), image);
  pack_display(engine, image);
  image.swaps = swaps_;
  std::memcpy(image.label, label_, sizeof image.label);
  const std::uint64_t s = sequence_.load(std::memory_order_relaxed);
  sequence_.store(s + 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  std::memcpy(&record_, &image, sizeof image);
  std::atomic_thread_fence(std::memory_order_release);
  sequence_.store(s + 2, std::memory_order_release);
}

ServoChannel::Packed ServoChannel::read(std::uint64_t& sequence) const noexcept {
  Packed copy;
  for (unsigned tries = 1;; ++tries) {
    // A reader without real-time priority may have preempted the servo
    // thread mid-write: after a few tries, give it the core back.
    if (tries % 64 == 0) std::this_thread::yield();
    const std::uint64_t before = sequence_.load(std::memory_order_acquire);
    if (before & 1) continue;  // a write is in progress
    std::memcpy(&copy, &record_, sizeof copy);
    std::atomic_thread_fence(std::memory_order_acquire);
    if (sequence_.load(std::memory_order_relaxed) == before) {
      sequence = before / 2;
      return copy;
    }
  }
}

TickRecord ServoChannel::latest(std::uint64_t* sequence) const {
  std::uint64_t n = 0;
  const Packed copy = read(n);
  if (sequence) *sequence = n;
  return unpack(copy);
}

ServoSnapshot ServoChannel::snapshot() const {
  ServoSnapshot out;
  const Packed p = read(out.sequence);
  out.tick = unpack(p);
  out.contacts_shown = std::min(p.contacts_shown, ServoSnapshot::kMaxContacts);
  for (std::size_t i = 0; i < out.contacts_shown; ++i) {
    Contact& c = out.contacts[i];
    const double* v = p.contact_values[i];
    c.object = p.contact_object[i];
    c.point_world_m = Eigen::Vector3d(v[0], v[1], v[2]);
    c.normal_world = Eigen::Vector3d(v[3], v[4], v[5]);
    c.depth_m = v[6];
  }
  out.signal_count = std::min(p.signal_count, ServoSnapshot::kMaxSignals);
  std::copy_n(p.signals, out.signal_count, out.signals.begin());
  out.stabilizer = std::string(p.label, strnlen(p.label, sizeof p.label));
  out.blend = p.blend;
  out.swaps = p.swaps;
  out.running = p.running;
  return out;
}

}  // namespace haptic
