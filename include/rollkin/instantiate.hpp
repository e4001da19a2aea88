#pragma once
/// @file instantiate.hpp
/// @brief The definitions that <rollkin/extern.hpp> declares `extern template`: include it in
/// exactly one translation unit of a program (the CMake target rollkin::instantiations is that
/// TU, compiled for you). Compile it with the flags of the rest of the program (see extern.hpp).
///
/// Included alone it defines everything: the general path and the batch, float and double.
/// To share that work between TUs compiled in parallel (rollkin::instantiations compiles four),
/// define in each TU, before including it, one or both of
///   ROLLKIN_INSTANTIATE_GENERAL_OF  the scalar (float or double) whose general-path functions
///                                   the TU defines (ROLLKIN_INSTANTIATIONS, both dimensions),
///   ROLLKIN_INSTANTIATE_BATCH_OF    the scalar whose `batch::measures` the TU defines
///                                   (ROLLKIN_INSTANTIATIONS_BATCHES),
/// so that the program's TUs name each of the four parts exactly once.
#if defined(ROLLKIN_INSTANTIATE_GENERAL_OF) || defined(ROLLKIN_INSTANTIATE_BATCH_OF)
#ifdef ROLLKIN_INSTANTIATE_BATCH_OF
#include "batch_measures.hpp"
#endif
#include "detail/instantiation_list.hpp"
#ifdef ROLLKIN_INSTANTIATE_GENERAL_OF
ROLLKIN_INSTANTIATIONS(, ROLLKIN_INSTANTIATE_GENERAL_OF)
#endif
#ifdef ROLLKIN_INSTANTIATE_BATCH_OF
ROLLKIN_INSTANTIATIONS_BATCHES(, ROLLKIN_INSTANTIATE_BATCH_OF)
#endif
#else
#include "batch_measures.hpp"
#include "detail/instantiation_list.hpp"

ROLLKIN_INSTANTIATIONS_ALL(, float)
ROLLKIN_INSTANTIATIONS_ALL(, double)
#endif
