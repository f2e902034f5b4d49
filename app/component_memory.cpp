#include "component_memory.hpp"

namespace cvm::app {

RememberedComponent* ComponentMemory::find(int seid, const std::string& options_text, const bulk::BulkData& bulk) {
  for (const auto& e : entries_)
    if (e->seid == seid && e->options_text == options_text && e->bulk == bulk) {
      ++e->uses;
      return e.get();
    }
  return nullptr;
}

RememberedComponent& ComponentMemory::add(RememberedComponent entry) {
  entries_.push_back(std::make_unique<RememberedComponent>(std::move(entry)));
  return *entries_.back();
}

}  // namespace cvm::app
