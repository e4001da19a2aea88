#pragma once

/// @file
/// @brief rollkin version macros. CMake parses the three component macros from this file
/// (it is the single source of truth for `project(VERSION)`); keep the format
/// `#define ROLLKIN_VERSION_<PART> <number>`.

#define ROLLKIN_VERSION_MAJOR 0
#define ROLLKIN_VERSION_MINOR 1
#define ROLLKIN_VERSION_PATCH 0

/// @brief "MAJOR.MINOR.PATCH" as a string literal.
#define ROLLKIN_VERSION_STRING "0.1.0"

/// @brief MAJOR * 10000 + MINOR * 100 + PATCH, for `#if ROLLKIN_VERSION >= ...` checks.
#define ROLLKIN_VERSION \
  (ROLLKIN_VERSION_MAJOR * 10000 + ROLLKIN_VERSION_MINOR * 100 + ROLLKIN_VERSION_PATCH)
