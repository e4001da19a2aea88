#pragma once
/// @file rollkin.hpp
/// @brief Umbrella header: every measure, the decomposition and the curvature helpers.
/// The objectivity toolkit is separate: `<rollkin/testing.hpp>`.
///
/// @mainpage rollkin — objective contact kinematics for DEM
/// See README.md and docs/. Configuration macros: `ROLLKIN_NO_ASSERT` (or `NDEBUG`) compiles
/// away the debug assertions of the unchecked fast paths.

#include "general.hpp"  // the general path (alone: the lean include)
#include "increments.hpp"
#include "transport.hpp"
#include "spheres.hpp"
#include "batch.hpp"
#include "springs.hpp"
#ifdef ROLLKIN_EXTERN_TEMPLATES
#include "extern.hpp"  // opt-in: the heavy entry points compiled once, elsewhere (extern.hpp)
#endif
