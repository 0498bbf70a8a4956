#pragma once
// What an effect sees of a run on several ranks (docs/parallel.md): whether a particle is its rank's own,
// sums over the owned particles of every rank in the order of one rank's storage, and the removal of
// particles across the ranks. On one rank (no Decomposition) every call is the single-rank operation, so an
// effect is written once for both.
#include <cstdint>
#include <vector>

#include "parallel/decomposition.hpp"

namespace sedsph {

class Ranks {
 public:
  using Keyed = Decomposition::Keyed;
  Ranks() = default;
  explicit Ranks(Decomposition* d) : d_(d) {}

  bool distributed() const { return d_ != nullptr; }
  /// The order key of particle i: its index in one rank's storage.
  std::uint64_t key(std::size_t i) const { return d_ ? d_->key(i) : i; }
  /// Replaces the entries of this rank's owned particles (made in storage order) with every rank's, by key: a
  /// sum in this order has the bits of one rank's sum over its storage. One rank: they stay as they are.
  void inKeyOrder(std::vector<Keyed>& entries) const {
    if (d_) entries = d_->inKeyOrder(entries);
  }
  /// Removes the marked owned particles and their ghosts (ps.removeIf on one rank). Every rank calls it.
  void removeIf(ParticleSet& ps, const std::vector<std::uint8_t>& remove, bool anyHere) const {
    if (d_) return d_->removeIf(ps, remove);
    if (anyHere) ps.removeIf(remove);
  }
  /// Ghosts with their owners' present state, for a post-step effect that reads its neighbours after the
  /// step moved them (one rank: nothing to do). Every rank calls it.
  void refreshGhosts(ParticleSet& ps) const {
    if (d_) d_->current(ps);
  }
  Decomposition* decomposition() const { return d_; }

 private:
  Decomposition* d_ = nullptr;
};

}  // namespace sedsph
