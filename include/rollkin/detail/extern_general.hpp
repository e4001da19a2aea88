#pragma once
/// @file detail/extern_general.hpp
/// @brief Internal (`detail`): the `extern template` declarations of the general path's
/// instantiations (ROLLKIN_INSTANTIATIONS of detail/instantiation_list.hpp, float and double),
/// once per TU: general.hpp includes it under ROLLKIN_EXTERN_TEMPLATES, extern.hpp always.
#include "instantiation_list.hpp"

ROLLKIN_INSTANTIATIONS(extern, float)
ROLLKIN_INSTANTIATIONS(extern, double)
