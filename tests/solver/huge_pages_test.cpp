/// Large blocks are advised to the kernel as huge pages (what the kernel makes of the advice is
/// its choice: measured in bench_frame, which prints the page faults per stage).
#include <SuiteSparse_config.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/huge_pages.hpp>
#include <sstream>
#include <string>

namespace pkmfe {
namespace {

/// The VmFlags of the mapping of /proc/self/smaps that contains `address` ("" if none).
std::string vm_flags_at(std::uintptr_t address) {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-' && line.find(':') > line.find(' ')) {
      inside = lo <= address && address < hi;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return "";
}

/// Turned off by the user, or a kernel without transparent huge pages (madvise refuses).
bool huge_pages_off() {
  const char* v = std::getenv("PKMFE_HUGE_PAGES");
  return (v != nullptr && std::string(v) == "0") ||
         !std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled").good();
}

TEST(HugePages, LargeBlocksAreAdvisedSmallOnesAreNot) {
#ifndef __linux__
  GTEST_SKIP() << "Linux only";
#endif
  if (huge_pages_off()) GTEST_SKIP() << "PKMFE_HUGE_PAGES=0 or no transparent huge pages";
  const std::size_t big = std::size_t{32} << 20;
  char* p = static_cast<char*>(std::malloc(big));  // glibc maps a block this large by itself
  ASSERT_NE(p, nullptr);
  const auto middle = reinterpret_cast<std::uintptr_t>(p) + big / 2;
  EXPECT_EQ(vm_flags_at(middle).find(" hg"), std::string::npos) << "advised before asking";
  advise_huge_pages(p, big);
  EXPECT_NE(vm_flags_at(middle).find(" hg"), std::string::npos) << vm_flags_at(middle);
  std::free(p);
  // Below the threshold: no advice (the block's mapping, if its own, stays unflagged).
  const std::size_t small = kHugePageAdviceMinBytes / 2;
  char* q = static_cast<char*>(std::malloc(small));
  ASSERT_NE(q, nullptr);
  advise_huge_pages(q, small);
  EXPECT_EQ(vm_flags_at(reinterpret_cast<std::uintptr_t>(q) + small / 2).find(" hg"),
            std::string::npos);
  std::free(q);
}

TEST(HugePages, CholmodAllocatesThroughTheAdvisingHooks) {
  if (huge_pages_off()) GTEST_SKIP() << "PKMFE_HUGE_PAGES=0 or no transparent huge pages";
  const CholmodFactor f(CholmodFactor::Kind::llt);  // installs the hooks
  (void)f;
  EXPECT_NE(reinterpret_cast<void*>(SuiteSparse_config.malloc_func),
            reinterpret_cast<void*>(&std::malloc));
  EXPECT_NE(reinterpret_cast<void*>(SuiteSparse_config.calloc_func),
            reinterpret_cast<void*>(&std::calloc));
  // Through the hooks, a large block is advised.
  const std::size_t big = std::size_t{32} << 20;
  void* p = SuiteSparse_config.malloc_func(big);
  ASSERT_NE(p, nullptr);
  EXPECT_NE(vm_flags_at(reinterpret_cast<std::uintptr_t>(p) + big / 2).find(" hg"),
            std::string::npos);
  SuiteSparse_config.free_func(p);
}

}  // namespace
}  // namespace pkmfe
