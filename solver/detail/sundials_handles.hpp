#pragma once
/// \file sundials_handles.hpp
/// Owning handles of SUNDIALS 6.4 objects (private): context, serial vectors, IDA and CVODE
/// memory, a linear solver. Each throws NumericalError if SUNDIALS cannot create the object.
#include <cvode/cvode.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#include <Eigen/Dense>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/types.hpp>

namespace pkmfe {
namespace detail {

struct SunContext {
  SUNContext ctx = nullptr;
  SunContext() {
    if (SUNContext_Create(nullptr, &ctx) != 0) throw NumericalError("SUNContext_Create failed");
  }
  ~SunContext() { SUNContext_Free(&ctx); }
  SunContext(const SunContext&) = delete;
  SunContext& operator=(const SunContext&) = delete;
};

/// The data of a serial N_Vector as an Eigen vector (no copy).
inline Eigen::Map<VecX> map(N_Vector v) {
  return Eigen::Map<VecX>(N_VGetArrayPointer(v), N_VGetLength(v));
}

struct NVec {
  N_Vector v = nullptr;
  NVec(long n, SUNContext ctx) : v(N_VNew_Serial(n, ctx)) {
    if (!v) throw NumericalError("N_VNew_Serial failed");
  }
  ~NVec() { N_VDestroy(v); }
  NVec(const NVec&) = delete;
  NVec& operator=(const NVec&) = delete;
  Eigen::Map<VecX> map() { return detail::map(v); }
};

struct IdaMem {
  void* mem = nullptr;
  explicit IdaMem(SUNContext ctx) : mem(IDACreate(ctx)) {
    if (!mem) throw NumericalError("IDACreate failed");
  }
  ~IdaMem() { IDAFree(&mem); }
  IdaMem(const IdaMem&) = delete;
  IdaMem& operator=(const IdaMem&) = delete;
};

struct CvodeMem {
  void* mem = nullptr;
  explicit CvodeMem(SUNContext ctx) : mem(CVodeCreate(CV_BDF, ctx)) {
    if (!mem) throw NumericalError("CVodeCreate failed");
  }
  ~CvodeMem() { CVodeFree(&mem); }
  CvodeMem(const CvodeMem&) = delete;
  CvodeMem& operator=(const CvodeMem&) = delete;
};

struct LinSol {
  SUNLinearSolver S = nullptr;
  LinSol() = default;
  ~LinSol() {
    if (S) SUNLinSolFree(S);
  }
  LinSol(const LinSol&) = delete;
  LinSol& operator=(const LinSol&) = delete;
};

}  // namespace detail
}  // namespace pkmfe
