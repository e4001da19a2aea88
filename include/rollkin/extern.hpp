#pragma once
/// @file extern.hpp
/// @brief An opt-in cheap include: the library's heavy entry points for float and double ×
/// 2D and 3D (the general path's factories, measures, decomposition, matrices and curvature
/// helpers on plain Eigen vectors and matrices, and `batch::measures` with int and int64
/// contact lists) compiled once, in one translation unit of your program, and declared
/// `extern template` in every other one, which then only parses the headers. A DEM code whose
/// many TUs include rollkin (LAMMPS compiles each style apart) saves the instantiation in each.
///
/// Use: link the CMake target `rollkin::instantiations` (option ROLLKIN_EXTERN_TEMPLATES; it
/// compiles <rollkin/instantiate.hpp> and defines ROLLKIN_EXTERN_TEMPLATES for you, so that
/// rollkin.hpp includes this header), or by hand: include this header in every TU and
/// <rollkin/instantiate.hpp> in exactly one (or its four parts in four TUs, as the target does:
/// see instantiate.hpp). Without either nothing changes: the library stays header-only.
///
/// The calls are the same functions; only where their code is generated moves: results are
/// bitwise the same when the instantiating TU is compiled with the same flags as the others
/// (tests/extern). Caveats: the instantiated code is that of the instantiating TU's flags (its
/// -O level, -march, and OpenMP for `batch::measures`, whose threads it decides); calls with
/// other argument types (Eigen expressions and `Map`s, autodiff scalars) and the inline spheres
/// path (`SphereContact` and its measures) are still compiled where they are used.
#include "rollkin.hpp"  // (under ROLLKIN_EXTERN_TEMPLATES it includes this header: skipped)
#include "detail/extern_general.hpp"
#include "detail/instantiation_list.hpp"

ROLLKIN_INSTANTIATIONS_BATCHES(extern, float)
ROLLKIN_INSTANTIATIONS_BATCHES(extern, double)
