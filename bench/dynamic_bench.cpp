// Dynamic-solution benchmarks of issue 6 on the generated plate (dynamic_plate_deck.hpp).
// BM_DirectFrf/nx/nfreq: SOL 108, app::solve_direct_frequency_response on the read deck (its
//   assembly, d-set reduction, one UMFPACK symbolic analysis (app::ComplexSparseLu) and nfreq
//   numeric factorizations + solves; Eigen::SparseLU before 2026-12-15).
//   The sweep cost per frequency is the difference of two nfreq values.
// BM_DirectFactor/nx/solver: one factorization of the SOL 108 dynamic stiffness
//   A = K + i K4 - w^2 M + i w B at 20 Hz (built as sol108.cpp builds it): solver 0 the
//   Eigen::SparseLU of sol108.cpp (COLAMD), solver 1 UMFPACK (umfpack_zi, default control:
//   AMD/COLAMD ordering, BLAS-3 frontal matrices), with a second numeric factorization at 21 Hz on
//   the same symbolic analysis (what a sweep would repeat); solver 2 MUMPS complex symmetric
//   LDL^T (SYM = 2; A = A^T here), solver 3 MUMPS LU (SYM = 0), when zmumps_seq is found,
//   solver 4 app::ComplexSparseLu (sol108.cpp's UMFPACK zl: analysis + factorization at 20 Hz,
//   then the numeric-only refactorization at 21 Hz that each sweep frequency costs). Each with
//   the backward error of one solve.
// BM_DirectSweepUmfpack/nx/nfreq: sol108.cpp's frequency loop with UMFPACK (not its assembly).
// BM_ModalFrf/nx/modes/nfreq: SOL 111, app::solve_modal_frequency_response (real modes of the
//   plate, EIGRL ND = modes, h-set projection, the frequency loop with the CDAMP2 making B_hh full).
// BM_ComplexDirectPlate/nx/nev: SOL 107's solver, modal::solve_quadratic_direct on the plate's
//   d-set K + i K4, M, B (ARPACK shift-invert, UMFPACK LU of Q(sigma)), nev roots nearest
//   sigma = 30i rad/s (the first plate modes are ~5 Hz).
// Every case runs once (Iterations(1)); the deck is generated and read outside the timed region.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <umfpack.h>

#include <Eigen/SparseLU>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <numbers>

#include "cvm/bulk_parser/cross_reference.hpp"
#include "cvm/bulk_parser/deck.hpp"
#include "cvm/modal/complex_modes.hpp"
#include "cvm/superelements/assembler.hpp"
#include "cvm/superelements/dynamic_matrices.hpp"
#include "dynamic_plate_deck.hpp"
#ifdef CVM_BENCH_ZMUMPS
#include "zmumps_factor.hpp"
#endif
#include "complex_sparse_lu.hpp"
#include "sol108.hpp"
#include "sol111.hpp"

namespace {

using Cplx = std::complex<double>;
using Sparse = Eigen::SparseMatrix<Cplx>;
using Clock = std::chrono::steady_clock;

/// Wall and thread-CPU seconds of one phase (the machine is shared: CPU is the fairer figure).
struct Stopwatch {
  Clock::time_point wall0 = Clock::now();
  double cpu0 = thread_cpu();
  static double thread_cpu() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  void stop(double& wall, double& cpu) const {
    wall = std::chrono::duration<double>(Clock::now() - wall0).count();
    cpu = thread_cpu() - cpu0;
  }
};

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

cvm::bulk::Deck read_plate(const cvm::bench::DynamicPlate& p, benchmark::State& state) {
  cvm::bulk::ReadResult r = cvm::bulk::read_deck_text("plate.bdf", cvm::bench::dynamic_plate_deck(p), ".");
  if (!r.diagnostics.has_errors()) cvm::bulk::cross_reference_deck(r.deck, r.diagnostics);
  for (const auto& d : r.diagnostics.diagnostics())
    if (d.severity == cvm::bulk::Severity::Error) {
      state.SkipWithError(cvm::bulk::format_diagnostic(d).c_str());
      break;
    }
  return std::move(r.deck);
}

/// The d-set matrices of the plate, by the calls sol108.cpp makes (SPC = 1, no MPC, AUTOSPC).
cvm::se::DirectMatrices plate_d_set(const cvm::bulk::Deck& deck, benchmark::State& state) {
  cvm::bulk::DiagnosticSink sink;
  const cvm::bulk::Subcase& sub = *deck.case_control.effective_subcases().front();
  const auto model = cvm::se::assemble_model(deck, deck.bulk, cvm::se::assembly_options(deck, deck.bulk, 1, 0), sink);
  const auto selection = cvm::se::dynamic_selection(deck.case_control, sub, sink);
  const auto p = cvm::se::assemble_dynamic_matrices(deck, deck.bulk, model, selection, sink);
  cvm::se::DirectMatrices d = cvm::se::reduce_to_d(p, model, true);
  if (sink.has_errors() || !d.ok()) state.SkipWithError("the plate deck does not assemble");
  return d;
}

Sparse dynamic_stiffness(const cvm::se::DirectMatrices& d, double f) {
  const double w = 2.0 * std::numbers::pi * f;
  Sparse a = d.K + Cplx(0.0, 1.0) * d.K4 - (w * w) * d.M + Cplx(0.0, w) * d.B;
  a.makeCompressed();
  return a;
}

void BM_DirectFrf(benchmark::State& state) {
  cvm::bench::DynamicPlate p;
  p.nx = static_cast<int>(state.range(0));
  p.frequencies = static_cast<int>(state.range(1));
  const cvm::bulk::Deck deck = read_plate(p, state);
  cvm::app::FrequencyResponseOutcome out;
  for (auto _ : state) out = cvm::app::solve_direct_frequency_response(deck);
  if (!out.ok()) return state.SkipWithError(out.errors.front().c_str());
  if (out.subcases.empty()) return;  // skipped (the deck did not read)
  state.counters["d_dofs"] = out.subcases.front().d_size;
  state.counters["freqs"] = static_cast<double>(out.subcases.front().u.size());
  state.counters["peak_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_DirectFrf)->ArgNames({"nx", "nfreq"})->Unit(benchmark::kSecond)->Iterations(1)
    ->Args({130, 1})->Args({130, 5})->Args({130, 20})->Args({130, 100})->Args({130, 200})->Args({60, 1})->Args({60, 20})
    ->Args({60, 200});

void BM_DirectFactor(benchmark::State& state) {
  cvm::bench::DynamicPlate p;
  p.nx = static_cast<int>(state.range(0));
  const cvm::bulk::Deck deck = read_plate(p, state);
  const cvm::se::DirectMatrices d = plate_d_set(deck, state);
  const Sparse a = dynamic_stiffness(d, 20.0), a2 = dynamic_stiffness(d, 21.0);
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(a.rows()), x;
  b(a.rows() - 3) = 1.0;  // a vertical force at the last grid, as the DAREA
  // Phase times, wall and CPU: analysis, factorization, refactorization (UMFPACK), one solve.
  double analyze = 0.0, factor = 0.0, refactor = 0.0, solve = 0.0, fill = 0.0;
  double analyze_cpu = 0.0, factor_cpu = 0.0, refactor_cpu = 0.0, solve_cpu = 0.0;
  for (auto _ : state) {
    if (state.range(1) == 4) {
      const cvm::app::KeepFreedMemory keep;  // as sol108.cpp's sweep: the refactorization reuses the memory
      cvm::app::ComplexSparseLu lu;
      Stopwatch t;
      if (lu.factorize(a) != cvm::app::ComplexSparseLu::Status::Ok) return state.SkipWithError(lu.message().c_str());
      t.stop(factor, factor_cpu);  // analysis + numeric factorization
      t = Stopwatch();
      lu.solve(b, x);
      t.stop(solve, solve_cpu);
      t = Stopwatch();  // the next frequency: the kept analysis, a numeric factorization only
      if (lu.factorize(a2) != cvm::app::ComplexSparseLu::Status::Ok) return state.SkipWithError(lu.message().c_str());
      t.stop(refactor, refactor_cpu);
      state.counters["analyses"] = lu.analyses();
    } else if (state.range(1) >= 2) {
#ifdef CVM_BENCH_ZMUMPS
      const auto run = cvm::bench::zmumps_solve<Stopwatch>(a, state.range(1) == 2 ? 2 : 0, b, x);
      if (!run.error.empty()) return state.SkipWithError(run.error.c_str());
      analyze = run.analyze, analyze_cpu = run.analyze_cpu, factor = run.factor, factor_cpu = run.factor_cpu;
      solve = run.solve, solve_cpu = run.solve_cpu, fill = run.factor_entries;
      state.counters["ordering"] = run.ordering;
#else
      return state.SkipWithError("built without zmumps_seq");
#endif
    } else if (state.range(1) == 0) {
      Eigen::SparseLU<Sparse> lu;
      Stopwatch t;
      lu.analyzePattern(a);
      t.stop(analyze, analyze_cpu);
      t = Stopwatch();
      lu.factorize(a);
      t.stop(factor, factor_cpu);
      if (lu.info() != Eigen::Success) return state.SkipWithError("SparseLU failed");
      t = Stopwatch();
      x = lu.solve(b);
      t.stop(solve, solve_cpu);
      fill = static_cast<double>(lu.nnzL() + lu.nnzU());
    } else {
      double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
      umfpack_zi_defaults(control);
      const int n = static_cast<int>(a.rows());
      const auto values = [](const Sparse& m) { return reinterpret_cast<const double*>(m.valuePtr()); };
      void *symbolic = nullptr, *numeric = nullptr;
      Stopwatch t;
      int status = umfpack_zi_symbolic(n, n, a.outerIndexPtr(), a.innerIndexPtr(), values(a), nullptr, &symbolic,
                                       control, info);
      t.stop(analyze, analyze_cpu);
      if (status != UMFPACK_OK) return state.SkipWithError("umfpack_zi_symbolic failed");
      t = Stopwatch();
      status = umfpack_zi_numeric(a.outerIndexPtr(), a.innerIndexPtr(), values(a), nullptr, symbolic, &numeric,
                                  control, info);
      t.stop(factor, factor_cpu);
      if (status != UMFPACK_OK) return state.SkipWithError("umfpack_zi_numeric failed");
      fill = info[UMFPACK_LNZ] + info[UMFPACK_UNZ];
      x.resize(n);
      t = Stopwatch();
      umfpack_zi_solve(UMFPACK_A, a.outerIndexPtr(), a.innerIndexPtr(), values(a), nullptr,
                       reinterpret_cast<double*>(x.data()), nullptr, reinterpret_cast<const double*>(b.data()),
                       nullptr, numeric, control, info);
      t.stop(solve, solve_cpu);
      umfpack_zi_free_numeric(&numeric);
      t = Stopwatch();  // the next frequency: same pattern, new values, the symbolic kept
      status = umfpack_zi_numeric(a2.outerIndexPtr(), a2.innerIndexPtr(), values(a2), nullptr, symbolic, &numeric,
                                  control, info);
      t.stop(refactor, refactor_cpu);
      if (status != UMFPACK_OK) return state.SkipWithError("umfpack_zi_numeric (21 Hz) failed");
      umfpack_zi_free_numeric(&numeric);
      umfpack_zi_free_symbolic(&symbolic);
    }
  }
  state.counters["d_dofs"] = static_cast<double>(a.rows());
  state.counters["nnz_A"] = static_cast<double>(a.nonZeros());
  state.counters["nnz_LU"] = fill;
  state.counters["analyze_s"] = analyze;
  state.counters["factor_s"] = factor;
  state.counters["refactor_s"] = refactor;
  state.counters["solve_s"] = solve;
  state.counters["analyze_cpu"] = analyze_cpu;
  state.counters["factor_cpu"] = factor_cpu;
  state.counters["refactor_cpu"] = refactor_cpu;
  state.counters["solve_cpu"] = solve_cpu;
  // Normwise backward error of the solve (||A||_F for ||A||): the 6-DOF plate's K is badly scaled
  // (rotations against translations), so ||A x - b|| / ||b|| alone says little.
  state.counters["backward_err"] = (a * x - b).norm() / (a.norm() * x.norm() + b.norm());
  state.counters["peak_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_DirectFactor)->ArgNames({"nx", "solver"})->Unit(benchmark::kSecond)->Iterations(1)
    ->ArgsProduct({{130, 60}, {0, 1, 2, 3, 4}});

/// The SOL 108 sweep of sol108.cpp with UMFPACK in place of Eigen::SparseLU: one symbolic analysis,
/// then per frequency A(w) built as sol108.cpp builds it, a numeric factorization and a solve. The
/// d-set assembly is outside the timed region (it is in BM_DirectFrf).
void BM_DirectSweepUmfpack(benchmark::State& state) {
  cvm::bench::DynamicPlate p;
  p.nx = static_cast<int>(state.range(0));
  const int nfreq = static_cast<int>(state.range(1));
  const cvm::bulk::Deck deck = read_plate(p, state);
  const cvm::se::DirectMatrices d = plate_d_set(deck, state);
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(d.K.rows()), x(d.K.rows());
  b(b.size() - 3) = 1.0;
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_zi_defaults(control);
  const auto values = [](const Sparse& m) { return reinterpret_cast<const double*>(m.valuePtr()); };
  double worst = 0.0;
  for (auto _ : state) {
    void* symbolic = nullptr;
    for (int k = 0; k < nfreq; ++k) {
      const Sparse a = dynamic_stiffness(d, 1.0 + 0.2 * k);
      const int n = static_cast<int>(a.rows());
      if (!symbolic &&
          umfpack_zi_symbolic(n, n, a.outerIndexPtr(), a.innerIndexPtr(), values(a), nullptr, &symbolic, control,
                              info) != UMFPACK_OK)
        return state.SkipWithError("umfpack_zi_symbolic failed");
      void* numeric = nullptr;
      if (umfpack_zi_numeric(a.outerIndexPtr(), a.innerIndexPtr(), values(a), nullptr, symbolic, &numeric, control,
                             info) != UMFPACK_OK)
        return state.SkipWithError("umfpack_zi_numeric failed");
      umfpack_zi_solve(UMFPACK_A, a.outerIndexPtr(), a.innerIndexPtr(), values(a), nullptr,
                       reinterpret_cast<double*>(x.data()), nullptr, reinterpret_cast<const double*>(b.data()),
                       nullptr, numeric, control, info);
      umfpack_zi_free_numeric(&numeric);
      worst = std::max(worst, (a * x - b).norm() / (a.norm() * x.norm() + b.norm()));
    }
    umfpack_zi_free_symbolic(&symbolic);
  }
  state.counters["d_dofs"] = static_cast<double>(d.K.rows());
  state.counters["freqs"] = nfreq;
  state.counters["backward_err"] = worst;
  state.counters["peak_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_DirectSweepUmfpack)->ArgNames({"nx", "nfreq"})->Unit(benchmark::kSecond)->Iterations(1)
    ->Args({130, 20})->Args({60, 200});

void BM_ModalFrf(benchmark::State& state) {
  cvm::bench::DynamicPlate p;
  p.sol = 111;
  p.nx = static_cast<int>(state.range(0));
  p.modes = static_cast<int>(state.range(1));
  p.frequencies = static_cast<int>(state.range(2));
  const cvm::bulk::Deck deck = read_plate(p, state);
  cvm::app::ModalFrequencyResponseOutcome out;
  for (auto _ : state) out = cvm::app::solve_modal_frequency_response(deck);
  if (!out.ok()) return state.SkipWithError(out.frf.errors.front().c_str());
  if (out.frf.subcases.empty()) return;
  state.counters["d_dofs"] = out.frf.subcases.front().d_size;
  state.counters["h_size"] = out.bases.front().h_size;
  state.counters["coupled"] = out.bases.front().uncoupled ? 0 : 1;
  state.counters["freqs"] = static_cast<double>(out.frf.subcases.front().u.size());
  state.counters["peak_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_ModalFrf)->ArgNames({"nx", "modes", "nfreq"})->Unit(benchmark::kSecond)->Iterations(1)
    ->Args({60, 500, 1})->Args({60, 500, 1000})->Args({130, 500, 1})->Args({130, 500, 1000});

void BM_ComplexDirectPlate(benchmark::State& state) {
  cvm::bench::DynamicPlate p;
  p.sol = 107;
  p.nx = static_cast<int>(state.range(0));
  const cvm::bulk::Deck deck = read_plate(p, state);
  const cvm::se::DirectMatrices d = plate_d_set(deck, state);
  const Sparse k = d.K + Cplx(0.0, 1.0) * d.K4;  // as sol107.cpp
  const int nev = static_cast<int>(state.range(1));
  cvm::modal::ComplexModes modes;
  for (auto _ : state) modes = cvm::modal::solve_quadratic_direct(d.M, d.B, k, Cplx(0.0, 30.0), nev, {});
  const cvm::modal::ComplexEigenSummary& s = modes.summary;
  if (!s.ok()) return state.SkipWithError(s.brief_report().c_str());
  state.counters["d_dofs"] = static_cast<double>(k.rows());
  state.counters["roots"] = static_cast<double>(modes.size());
  state.counters["factor_s"] = s.time_factorization;
  state.counters["arnoldi_s"] = s.time_eigen;
  state.counters["ops"] = s.num_operations;
  state.counters["backward_err"] = s.max_backward_error;
  state.counters["f_min_Hz"] = modes.size() > 0 ? modes.frequencies_hz().minCoeff() : 0.0;
  state.counters["f_max_Hz"] = modes.size() > 0 ? modes.frequencies_hz().maxCoeff() : 0.0;
  state.counters["peak_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_ComplexDirectPlate)->ArgNames({"nx", "nev"})->Unit(benchmark::kSecond)->Iterations(1)
    ->Args({60, 20})->Args({130, 20});

}  // namespace

BENCHMARK_MAIN();
