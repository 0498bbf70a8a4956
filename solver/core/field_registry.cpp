#include "core/field_registry.hpp"

#include "core/permute.hpp"

namespace sedsph {

std::vector<double>& FieldRegistry::add(const std::string& name, const std::string& unit,
                                        FieldType type, FieldUse use) {
  for (auto& f : fields_)
    if (f.name == name) return f.values;
  fields_.push_back(Field{name, unit, type, std::vector<double>(size_, 0.0), use});
  return fields_.back().values;
}

std::vector<double>* FieldRegistry::find(const std::string& name) {
  for (auto& f : fields_)
    if (f.name == name) return &f.values;
  return nullptr;
}

const std::vector<double>* FieldRegistry::find(const std::string& name) const {
  for (const auto& f : fields_)
    if (f.name == name) return &f.values;
  return nullptr;
}

const FieldRegistry::Field* FieldRegistry::field(const std::string& name) const {
  for (const auto& f : fields_)
    if (f.name == name) return &f;
  return nullptr;
}

void FieldRegistry::resize(std::size_t n) {
  size_ = n;
  for (auto& f : fields_) f.values.resize(n, 0.0);
}

void FieldRegistry::permute(std::span<const std::uint32_t> order) {
  size_ = order.size();
  std::vector<double> scratch;
  for (auto& f : fields_) applyPermutation(f.values, order, scratch);
}

}  // namespace sedsph
