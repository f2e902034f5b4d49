#include "cvm/bulk_parser/card_registry.hpp"

#include <algorithm>

#include "cards/family_registration.hpp"

namespace cvm::bulk {

void CardRegistry::add(std::string_view name, ReadFn read, std::string_view family) {
  table_[name] = Entry{name, read, family};
}

const CardRegistry::Entry* CardRegistry::find(std::string_view name) const {
  const auto it = table_.find(name);
  return it == table_.end() ? nullptr : &it->second;
}

std::vector<CardRegistry::Entry> CardRegistry::entries() const {
  std::vector<Entry> out;
  out.reserve(table_.size());
  for (const auto& [name, e] : table_) out.push_back(e);
  std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) { return a.name < b.name; });
  return out;
}

const CardRegistry& CardRegistry::standard() {
  static const CardRegistry registry = [] {
    CardRegistry r;
    register_geometry_cards(r);
    register_parameter_cards(r);
    register_element_cards(r);
    register_property_cards(r);
    register_material_cards(r);
    register_constraint_cards(r);
    register_superelement_cards(r);
    register_dynamics_cards(r);
    register_load_cards(r);
    register_vehicle_cards(r);
    register_random_cards(r);
    register_rotor_cards(r);
    return r;
  }();
  return registry;
}

}  // namespace cvm::bulk
