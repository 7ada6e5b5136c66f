#pragma once
/// \file fast_nvector.hpp
/// Compiled-in kernels for the operations of SUNDIALS' serial N_Vector (private).
///
/// Debian's SUNDIALS 6.4 libraries are built without optimisation, so their vector kernels
/// (weighted norms, linear sums, scalings: a loop over the 2 n entries each) cost as much as the
/// sparse products of the residual on the models of this project. SUNDIALS lets the user replace
/// any operation of a vector's table (N_Vector_Ops; clones copy the table): these replacements
/// compute the operations exactly as documented for the serial vector, entry by entry in the
/// same order with the same special cases of N_VLinearSum and N_VScale, so the results are the
/// same to the last bit and only the time changes. The fused N_VLinearCombination and
/// N_VScaleAddMulti are enabled with the same per-entry sequence of operations as SUNDIALS'
/// fallback (a scaling then linear sums).
#include <sundials/sundials_nvector.h>

namespace pkmfe {
namespace detail {

/// Replaces the operations of the serial vector `v` (and of every vector SUNDIALS clones from
/// it afterwards) by the compiled-in kernels. `v` must be an N_Vector made by N_VNew_Serial.
void use_fast_serial_ops(N_Vector v);

}  // namespace detail
}  // namespace pkmfe
