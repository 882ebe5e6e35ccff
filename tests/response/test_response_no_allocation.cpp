// "No allocation per sea state", enforced. This executable replaces the global operator new and
// the C allocation functions (Eigen's dynamic matrices allocate with std::malloc, not new; glibc's
// __libc_* entry points do the work) and counts every heap allocation while a flag is set. The
// per-sea-state hot loop of a batch (response spectra into a caller-owned SpectrumWorkspace,
// spectral moments per quantity, eq. 6.3-6.5 statistics; response/response.hpp) and the batch fast
// path's statistics of a case (batch/batch.hpp, with slow drift and element-law maxima) must add
// zero allocations after one warm-up call.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>
#include <new>
#include <vector>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
inline void count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) noexcept {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) noexcept {
  count();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) noexcept {
  count();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) noexcept {
  count();
  *out = __libc_memalign(alignment, n);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) noexcept { __libc_free(p); }
}

void* operator new(std::size_t n) {
  if (void* p = malloc(n == 0 ? 1 : n)) return p;  // counted in malloc
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = aligned_alloc(static_cast<std::size_t>(a), n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, std::size_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t) noexcept { free(p); }
void operator delete(void* p, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { free(p); }

#include "moorspec/batch/session.hpp"
#include "moorspec/response/response.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::response;

namespace {

// Heap allocations (new in any form, malloc, calloc, realloc, aligned) made inside f.
template <typename F>
long allocations_in(F&& f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load();
}

// A transfer table with made-up but smooth values: the loop's cost and allocations do not depend
// on the numbers. 3 quantities, 200 frequencies, 12 headings closing the circle.
TransferTable synthetic_table() {
  TransferTable t;
  const Eigen::Index nf = 200, nh = 12, nq = 3;
  t.omega_rad_s = Eigen::VectorXd::LinSpaced(nf, 0.2, 2.0);
  for (Eigen::Index h = 0; h < nh; ++h) t.heading_rad.push_back(2 * units::pi * static_cast<double>(h) / nh);
  t.periodic = true;
  t.output.resize(nq, nf * nh);
  for (Eigen::Index q = 0; q < nq; ++q)
    for (Eigen::Index c = 0; c < nf * nh; ++c) t.output(q, c) = Complex(1.0 + 0.1 * q, 0.01 * static_cast<double>(c % 17));
  return t;
}

}  // namespace

TEST_CASE("the per-sea-state loop (spectra, moments, statistics) allocates nothing after warm-up", "[response][alloc]") {
  const TransferTable table = synthetic_table();
  const waves::DirectionalSeaState sea = waves::sea_state_from_parameters(1.0, 12.0, 3.3, 200.0, "cos2s:10:9");
  SpectrumWorkspace ws;
  const StatisticsOptions options;
  double checksum = 0.0;
  auto one_sea_state = [&] {
    response_spectra(table, sea, ws);
    for (Eigen::Index q = 0; q < ws.spectra.rows(); ++q) {
      const statistics::SpectralMoments m = row_moments(table.omega_rad_s, ws.spectra, q);
      checksum += quantity_statistics(m, 0.0, options).max_duration;
    }
  };
  one_sea_state();  // warm-up: sizes the workspace, builds the eq. 6.3 maxima table once
  REQUIRE(ws.spectra.rows() == 3);
  REQUIRE(ws.spectra.cols() == 200);
  const long n = allocations_in([&] {
    for (int i = 0; i < 1000; ++i) one_sea_state();
  });
  CHECK(n == 0);
  CHECK(std::isfinite(checksum));
  CHECK(checksum > 0);
}

TEST_CASE("the batch fast path's statistics of a sea state allocate nothing after warm-up", "[batch][alloc]") {
  // BatchRunner::statistics: JONSWAP on the condition's grid, spreading weights, the moments of
  // every quantity and element coordinate, Newman slow drift and the linearised mean drift, the
  // eq. 6.3-6.5 statistics and the element-law maxima (tabulated line laws, the Gumbel rule) into
  // the caller's CaseWorkspace (docs/batch.md). The outcome (measures, criteria: strings) is
  // output and allocates; the statistics must not.
  std::vector<batch::SeaCase> cases;
  for (int i = 0; i < 6; ++i) {
    batch::SeaCase c;
    c.row = i + 1;
    c.id = std::to_string(i + 1);
    c.hs_m = 0.4 + 0.3 * i;
    c.tp_s = 11.0 + 1.5 * i;
    c.direction_deg = 170.0 + 8.0 * i;
    c.spreading = i % 2 ? "cos2s:15:9" : "none";
    cases.push_back(c);
  }
  batch::BatchJob job;
  job.design_file = test::source_path("designs/withnell-bay/design.json");
  job.options.hydro = test::source_path("hydro");
  const batch::BatchSession session(job, cases);
  batch::CaseWorkspace ws;
  double checksum = 0.0;
  auto all_cases = [&] {
    for (const auto& c : cases)
      for (const auto& q : session.runner().statistics(c, ws)) checksum += q.max_duration;
  };
  all_cases();  // warm-up: sizes the workspace, the maxima table and the Gumbel rule once
  const long n = allocations_in([&] {
    for (int i = 0; i < 20; ++i) all_cases();
  });
  CHECK(n == 0);
  CHECK(std::isfinite(checksum));
  CHECK(checksum > 0);
}

TEST_CASE("the allocation counter sees allocations (the test can fail)", "[response][alloc]") {
  // A fresh workspace must be sized: at least its two Eigen matrices (malloc) are allocated;
  // a std::vector push_back is counted through operator new.
  const TransferTable table = synthetic_table();
  const waves::DirectionalSeaState sea = waves::sea_state_from_parameters(1.0, 12.0, 3.3, 200.0, "none");
  const long n = allocations_in([&] {
    SpectrumWorkspace fresh;
    response_spectra(table, sea, fresh);
  });
  CHECK(n >= 2);
  CHECK(allocations_in([] { std::vector<int> v; v.push_back(1); }) == 1);
}
