#pragma once
/// \file huge_pages.hpp
/// Large arrays on transparent huge pages (Linux).
///
/// A large model's factor is gigabytes that each triangular solve reads once: on 4 KiB pages
/// those reads miss the TLB, and the first touch of every page is a page fault (a million of
/// them for the factor of the 10^6-unknown block frame). Linux backs a region with 2 MiB pages
/// when the program asks for it (madvise(MADV_HUGEPAGE): transparent huge pages in "madvise"
/// mode, Debian's default; "always" needs no asking, "never" ignores it). pkmfe asks for
/// CHOLMOD's large blocks (the factor, its workspace, the pre-permuted matrix: through
/// SuiteSparse's allocation hooks, which keep malloc and free underneath) and for the System's K
/// and M. Nothing numerical changes. Measured in docs/performance.md ("Huge pages").
/// PKMFE_HUGE_PAGES=0 in the environment turns it off.
#include <cstddef>

namespace pkmfe {

/// Blocks from this size up are advised (smaller ones gain little and would round RSS up).
inline constexpr std::size_t kHugePageAdviceMinBytes = std::size_t{8} << 20;

/// Asks the kernel to back the whole 2 MiB pages inside [p, p + bytes) with huge pages, for a
/// block of at least kHugePageAdviceMinBytes, unless PKMFE_HUGE_PAGES=0. Call it before the
/// block is first written. Does nothing on other systems; never fails (the advice is a hint).
void advise_huge_pages(void* p, std::size_t bytes);

/// Routes SuiteSparse's (CHOLMOD's) allocations through malloc / calloc / realloc followed by
/// advise_huge_pages. Idempotent and thread safe; CholmodFactor calls it.
void use_huge_pages_in_suitesparse();

}  // namespace pkmfe
