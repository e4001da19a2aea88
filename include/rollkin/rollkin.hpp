#pragma once
/// @file rollkin.hpp
/// @brief Umbrella header: every measure, the decomposition and the curvature helpers.
/// The objectivity toolkit is separate: `<rollkin/testing.hpp>`.
///
/// @mainpage rollkin — objective contact kinematics for DEM
/// See README.md and docs/. Configuration macros: `ROLLKIN_NO_ASSERT` (or `NDEBUG`) compiles
/// away the debug assertions of the unchecked fast paths.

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
#include "increments.hpp"
#include "transport.hpp"
#include "spheres.hpp"
#include "batch.hpp"
#include "springs.hpp"
#ifdef ROLLKIN_EXTERN_TEMPLATES
#include "extern.hpp"  // opt-in: the heavy entry points compiled once, elsewhere (extern.hpp)
#endif
