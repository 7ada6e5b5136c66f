/// The compiled-in serial N_Vector kernels give SUNDIALS' own results to the last bit: every
/// replaced operation on the same inputs (with the coefficients that select SUNDIALS' special
/// cases, and the output aliasing an input) through the library's table and through ours.
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <cstring>
#include <pkmfe/solver/detail/fast_nvector.hpp>
#include <random>
#include <vector>

namespace pkmfe {
namespace {

constexpr sunindextype kN = 37;

/// Two families of vectors with the same entries: `lib` with SUNDIALS' operations, `ours` with
/// the replacements.
struct Pair {
  SUNContext ctx = nullptr;
  std::vector<N_Vector> lib, ours;
  explicit Pair(int count) {
    EXPECT_EQ(SUNContext_Create(nullptr, &ctx), 0);
    N_Vector a = N_VNew_Serial(kN, ctx), b = N_VNew_Serial(kN, ctx);
    detail::use_fast_serial_ops(b);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int k = 0; k < count; ++k) {
      N_Vector x = k == 0 ? a : N_VClone(a), y = k == 0 ? b : N_VClone(b);
      for (sunindextype i = 0; i < kN; ++i) NV_Ith_S(x, i) = NV_Ith_S(y, i) = u(gen) * (k + 1);
      NV_Ith_S(x, 3) = NV_Ith_S(y, 3) = 0.0;  // a zero entry (masks, min)
      lib.push_back(x);
      ours.push_back(y);
    }
  }
  ~Pair() {
    for (N_Vector v : lib) N_VDestroy(v);
    for (N_Vector v : ours) N_VDestroy(v);
    SUNContext_Free(&ctx);
  }
  /// Entry-wise bit equality of vector k in both families.
  void expect_same(int k, const char* what) const {
    EXPECT_EQ(std::memcmp(NV_DATA_S(lib[k]), NV_DATA_S(ours[k]), sizeof(double) * kN), 0) << what;
  }
};

TEST(FastNVector, ClonesCarryTheKernels) {
  Pair p(2);
  EXPECT_NE(p.ours[1]->ops->nvlinearsum, p.lib[1]->ops->nvlinearsum);
  EXPECT_EQ(p.ours[1]->ops->nvlinearsum, p.ours[0]->ops->nvlinearsum);
  EXPECT_NE(p.ours[1]->ops->nvlinearcombination, nullptr);  // fused ops enabled
}

TEST(FastNVector, LinearSumAndScaleBitForBit) {
  // Coefficients hitting each special case of N_VLinearSum (1, -1, a == b, a == -b, 0).
  const std::vector<std::pair<double, double>> ab = {
      {1, 1},   {1, -1},      {-1, 1},       {1, 0.3},    {0.3, 1}, {-1, 0.7}, {0.7, -1},
      {-1, -1}, {0.37, 0.37}, {0.37, -0.37}, {2.5, -0.1}, {0, 0.9}, {0.9, 0}};
  for (const auto& [a, b] : ab) {
    Pair p(3);
    for (std::size_t f = 0; f < 2; ++f) {
      auto& v = f == 0 ? p.lib : p.ours;
      N_VLinearSum(a, v[0], b, v[1], v[2]);  // z separate
      N_VLinearSum(a, v[0], b, v[1], v[1]);  // z == y
      N_VLinearSum(a, v[2], b, v[1], v[2]);  // z == x
    }
    p.expect_same(1, "linear sum");
    p.expect_same(2, "linear sum");
  }
  for (const double c : {1.0, -1.0, 0.0, 0.3, -7.5}) {
    Pair p(2);
    for (std::size_t f = 0; f < 2; ++f) {
      auto& v = f == 0 ? p.lib : p.ours;
      N_VScale(c, v[0], v[1]);
      N_VScale(c, v[1], v[1]);
    }
    p.expect_same(1, "scale");
  }
}

TEST(FastNVector, ElementwiseOperationsBitForBit) {
  Pair p(4);
  for (std::size_t f = 0; f < 2; ++f) {
    auto& v = f == 0 ? p.lib : p.ours;
    N_VProd(v[0], v[1], v[2]);
    N_VAbs(v[2], v[3]);
    N_VAddConst(v[3], 0.25, v[3]);
    N_VInv(v[3], v[3]);
    N_VDiv(v[2], v[3], v[2]);
  }
  p.expect_same(2, "prod / div");
  p.expect_same(3, "abs / add const / inv");
  for (std::size_t f = 0; f < 2; ++f) N_VConst(0.125, (f == 0 ? p.lib : p.ours)[0]);
  p.expect_same(0, "const");
}

TEST(FastNVector, ReductionsBitForBit) {
  Pair p(3);
  auto same = [&](double a, double b, const char* what) {
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << ": " << a << " vs " << b;
  };
  const auto &L = p.lib, &O = p.ours;
  same(N_VDotProd(L[0], L[1]), N_VDotProd(O[0], O[1]), "dot");
  same(N_VMaxNorm(L[0]), N_VMaxNorm(O[0]), "max norm");
  same(N_VWrmsNorm(L[0], L[1]), N_VWrmsNorm(O[0], O[1]), "wrms");
  same(N_VWrmsNormMask(L[0], L[1], L[2]), N_VWrmsNormMask(O[0], O[1], O[2]), "wrms mask");
  same(N_VWSqrSumLocal(L[0], L[1]), N_VWSqrSumLocal(O[0], O[1]), "wsqrsum");
  same(N_VWSqrSumMaskLocal(L[0], L[1], L[2]), N_VWSqrSumMaskLocal(O[0], O[1], O[2]),
       "wsqrsum mask");
  same(N_VMin(L[1]), N_VMin(O[1]), "min");
  N_VConst(0.0, L[2]);
  N_VConst(0.0, O[2]);
  same(N_VWrmsNorm(L[0], L[2]), N_VWrmsNorm(O[0], O[2]), "wrms of zero weights");
}

TEST(FastNVector, FusedOperationsMatchTheLibraryFallback) {
  // The library vectors have no fused operations: SUNDIALS computes them from scalings and
  // linear sums, which ours must reproduce.
  for (const int nvec : {1, 2, 3, 5}) {
    Pair p(nvec + 2);
    std::vector<double> c = {0.5, 1.0, -1.0, 0.5, 3.25};
    c.resize(nvec);
    ASSERT_EQ(p.lib[0]->ops->nvlinearcombination, nullptr);
    for (std::size_t f = 0; f < 2; ++f) {
      auto& v = f == 0 ? p.lib : p.ours;
      std::vector<N_Vector> X(v.begin(), v.begin() + nvec);
      N_VLinearCombination(nvec, c.data(), X.data(), v[nvec]);  // z separate
      N_VLinearCombination(nvec, c.data(), X.data(), v[0]);     // z == X[0]
      std::vector<N_Vector> Y(v.begin() + 1, v.begin() + 1 + nvec), Z = Y;
      N_VScaleAddMulti(nvec, c.data(), v[nvec + 1], Y.data(), Z.data());
    }
    for (int k = 0; k <= nvec; ++k) p.expect_same(k, "linear combination / scale add multi");
  }
}

}  // namespace
}  // namespace pkmfe
