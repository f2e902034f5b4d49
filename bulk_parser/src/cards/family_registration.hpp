#pragma once
// One registration function per card family; card_registry.cpp calls them all.
#include "cvm/bulk_parser/card_registry.hpp"

namespace cvm::bulk {
void register_geometry_cards(CardRegistry& r);
void register_parameter_cards(CardRegistry& r);
void register_element_cards(CardRegistry& r);
void register_property_cards(CardRegistry& r);
void register_material_cards(CardRegistry& r);
void register_constraint_cards(CardRegistry& r);
void register_superelement_cards(CardRegistry& r);
void register_dynamics_cards(CardRegistry& r);
void register_load_cards(CardRegistry& r);
void register_vehicle_cards(CardRegistry& r);
void register_random_cards(CardRegistry& r);
void register_rotor_cards(CardRegistry& r);
}  // namespace cvm::bulk
