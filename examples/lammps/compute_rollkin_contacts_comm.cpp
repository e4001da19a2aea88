// compute rollkin/contacts: its ghost communication (see compute_rollkin_contacts.h): the
// velocities and spins of the ghosts forward, and their positions when the box changed at the end
// of the step (forward_x_), with the image shifts LAMMPS's own ghost communication applies, and
// the contact counts of the ghosts back to their owners (newton_pair on).
#include "compute_rollkin_contacts.h"

#include "atom.h"
#include "domain.h"

#include <algorithm>
#include <cstddef>

using namespace LAMMPS_NS;

namespace rollkin_lammps {

int ComputeRollkinContacts::pack_forward_comm(int n, int *list, double *buf, int pbc_flag,
                                              int *pbc) {
  // The image shift of the position (current box) and, under fix deform remap v, of the
  // velocity: as LAMMPS's own ghost communication (pbc = image flags x, y, z, yz, xz, xy).
  double dx[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
  if (pbc_flag) {
    const double *h = domain->h;
    dx[0] = pbc[0] * h[0] + pbc[5] * h[5] + pbc[4] * h[4];
    dx[1] = pbc[1] * h[1] + pbc[3] * h[3];
    dx[2] = pbc[2] * h[2];
  }
  const bool shift = pbc_flag && domain->deform_vremap;
  if (shift) {
    const double *r = domain->h_rate;
    dv[0] = pbc[0] * r[0] + pbc[5] * r[5] + pbc[4] * r[4];
    dv[1] = pbc[1] * r[1] + pbc[3] * r[3];
    dv[2] = pbc[2] * r[2];
  }
  // One loop per case (no test per atom in the common ones): rows of the compute's state_
  // (x, v, omega), kStateStride apart, into 9 (forward_x_) or 6 values per atom.
  const int *mask = atom->mask;
  const double *state = state_.data();
  constexpr std::size_t st = kStateStride;
  double *out = buf;
  if (shift) {  // fix deform remap v: the image velocity of the atoms in its group
    for (int k = 0; k < n; ++k) {
      const int j = list[k];
      const double *r = state + st * static_cast<std::size_t>(j);
      const bool dvj = (mask[j] & domain->deform_groupbit) != 0;
      if (forward_x_)
        for (int a = 0; a < 3; ++a) *out++ = r[a] + dx[a];
      for (int a = 0; a < 3; ++a) *out++ = dvj ? r[3 + a] + dv[a] : r[3 + a];
      for (int a = 0; a < 3; ++a) *out++ = r[6 + a];
    }
  } else if (forward_x_) {  // as LAMMPS's own pack_comm_vel: the velocity as it is
    for (int k = 0; k < n; ++k, out += 9) {
      const double *r = state + st * static_cast<std::size_t>(list[k]);
      for (int a = 0; a < 3; ++a) out[a] = r[a] + dx[a];
      for (int a = 3; a < 9; ++a) out[a] = r[a];
    }
  } else {
    for (int k = 0; k < n; ++k, out += 6) {
      const double *r = state + st * static_cast<std::size_t>(list[k]);
      for (int a = 0; a < 6; ++a) out[a] = r[3 + a];
    }
  }
  return static_cast<int>(out - buf);
}

void ComputeRollkinContacts::unpack_forward_comm(int n, int first, double *buf) {
  static_assert(kStateStride == 9, "a row of state_ is what pack_forward_comm sends with x");
  double *r = state_.data() + kStateStride * static_cast<std::size_t>(first);
  const auto un = static_cast<std::size_t>(n);
  if (forward_x_) {  // the rows first ... first + n - 1 whole: one contiguous copy
    std::copy(buf, buf + kStateStride * un, r);
    return;
  }
  for (std::size_t k = 0; k < un; ++k)
    for (std::size_t a = 0; a < 6; ++a) r[kStateStride * k + 3 + a] = buf[6 * k + a];
}

int ComputeRollkinContacts::pack_reverse_comm(int n, int first, double *buf) {
  int m = 0;
  for (int i = first; i < first + n; ++i) buf[m++] = count_[static_cast<std::size_t>(i)];
  return m;
}

void ComputeRollkinContacts::unpack_reverse_comm(int n, int *list, double *buf) {
  for (int k = 0; k < n; ++k) count_[static_cast<std::size_t>(list[k])] += static_cast<int>(buf[k]);
}

}  // namespace rollkin_lammps
