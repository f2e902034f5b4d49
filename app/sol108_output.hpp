#pragma once
// Files of a frequency response run: <stem>.f06 with the DISPLACEMENT, VELOCITY, ACCELERATION and
// SPCFORCES requests of each subcase (velocity i w u, acceleration -w^2 u; (PHASE) prints
// magnitude/phase, (SORT2) one table per point), <stem>.pch with the requests that say (PUNCH)
// (Nastran's punch layout, postproc/punch_writer.hpp; PUNCH without PRINT is not printed), and
// <stem>_frf.csv with the displacement of the points the DISPLACEMENT/VELOCITY/ACCELERATION
// requests select (every residual point when the subcase has none of them):
// subcase,frequency,point,component,real,imag,magnitude,phase_deg.
//
// The writer only needs, per subcase, the complex p-set vectors per frequency: any frequency
// response solution (SOL 108 direct, SOL 111 modal after recovery to the p-set) fills a
// FrequencyResponseSubcase with subcase, frequencies, dofs and u (and s_dofs + spc_forces for
// SPCFORCES; without them the request is skipped) and calls frequency_response_files.
// The displacements also go to <stem>.h5 (NODAL/DISPLACEMENT_CPLX of the MSC Nastran HDF5 schema,
// docs/hdf5_output.md).
#include <functional>
#include <string>

#include "cvm/bulk_parser/deck.hpp"
#include "cvm/postproc/f06_writer.hpp"
#include "output_files.hpp"
#include "sol108.hpp"

namespace cvm::app {

/// Whether the output request `c` (value ALL, NONE or a SET id) selects `point`.
bool request_selects(const bulk::CaseControl& cc, const bulk::CaseCommand& c, int point);
/// Whether `sub` has a DISPLACEMENT, VELOCITY or ACCELERATION request other than NONE.
bool has_response_request(const bulk::CaseControl& cc, const bulk::Subcase& sub);
/// Whether one of those requests of `sub` selects `point` (the points the CSV, the .h5 and the
/// recovery inside parts follow).
bool response_point_requested(const bulk::CaseControl& cc, const bulk::Subcase& sub, int point);

/// `before_vectors`, when set, prints subcase tables ahead of its vectors (SOL 111's real modes).
using SubcasePrologue = std::function<void(postproc::F06Writer&, std::size_t subcase_index)>;
OutputFiles frequency_response_files(const bulk::Deck& deck, const FrequencyResponseOutcome& outcome,
                                     const std::string& stem, const SubcasePrologue& before_vectors = {});

/// `cvm run` of SOL 108: solve, write into `out_dir`, print a summary; the exit code.
int run_direct_frequency_response(const std::string& deck_path, const std::string& out_dir,
                                  const bulk::Deck& deck, const Sol103Options& options = {});

}  // namespace cvm::app
