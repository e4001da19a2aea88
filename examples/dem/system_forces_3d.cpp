// System<3>::compute_forces compiled once (system_forces.hpp), for the driver and its tests, and
// the law in lanes that its pass 1 calls (force_pass.hpp's law_in_lanes, declared extern there).
#include "system_forces.hpp"

namespace dem {
template void System<3>::compute_forces();
template void law_in_lanes<false>(const rollkin::SpringLaw<double>&, const rollkin::SpringLaneContact<double>*,
                                  std::size_t, double, rollkin::Status*);
template void law_in_lanes<true>(const rollkin::SpringLaw<double>&, const rollkin::SpringLaneContact<double>*,
                                 std::size_t, double, rollkin::Status*);
}  // namespace dem
