// Not a test: the library's kernels for double x 2D/3D, instantiated once for the whole unit-test
// executable and declared `extern template` in every other test TU (support/instantiations.hpp,
// which explains why). Split by scalar type so that each TU stays light to compile.
#define ROLLKIN_TEST_INSTANTIATE_DEFINITIONS
#include "support/instantiations.hpp"

ROLLKIN_TEST_INSTANTIATE(, double)
