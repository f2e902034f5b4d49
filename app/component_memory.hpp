#pragma once
// The in-memory layer in front of the reduction cache (component_cache.hpp), for processes that
// solve many variants of one deck (`cvm study run`, docs/studies.md): a part superelement whose
// inputs did not change is neither reduced again nor read again from its .cvmse file.
// An entry is found by the part's seid, its options text (part_plan.hpp: everything outside the
// part's bulk data that changes the reduction) and its bulk data compared card by card, which
// is the content the hash stands for, without formatting and hashing the cards each variant.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cvm/bulk_parser/bulk_data.hpp"
#include "cvm/superelements/reduced_component.hpp"
#include "sol103.hpp"

namespace cvm::app {

struct RememberedComponent {
  int seid = 0;
  std::string options_text;
  bulk::BulkData bulk;  ///< the part's bulk data the reduction was made from
  se::ReducedComponent component;  ///< content_hash is the part's hash
  std::optional<SubcaseModes> fixed_interface;
  std::vector<std::string> notes;
  std::filesystem::path cache_file;
  bool from_disk = false;  ///< read from the disk cache the first time (else reduced)
  double seconds = 0.0;    ///< reduction or read time, the first time
  int uses = 0;            ///< variants that took it from memory
};

class ComponentMemory {
 public:
  /// When set, the interior recovery rows a variant receives are cut to these points (the
  /// responses' points): recovering every point of a DISPLACEMENT = ALL part subcase at every
  /// frequency is most of a variant's time otherwise. The content hash, and so the disk cache
  /// entry, is the full one.
  std::optional<std::vector<int>> keep_recovery_points;
  /// `c` with its recovery rows cut to keep_recovery_points (unchanged when unset).
  void trim(se::ReducedComponent& c) const;
  /// The entry of this part content, or nullptr (counts a use when found).
  RememberedComponent* find(int seid, const std::string& options_text, const bulk::BulkData& bulk);
  RememberedComponent& add(RememberedComponent entry);
  [[nodiscard]] const std::vector<std::unique_ptr<RememberedComponent>>& entries() const { return entries_; }

 private:
  std::vector<std::unique_ptr<RememberedComponent>> entries_;
};

}  // namespace cvm::app
