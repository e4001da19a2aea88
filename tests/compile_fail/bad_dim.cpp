// Must not compile: rollkin's types exist only for Dim 2 and 3 (a static_assert in the library).
// With -DROLLKIN_COMPILE_FAIL_CONTROL the same code uses Dim 3 and must compile (positive control).
// expect-error: include/rollkin/[a-z_/.]+\.hpp:[0-9]+:[0-9]+: error: static assertion failed
// expect-error: Contact<double, 4>
#include <rollkin/rollkin.hpp>

#ifdef ROLLKIN_COMPILE_FAIL_CONTROL
constexpr int kDim = 3;
#else
constexpr int kDim = 4;
#endif

long rollkin_compile_fail_bad_dim() {
  const rollkin::Contact<double, kDim> c;
  return static_cast<long>(c.x_p().size());
}
