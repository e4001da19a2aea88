#pragma once
/// @file general.hpp
/// @brief The general path alone: `Contact`, `PairMotion`, the curvature helpers, every measure,
/// `decompose`/`reconstruct` and the matrices, without the spheres path, the batched kernels,
/// the transport of histories and the springs (which <rollkin/rollkin.hpp> adds). The lean
/// include for a TU that only calls the general path. Under ROLLKIN_EXTERN_TEMPLATES (the CMake
/// target rollkin::instantiations defines it) it also declares that path's instantiations
/// `extern template` (detail/extern_general.hpp): such a TU then compiles no more than these
/// headers' declarations, for +0.3 s over <Eigen/Core> alone (docs/api.md, "A cheap include").

#include "version.hpp"
#include "config.hpp"
#include "status.hpp"
#include "types.hpp"
#include "detail/checks.hpp"
#include "contact.hpp"
#include "tangent_basis.hpp"
#include "motion.hpp"
#include "curvature.hpp"
#include "deformation.hpp"
#include "rolling.hpp"
#include "rolling_type2.hpp"
#include "reference_measures.hpp"
#include "rigid.hpp"
#include "rolling_coordinates.hpp"
#include "modes.hpp"
#include "decomposition.hpp"
#include "matrices.hpp"
#include "embedding.hpp"
#ifdef ROLLKIN_EXTERN_TEMPLATES
#include "detail/extern_general.hpp"  // opt-in: this path's instantiations compiled elsewhere
#endif
