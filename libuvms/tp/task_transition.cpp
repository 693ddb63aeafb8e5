#include "libuvms/tp/task_transition.hpp"

#include <algorithm>

#include "libuvms/common/assert.hpp"

namespace uvms {
namespace {

std::uint64_t apply(std::uint64_t enabled, std::uint64_t mask, std::uint64_t values) noexcept {
  return (enabled & ~mask) | (values & mask);
}

double smoothstep(double p) noexcept {
  return p * p * (3.0 - 2.0 * p);
}

}  // namespace

TransitionSet::TransitionSet(std::uint64_t enabled, int max_running) noexcept
    : settled_(enabled), max_running_(std::clamp(max_running, 1, kMaxRunning)) {
  listBlends();
}

void TransitionSet::request(int task, bool enabled) noexcept {
  UVMS_ASSERT(task >= 0 && task < kMaxTasks);
  const std::uint64_t bit = std::uint64_t{1} << task;
  pending_mask_ |= bit;
  pending_values_ = enabled ? pending_values_ | bit : pending_values_ & ~bit;
}

std::uint64_t TransitionSet::effectiveTarget() const noexcept {
  std::uint64_t enabled = settled_;
  for (int i = 0; i < count_; ++i) {
    const Transition& t = transitions_[static_cast<std::size_t>(i)];
    enabled = apply(enabled, t.mask, t.values);
  }
  return enabled;
}

bool TransitionSet::target(int task) const noexcept {
  UVMS_ASSERT(task >= 0 && task < kMaxTasks);
  const std::uint64_t enabled = apply(effectiveTarget(), pending_mask_, pending_values_);
  return (enabled >> task) & 1U;
}

int TransitionSet::running() const noexcept {
  int n = 0;
  for (int i = 0; i < count_; ++i) {
    n += transitions_[static_cast<std::size_t>(i)].progress < 1.0 ? 1 : 0;
  }
  return n;
}

void TransitionSet::push(const Transition& transition) noexcept {
  // Finished transitions wait in the list only behind an older running one
  // setting the same tasks; with the list full, the oldest is finished early.
  if (count_ == kCapacity) {
    transitions_[0].progress = 1.0;
    retire();
  }
  transitions_[static_cast<std::size_t>(count_++)] = transition;
}

void TransitionSet::retire() noexcept {
  // A finished transition folds into the settled state unless an older one
  // still in the list sets some of the same tasks: the order of application
  // matters only then.
  std::uint64_t older = 0;
  int kept = 0;
  for (int i = 0; i < count_; ++i) {
    const Transition t = transitions_[static_cast<std::size_t>(i)];
    if (t.progress >= 1.0 && (t.mask & older) == 0) {
      settled_ = apply(settled_, t.mask, t.values);
      continue;
    }
    older |= t.mask;
    transitions_[static_cast<std::size_t>(kept++)] = t;
  }
  count_ = kept;
}

void TransitionSet::advance(double dt, const std::vector<double>& ramp_times) noexcept {
  std::uint64_t changed = pending_mask_ & (effectiveTarget() ^ pending_values_);
  std::uint64_t waiting = 0;
  int slots = max_running_ - running();
  while (changed != 0) {
    int first = 0;
    while (((changed >> first) & 1U) == 0) {
      ++first;
    }
    const double ramp_time = ramp_times[static_cast<std::size_t>(first)];
    std::uint64_t group = 0;
    for (int i = first; i < kMaxTasks && i < static_cast<int>(ramp_times.size()); ++i) {
      if (((changed >> i) & 1U) && ramp_times[static_cast<std::size_t>(i)] == ramp_time) {
        group |= std::uint64_t{1} << i;
      }
    }
    changed &= ~group;
    if (ramp_time <= 0.0) {
      push({group, pending_values_ & group, ramp_time, 1.0});
    } else if (slots > 0) {
      push({group, pending_values_ & group, ramp_time, 0.0});
      --slots;
    } else {
      waiting |= group;  // starts once a running transition has finished
    }
  }
  pending_mask_ = waiting;
  for (int i = 0; i < count_; ++i) {
    Transition& t = transitions_[static_cast<std::size_t>(i)];
    if (t.progress < 1.0) {
      t.progress = std::min(1.0, t.progress + dt / t.ramp_time);
    }
  }
  retire();
  listBlends();
}

void TransitionSet::complete() noexcept {
  for (int i = 0; i < count_; ++i) {
    transitions_[static_cast<std::size_t>(i)].progress = 1.0;
  }
  retire();
  settled_ = apply(settled_, pending_mask_, pending_values_);
  pending_mask_ = 0;
  listBlends();
}

void TransitionSet::listBlends() noexcept {
  blend_count_ = 0;
  std::array<double, kCapacity> w{};
  for (int i = 0; i < count_; ++i) {
    w[static_cast<std::size_t>(i)] = smoothstep(transitions_[static_cast<std::size_t>(i)].progress);
  }
  for (unsigned subset = 0; subset < (1U << count_); ++subset) {
    double weight = 1.0;
    std::uint64_t enabled = settled_;
    for (int i = 0; i < count_; ++i) {
      const Transition& t = transitions_[static_cast<std::size_t>(i)];
      if ((subset >> i) & 1U) {
        weight *= w[static_cast<std::size_t>(i)];
        enabled = apply(enabled, t.mask, t.values);
      } else {
        weight *= 1.0 - w[static_cast<std::size_t>(i)];
      }
    }
    if (weight == 0.0) {
      continue;
    }
    // Different subsets can enable the same tasks (a later command undoing an
    // earlier one): one solution serves them all.
    Blend* same = std::find_if(blends_.data(), blends_.data() + blend_count_,
                               [enabled](const Blend& b) { return b.enabled == enabled; });
    if (same != blends_.data() + blend_count_) {
      same->weight += weight;
    } else {
      blends_[static_cast<std::size_t>(blend_count_++)] = {enabled, weight};
    }
  }
}

double TransitionSet::weight(int task) const noexcept {
  double sum = 0.0;
  for (int i = 0; i < blend_count_; ++i) {
    const Blend& b = blends_[static_cast<std::size_t>(i)];
    if ((b.enabled >> task) & 1U) {
      sum += b.weight;
    }
  }
  return sum;
}

}  // namespace uvms
