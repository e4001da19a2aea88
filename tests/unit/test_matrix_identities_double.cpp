// matrices.hpp, the identities between B, W, P, G, T and T⁻¹ (theory §2, §5, §6) for double:
// B m = (du^def, dθ^rel), B W = 0, ker B = range W, P W = I, T m = decompose, T T⁻¹ = I,
// T = [G B; P]. The test body: support/matrices_cases.hpp (one TU per scalar type).
// GCC 12 at -O1 with -fsanitize=address,undefined reports a false -Wmaybe-uninitialized inside
// Eigen's AssignEvaluator.h (check_for_aliasing on fixed-size products, e.g. T.topRows = G·B),
// which -isystem does not silence because it is diagnosed after inlining; silence it here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/catch.hpp"
#include "support/instantiations.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/matrices_cases.hpp"
}  // namespace

TEMPLATE_TEST_CASE_SIG("decomposition: matrices T, T^-1, B, W, P", "[decomposition][matrices]",
                       ((typename S, int D), S, D), (double, 2), (double, 3)) {
  check_matrix_identities<S, D>();
}
