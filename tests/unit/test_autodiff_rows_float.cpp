// Property file, automatic differentiation, float: the derivatives of n·du^def, twist, Types 1, 2
// and 3 equal their row forms (theory §3). The test body and its helpers:
// support/autodiff_cases.hpp (one TU per scalar type).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/catch.hpp"
#include "support/instantiations.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/autodiff_cases.hpp"

// float in 3D only (compile cost): 2D is differentiated in double, and float 2D runs the typed tests.

TEMPLATE_TEST_CASE_SIG("autodiff: row forms of theory 3 (Type 2, twist, n.du^def, Types 1 and 3)",
                       "[autodiff]", ((typename S, int D), S, D), (float, 3)) {
  check_autodiff_rows<S, D>();
}
