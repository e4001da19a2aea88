// System<2>::compute_forces compiled once (system_forces.hpp), for the driver and its tests.
#include "system_forces.hpp"

namespace dem {
template void System<2>::compute_forces();
}  // namespace dem
