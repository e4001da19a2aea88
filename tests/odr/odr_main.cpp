// ODR test driver: links odr_a.cpp and odr_b.cpp and checks that both computed the same twist.
#include <cmath>
#include <cstdio>
#include <rollkin/rollkin.hpp>

#include "odr.hpp"

int main() {
  const double a = rollkin_odr_a();
  const double b = rollkin_odr_b();
  const bool ok = std::abs(a - 0.25) <= 1e-12 && std::abs(b - 0.25) <= 1e-12;
  std::printf("odr: twist a = %.17g, b = %.17g (expected 0.25): %s\n", a, b, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
