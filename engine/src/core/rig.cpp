#include "haptic/rig.hpp"

#include <algorithm>

#include "haptic/errors.hpp"
#include "haptic/simulation.hpp"

namespace haptic {

Rig::Rig(std::vector<std::string> names, std::vector<std::unique_ptr<Engine>> engines)
    : names_(std::move(names)), owned_(std::move(engines)) {
  if (owned_.empty() || names_.size() != owned_.size())
    throw Error("rig: one name per engine, and at least one engine");
  for (const auto& e : owned_) {
    if (!e) throw Error("rig: a null engine");
    engines_.push_back(e.get());
    widths_.push_back(e->record_columns().size());
  }
  scratch_.resize(*std::max_element(widths_.begin(), widths_.end()));
}

Rig Rig::of(Engine& engine) {
  Rig rig;
  rig.names_ = {std::string()};
  rig.engines_ = {&engine};
  rig.widths_ = {engine.record_columns().size()};
  return rig;
}

void Rig::start() {
  for (std::size_t i = 0; i < size(); ++i) {
    try {
      engines_[i]->start();
    } catch (const Error& e) {
      stop();
      if (size() == 1) throw;
      throw DeviceError("device \"" + names_[i] + "\": " + e.what());
    }
  }
  first_fault_ = static_cast<std::size_t>(-1);
}

void Rig::stop() noexcept {
  for (Engine* e : engines_) e->stop();
}

bool Rig::running() const {
  return std::all_of(engines_.begin(), engines_.end(), [](const Engine* e) { return e->running(); });
}

bool Rig::tick(double period_s) noexcept {
  for (std::size_t i = 0; i < size(); ++i) {
    if (engines_[i]->tick(period_s)) continue;
    if (first_fault_ >= size()) first_fault_ = i;
    const char* why = engines_[i]->fault().empty() ? "another device of the rig came to the end of its input"
                                                   : "another device of the rig stopped";
    for (std::size_t j = 0; j < size(); ++j)
      if (j != i && engines_[j]->running()) engines_[j]->emergency_stop(why);
    return false;
  }
  return true;
}

void Rig::emergency_stop(const char* reason) noexcept {
  for (Engine* e : engines_)
    if (e->running()) e->emergency_stop(reason);
}

void Rig::advance(double dt_s) noexcept {
  for (Engine* e : engines_)
    if (e->running())
      if (Simulation* simulation = e->device().simulation()) simulation->advance(dt_s);
}

std::string Rig::fault() const {
  std::size_t at = first_fault_;
  if (at >= size())  // stopped from outside (emergency_stop): the first engine that says why
    for (std::size_t i = 0; i < size() && at >= size(); ++i)
      if (!engines_[i]->fault().empty()) at = i;
  if (at >= size()) return "";
  const std::string& f = engines_[at]->fault();
  return size() == 1 || f.empty() ? f : names_[at] + ": " + f;
}

std::vector<std::string> Rig::record_columns() const {
  if (size() == 1) return engines_[0]->record_columns();
  std::vector<std::string> columns{"time_s"};
  for (std::size_t i = 0; i < size(); ++i) {
    const auto own = engines_[i]->record_columns();
    for (std::size_t c = 1; c < own.size(); ++c) columns.push_back(names_[i] + "." + own[c]);
  }
  return columns;
}

void Rig::record_row(std::span<double> row) const noexcept {
  if (size() == 1) {
    engines_[0]->record_row(row);
    return;
  }
  if (row.empty()) return;
  row[0] = engines_[0]->last().time_s;
  std::size_t at = 1;
  for (std::size_t i = 0; i < size(); ++i) {
    // Engine columns never change after construction (swaps keep the count).
    const std::size_t n = widths_[i];
    engines_[i]->record_row(std::span<double>(scratch_.data(), n));
    if (at + n - 1 > row.size()) return;
    std::copy(scratch_.begin() + 1, scratch_.begin() + static_cast<std::ptrdiff_t>(n), row.begin() + at);
    at += n - 1;
  }
}

}  // namespace haptic
