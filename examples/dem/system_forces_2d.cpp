// System<2>::compute_forces compiled once (system_forces.hpp), for the driver and its tests, and
// the law in lanes that its pass 1 calls (force_pass.hpp's law_in_lanes, declared extern there).
#include "system_forces.hpp"

namespace dem {
template void System<2>::compute_forces();
DEM_LAW_IN_LANES(, 2, false);
DEM_LAW_IN_LANES(, 2, true);
}  // namespace dem
