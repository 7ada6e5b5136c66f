#include <SuiteSparse_config.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <pkmfe/solver/huge_pages.hpp>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace pkmfe {

namespace {

bool huge_pages_wanted() {
  static const bool wanted = [] {
    const char* choice = std::getenv("PKMFE_HUGE_PAGES");
    return choice == nullptr || std::strcmp(choice, "0") != 0;
  }();
  return wanted;
}

void* advised_malloc(std::size_t bytes) {
  void* p = std::malloc(bytes);
  advise_huge_pages(p, bytes);
  return p;
}

void* advised_calloc(std::size_t count, std::size_t size) {
  void* p = std::calloc(count, size);
  if (p != nullptr) advise_huge_pages(p, count * size);  // no overflow: calloc checked it
  return p;
}

void* advised_realloc(void* old, std::size_t bytes) {
  void* p = std::realloc(old, bytes);
  advise_huge_pages(p, bytes);
  return p;
}

}  // namespace

void advise_huge_pages(void* p, std::size_t bytes) {
#ifdef __linux__
  if (p == nullptr || bytes < kHugePageAdviceMinBytes || !huge_pages_wanted()) return;
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

void use_huge_pages_in_suitesparse() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!huge_pages_wanted()) return;
    SuiteSparse_config.malloc_func = advised_malloc;
    SuiteSparse_config.calloc_func = advised_calloc;
    SuiteSparse_config.realloc_func = advised_realloc;
  });
}

}  // namespace pkmfe
