#pragma once
// The particles of a run on several ranks (docs/parallel.md): each rank owns the particles of a slab of
// cell columns and holds, besides them, ghosts: copies of the particles other ranks own within `halo` of
// its own, refreshed before every evaluation. Every rank's storage is in the order one rank would hold the
// same particles (an order key: the particle's index in that single storage), so each row's neighbours
// are summed in the same order on any rank count and the owned particles get the same bits.
#include <cstdint>
#include <vector>

#include "core/particle_set.hpp"
#include "core/periodic.hpp"
#include "parallel/comm.hpp"

namespace sedsph {

class Decomposition {
 public:
  /// edge: the sort grid's cell edge, m (the single-rank sort's); halo: how far the ghosts reach beyond a
  /// rank's particles, m; margin: how far a particle may move before the ghosts are chosen again, m;
  /// period: a periodic x (the slabs then close into a ring: the first and the last are neighbours).
  Decomposition(const Comm& comm, double edge, double halo, double margin, const Periodicity& period = {});

  /// From the whole initial state (on every rank, no ghosts): keeps this rank's slab and its ghosts, in the
  /// initial order.
  void distribute(ParticleSet& ps);
  /// The cell sort of one rank (row-major cells, stable within a cell) across ranks: slabs balanced by
  /// particle count, particles migrate to their new owners, new order keys, new ghosts.
  void sort(ParticleSet& ps);
  /// At the start of a step (where the storage may change): the ghosts are chosen again when some particle
  /// has moved by more than a quarter of the margin since they were, so that within the step no particle
  /// can reach half of it. Returns whether the storage changed.
  bool renew(ParticleSet& ps);
  /// Before an evaluation: every ghost takes its owner's values. Throws if a particle has moved by half
  /// the margin since the ghosts were chosen (a step longer than any stable one).
  void refresh(ParticleSet& ps);
  /// Rank 0 receives every owned particle, in the order one rank would hold them (the others: unchanged).
  void gather(const ParticleSet& ps, ParticleSet& whole) const;
  /// This rank's own particles (in key order) and their keys: its part of a checkpoint.
  void owned(const ParticleSet& ps, ParticleSet& mine, std::vector<std::uint64_t>& keys) const;

  // Particles added and removed after a step (inflow, outflow; docs/parallel.md). Every rank makes the same
  // calls in the same order, so the ids, the keys and the effects' own state stay the same on every rank.
  /// Particles appended since the last call (every rank appends the same ones, with the same ids): each
  /// takes the next key, the end of one rank's storage; the rank whose slab holds it owns it, the others
  /// hold it as a ghost until the ghosts are chosen again (settle).
  void adopt(ParticleSet& ps);
  /// Removes the owned particles `remove` marks on each rank and every rank's ghosts of them; their ids are
  /// released in key order on every rank (as one rank releases them in its storage order), the other keys
  /// close up. Collective: every rank calls it, marking its own particles (or none).
  void removeIf(ParticleSet& ps, const std::vector<std::uint8_t>& remove);
  /// After the post-step effects: the ghosts chosen again if particles were added or removed.
  void settle(ParticleSet& ps);
  /// Within the post-step effects, for one that reads its neighbours' state after the step: the ghosts take
  /// their owners' present state (chosen again if particles were added or removed, else refreshed).
  /// Collective.
  void current(ParticleSet& ps);

  /// A value of an owned particle, with its order key; inKeyOrder gives every rank all ranks' entries.
  struct Keyed {
    std::uint64_t key;
    double a, b;
  };
  /// Every rank's entries on every rank, by ascending key: summed in that order, as one rank sums its storage.
  std::vector<Keyed> inKeyOrder(const std::vector<Keyed>& mine) const;
  std::uint64_t key(std::size_t i) const { return key_[i]; }
  /// Ghosts take their owners' v[i] (a per-particle flag an effect computes on owned particles only);
  /// returns whether any ghost's value changed here.
  bool shareFlags(std::vector<std::uint8_t>& v);
  /// The rank whose slab holds x (as of the last sort).
  int ownerAt(double x) const { return ownerOf(bounds_, grid_.cellX(x)); }
  /// Whether this rank holds every particle (owned or ghost) with x in [x0, x1]: the ghosts' reach, less
  /// the motion they allow, around this rank's particles.
  bool holdsAll(double x0, double x1) const { return x0 >= band_[0] && x1 <= band_[1]; }
  const Comm& comm() const { return comm_; }

  std::size_t ownedCount() const { return owned_; }
  long ghostSelections() const { return selections_; }
  /// Particles this rank has sent to their new owners at the sorts.
  long migrated() const { return migrated_; }
  /// Wall time in the decomposition's work (exchanges, waiting for the other ranks included), s.
  double seconds() const { return seconds_; }
  /// Values this rank has sent to the others in the ghosts' refreshes (8 bytes each).
  long valuesSent() const { return valuesSent_; }

 private:
  struct Grid {
    double x0 = 0.0, z0 = 0.0, inv = 0.0, invX = 0.0;  // invX: columns per m (inv but in a periodic x)
    int nx = 1, nz = 1;
    Periodicity period;
    int cellX(double x) const;
    int cellZ(double z) const;
  };
  /// The single-rank sort's grid: the bounding box of every rank's particles (reduced unless `local`); in a
  /// periodic x, the period's columns (CellList::rebuild's grid).
  Grid grid(const ParticleSet& ps, bool local) const;
  /// First column of each rank's slab (size + 1 bounds), by the prefix sum of the particles per column.
  std::vector<int> slabs(const std::vector<long>& perColumn) const;
  int ownerOf(const std::vector<int>& bounds, int column) const;
  void keepOwned(ParticleSet& ps);
  void selectGhosts(ParticleSet& ps);
  /// Reorders ps (and the keys) by ascending key; returns the new index of each old one.
  std::vector<std::uint32_t> orderByKey(ParticleSet& ps);
  /// The largest distance a particle of any rank has moved since the ghosts were chosen, m.
  double drift(const ParticleSet& ps) const;
  /// Whether x, or in a periodic x one of its images x +- period, lies in [lo, hi].
  bool within(double x, double lo, double hi) const;

  const Comm& comm_;
  double edge_, halo_, margin_;
  Periodicity period_;
  std::vector<std::uint64_t> key_;
  std::size_t owned_ = 0;
  std::uint64_t total_ = 0;      // owned particles of all ranks: the next key
  Grid grid_;                    // the last sort's grid and slabs (ownerAt)
  std::vector<int> bounds_{0, 1};
  double band_[2] = {0.0, -1.0};  // holdsAll's interval, m
  bool changed_ = false;          // particles added or removed since the ghosts were chosen
  std::vector<std::vector<std::uint32_t>> send_, recv_;  // per rank: owned rows sent, ghost rows received
  std::vector<double> xSel_, zSel_;                      // positions when the ghosts were chosen
  std::vector<std::vector<double>> out_, in_;            // the refreshes' messages, reused
  long selections_ = 0, migrated_ = 0, valuesSent_ = 0;
  double seconds_ = 0.0;
};

}  // namespace sedsph
