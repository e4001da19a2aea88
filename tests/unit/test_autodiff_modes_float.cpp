// Property file, automatic differentiation, float: d(modes)/dm equals the decomposition matrix T
// (theory §6). The test body and its helpers: support/autodiff_cases.hpp (one TU per scalar type).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/catch.hpp"
#include "support/instantiations.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/autodiff_cases.hpp"

// float in 3D only (compile cost): 2D is differentiated in double, and float 2D runs the typed tests.

TEMPLATE_TEST_CASE_SIG("autodiff: d(modes)/dm equals the decomposition matrix T", "[autodiff]",
                       ((typename S, int D), S, D), (float, 3)) {
  check_autodiff_modes<S, D>();
}
