#include "parallel/decomposition.hpp"
// What the effects and the output exchange through the decomposition: the gathered frame and a rank's part
// of a checkpoint, the particles added and removed after a step, sums in one rank's order, shared flags.

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "parallel/particle_records.hpp"
#include "core/stopwatch.hpp"

namespace sedsph {

void Decomposition::gather(const ParticleSet& ps, ParticleSet& whole) const {
  std::vector<double> mine;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!ps.isGhost(i)) packRecord(ps, i, key_[i], mine);
  const auto all = comm_.gather(mine);
  if (!comm_.root()) return;
  whole.extra = ps.extra;
  whole.ghost.clear();
  whole.freeIds = ps.freeIds;
  whole.nextId = ps.nextId;
  const std::size_t width = recordWidth(ps);
  std::size_t total = 0;
  for (const auto& buf : all) total += buf.size() / width;
  whole.resize(total);
  std::vector<std::uint64_t> keys(total);
  std::size_t i = 0;
  for (const auto& buf : all)
    for (std::size_t at = 0; at < buf.size(); at += width, ++i) keys[i] = unpackRecord(whole, i, buf.data() + at);
  std::vector<std::uint32_t> order(total);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  for (std::size_t k = 0; k < total; ++k)
    if (keys[order[k]] != k) throw std::logic_error("decomposition: the gathered order keys are not 0..n-1");
  whole.permute(order);
}

void Decomposition::adopt(ParticleSet& ps) {
  if (ps.ghost.size() < ps.size()) ps.ghost.resize(ps.size(), 0);
  for (std::size_t i = key_.size(); i < ps.size(); ++i) {
    key_.push_back(total_++);
    const bool mine = ownerAt(ps.x[i]) == comm_.rank();
    ps.ghost[i] = mine ? 0 : 1;
    owned_ += mine ? 1 : 0;
    changed_ = true;
  }
}

void Decomposition::removeIf(ParticleSet& ps, const std::vector<std::uint8_t>& remove) {
  const Stopwatch watch(seconds_);
  adopt(ps);
  std::vector<Keyed> mine;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (remove[i] && !ps.isGhost(i)) mine.push_back({key_[i], static_cast<double>(ps.id[i]), 0.0});
  const std::vector<Keyed> gone = inKeyOrder(mine);
  if (gone.empty()) return;
  std::vector<std::uint64_t> keys(gone.size());
  for (std::size_t k = 0; k < gone.size(); ++k) keys[k] = gone[k].key;
  std::vector<std::uint8_t> drop(ps.size(), 0);
  std::vector<std::uint64_t> kept;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto at = std::lower_bound(keys.begin(), keys.end(), key_[i]);
    drop[i] = at != keys.end() && *at == key_[i];
    if (!drop[i]) kept.push_back(key_[i] - static_cast<std::uint64_t>(at - keys.begin()));  // the keys close up
  }
  std::vector<std::uint32_t> freed = ps.freeIds;
  ps.removeIf(drop);
  for (const Keyed& g : gone) freed.push_back(static_cast<std::uint32_t>(g.a));  // one rank's order
  ps.freeIds = std::move(freed);
  key_ = std::move(kept);
  total_ -= gone.size();
  owned_ = static_cast<std::size_t>(std::count(ps.ghost.begin(), ps.ghost.end(), std::uint8_t{0}));
  changed_ = true;
}

void Decomposition::settle(ParticleSet& ps) {
  adopt(ps);
  if (changed_) {
    const Stopwatch watch(seconds_);
    selectGhosts(ps);
  }
}

void Decomposition::current(ParticleSet& ps) {
  adopt(ps);
  if (changed_) return settle(ps);
  refresh(ps);
}

std::vector<Decomposition::Keyed> Decomposition::inKeyOrder(const std::vector<Keyed>& mine) const {
  std::vector<double> packed;
  for (const Keyed& e : mine) packed.insert(packed.end(), {static_cast<double>(e.key), e.a, e.b});
  const std::vector<std::vector<double>> all =
      comm_.exchange(std::vector<std::vector<double>>(static_cast<std::size_t>(comm_.size()), packed));
  std::vector<Keyed> out;
  for (const auto& buf : all)
    for (std::size_t at = 0; at + 2 < buf.size(); at += 3) out.push_back({static_cast<std::uint64_t>(buf[at]), buf[at + 1], buf[at + 2]});
  std::sort(out.begin(), out.end(), [](const Keyed& l, const Keyed& r) { return l.key < r.key; });
  return out;
}

bool Decomposition::shareFlags(std::vector<std::uint8_t>& v) {
  const Stopwatch watch(seconds_);
  std::vector<std::vector<double>> out(send_.size());
  for (std::size_t q = 0; q < send_.size(); ++q)
    for (std::uint32_t i : send_[q]) out[q].push_back(v[i]);
  const auto in = comm_.exchange(out);
  bool changed = false;
  for (std::size_t q = 0; q < recv_.size(); ++q) {
    if (static_cast<int>(q) == comm_.rank()) continue;
    if (in[q].size() != recv_[q].size()) throw std::logic_error("decomposition: flag message of the wrong size");
    for (std::size_t g = 0; g < recv_[q].size(); ++g) {
      const auto value = static_cast<std::uint8_t>(in[q][g]);
      changed = changed || v[recv_[q][g]] != value;
      v[recv_[q][g]] = value;
    }
  }
  return changed;
}

void Decomposition::owned(const ParticleSet& ps, ParticleSet& mine, std::vector<std::uint64_t>& keys) const {
  std::vector<double> records;
  keys.clear();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!ps.isGhost(i)) packRecord(ps, i, key_[i], records), keys.push_back(key_[i]);
  mine.extra = ps.extra;
  mine.ghost.clear();
  mine.freeIds = ps.freeIds;
  mine.nextId = ps.nextId;
  mine.resize(keys.size());
  const std::size_t width = recordWidth(ps);
  for (std::size_t k = 0; k < keys.size(); ++k) unpackRecord(mine, k, records.data() + k * width);
}

}  // namespace sedsph
