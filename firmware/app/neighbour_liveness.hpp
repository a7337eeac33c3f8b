// Which modules of the robot are alive, as one module node hears them, and the wiring that follows from it.
//
// A module is heard through its SAMPLE and STATUS frames (every live node sends both every cycle). A peer is
// taken for dead once kDeadAfterCycles whole control cycles have passed without a frame from it, and for alive
// again as soon as one is heard. A peer never heard since the node started is presumed alive: without a first
// frame there is nothing to tell a module that is dead from one that has not spoken yet (so a module dead from
// power-on is not wired around). The view changes only when a cycle opens (on_cycle(), at SYNC), so within one
// cycle a node's wiring stays fixed, and every node that heard the same frames has the same view.
//
// The wiring of neuron j (0-based) in that view:
//   feeder(j): the nearest live module before it (the paper's wiring is j - 1; a dead predecessor is skipped, so
//              the follower of a dead module copies the phase of the module before the dead one);
//   role(j):   the neuron whose wiring and inputs j takes: itself, or 0 (the head's) when no module before it is
//              alive: the first live module steps its own phase and reads the goal bearing, as the head does.
// A module's own entry is always alive. Freestanding: no heap, no exceptions; the capacity is a template
// parameter and every index is checked.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace vertebra::app {

template <std::size_t kMaxModules>
class NeighbourLiveness {
 public:
  // Whole cycles without a SAMPLE or STATUS frame after which a peer counts as dead. Two, so that one cycle
  // whose frames were lost (frame loss, a late frame) does not re-wire the robot.
  static constexpr std::uint8_t kDeadAfterCycles = 2;

  // A robot of `modules` modules (at most kMaxModules), seen from neuron `own`; every module alive, none heard.
  void reset(std::uint8_t modules, std::uint8_t own) {
    modules_ = modules > kMaxModules ? static_cast<std::uint8_t>(kMaxModules) : modules;
    own_ = own;
    heard_ever_.fill(false);
    restart();
  }

  // After a restart of the cycles (a jump in the cycle count, an episode start): every module alive again, each
  // counted silent from now on.
  void restart() {
    silent_.fill(0);
    alive_.fill(true);
  }

  // A frame from neuron j (0-based) was heard.
  void heard(std::uint8_t j) {
    if (!in_robot(j)) return;
    silent_[j] = 0;
    heard_ever_[j] = true;
  }

  // A control cycle opened. Updates who is alive; returns how many peers changed state (died or came back).
  struct Change {
    std::uint8_t lost = 0;
    std::uint8_t back = 0;
  };
  Change on_cycle() {
    Change c;
    for (std::uint8_t j = 0; j < modules_; ++j) {
      // silent_ counts the cycle openings since the last frame: 1 right after a cycle in which j was heard.
      if (silent_[j] < 0xFFu) ++silent_[j];
      const bool alive = j == own_ || !heard_ever_[j] || silent_[j] <= kDeadAfterCycles;
      if (alive_[j] && !alive) ++c.lost;
      if (!alive_[j] && alive) ++c.back;
      alive_[j] = alive;
    }
    return c;
  }

  bool alive(std::uint8_t j) const { return in_robot(j) && alive_[j]; }
  std::uint8_t modules() const { return modules_; }

  // The nearest live neuron before j, or j itself when there is none (j then plays the head).
  std::uint8_t feeder(std::uint8_t j) const {
    if (!in_robot(j)) return j;
    for (std::uint8_t i = j; i > 0; --i) {
      if (alive_[i - 1u]) return static_cast<std::uint8_t>(i - 1u);
    }
    return j;
  }

  // The neuron whose wiring j takes: 0 (the head's) when no module before it is alive, else j.
  std::uint8_t role(std::uint8_t j) const { return feeder(j) == j ? std::uint8_t{0} : j; }

 private:
  // modules_ never exceeds kMaxModules (reset() clamps it); the second test is for the compiler, which cannot
  // see that through a call with a constant index and would warn of a read past the arrays.
  bool in_robot(std::uint8_t j) const { return j < modules_ && j < kMaxModules; }

  std::array<std::uint8_t, kMaxModules> silent_{};
  std::array<bool, kMaxModules> alive_{};
  std::array<bool, kMaxModules> heard_ever_{};
  std::uint8_t modules_ = 0;
  std::uint8_t own_ = 0;
};

}  // namespace vertebra::app
