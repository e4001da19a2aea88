#pragma once
/// @file instantiate.hpp
/// @brief The definitions that <rollkin/extern.hpp> declares `extern template`: include it in
/// exactly one translation unit of a program (the CMake target rollkin::instantiations is that
/// TU, compiled for you). Compile it with the flags of the rest of the program (see extern.hpp).
#include "batch_measures.hpp"
#include "detail/instantiation_list.hpp"

ROLLKIN_INSTANTIATIONS_ALL(, float)
ROLLKIN_INSTANTIATIONS_ALL(, double)
