// Must not compile: a batched decomposition writes 12 values per contact (3D), and the output
// given has 3 rows; the error names both (RowsOfBatchArray<given, expected>, "(3 == 12)").
// With -DROLLKIN_COMPILE_FAIL_CONTROL the output has 12 rows and must compile (positive control).
// expect-error: include/rollkin/[a-z_/.]+\.hpp:[0-9]+:[0-9]+: error: static assertion failed: rollkin: a batch array must have
// expect-error: RowsOfBatchArray<3, 12>
// expect-error: comparison reduces to [^\n]*3 == 12
#include <rollkin/batch.hpp>

#ifdef ROLLKIN_COMPILE_FAIL_CONTROL
constexpr int kRows = 12;
#else
constexpr int kRows = 3;
#endif

void rollkin_compile_fail_batch_width(const rollkin::SphereBatch<double, 3, int>& in, double* y) {
  rollkin::batch::decompose(in, Eigen::Map<Eigen::Matrix<double, kRows, Eigen::Dynamic>>(y, kRows, in.count));
}
