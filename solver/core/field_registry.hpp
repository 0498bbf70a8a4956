#pragma once
// Per-particle arrays owned by effects ("mu_eff", "nu_t", "yielded", ...), registered by name so that
// sorting, recycling, output and checkpoints handle them without knowing which effect made them.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sedsph {

enum class FieldType : std::uint8_t { Real, Flag };  // Flag: 0/1 values, written as Int32
/// State: a value a particle carries from one evaluation to the next. Evaluated: computed in every
/// evaluation before anything reads it (or only for the frames), for ghosts too, so that on several ranks
/// the ghosts' refresh need not send it (docs/parallel.md).
enum class FieldUse : std::uint8_t { State, Evaluated };

/// Fields one effect writes and others read, by the names they are registered (and written) under.
namespace fields {
/// The no-slip ghost velocity of wall and dummy particles (wall_boundary; Adami et al. 2012 eqs 22-23), m/s:
/// read by the viscous term and the velocity gradient.
inline constexpr const char* kWallVx = "wall_vx";
inline constexpr const char* kWallVz = "wall_vz";
}  // namespace fields

class FieldRegistry {
 public:
  struct Field {
    std::string name;
    std::string unit;
    FieldType type = FieldType::Real;
    std::vector<double> values;
    FieldUse use = FieldUse::State;
  };

  /// Adds (or returns the existing) field of this name, sized to the current particle count.
  std::vector<double>& add(const std::string& name, const std::string& unit,
                           FieldType type = FieldType::Real, FieldUse use = FieldUse::State);
  std::vector<double>* find(const std::string& name);
  const std::vector<double>* find(const std::string& name) const;
  const Field* field(const std::string& name) const;

  const std::vector<Field>& fields() const { return fields_; }
  std::vector<Field>& fields() { return fields_; }

  void resize(std::size_t n);
  /// out[k] = in[order[k]] for every field (order may be shorter: particles removed).
  void permute(std::span<const std::uint32_t> order);

 private:
  std::vector<Field> fields_;
  std::size_t size_ = 0;
};

}  // namespace sedsph
