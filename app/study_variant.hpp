#pragma once
// One variant of a study, solved in process (`cvm study run`, docs/studies.md): the deck's
// solution sequence without any output file, then the study's responses from its results.
#include <optional>
#include <string>
#include <vector>

#include "cvm/bulk_parser/deck.hpp"
#include "cvm/studies/study_spec.hpp"
#include "sol103.hpp"

namespace cvm::app {

/// What responses of one kind need from the deck's solution: SOL 108/111 (FRF), SOL 107/110 at
/// one speed (tracked mode), SOL 107/110 with SPEED(LIST) (minimum damping), SOL 101 (static).
/// The empty string when `sol` (and the sweep setting) can evaluate `r`, else why not.
std::string response_solution_error(const studies::Response& r, int sol, bool speed_sweep);

/// The tracked-mode references of the responses: the frequency of the root chosen at the first
/// variant (index 0), so later rows take the root nearest to it (see docs/studies.md).
struct ModeReferences {
  std::vector<std::optional<double>> hz;  ///< per response; set for mode_frequency/mode_damping
};

struct VariantResult {
  bool ok = false;
  std::string error;
  std::vector<double> responses;  ///< NaN where a response could not be evaluated
  std::vector<double> tracked_hz;  ///< per response: the frequency of the tracked root (NaN: none)
};

/// Solves `deck` (a variant, overrides applied) and evaluates `responses`. Never throws: solver
/// failures (singular model, no convergence) become `error`. `refs` fixes the tracked roots.
VariantResult solve_variant(const bulk::Deck& deck, const std::vector<studies::Response>& responses,
                            const Sol103Options& options, const ModeReferences& refs);

/// The roots variant 0 chose (its tracked_hz), as the references of the other variants.
ModeReferences mode_references(const VariantResult& first);

}  // namespace cvm::app
