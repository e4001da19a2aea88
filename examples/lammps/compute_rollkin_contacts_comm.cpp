// compute rollkin/contacts: its ghost communication (see compute_rollkin_contacts.h): the
// velocities and spins of the ghosts forward, and their positions when the box changed at the end
// of the step (forward_x_), with the image shifts LAMMPS's own ghost communication applies, and
// the contact counts of the ghosts back to their owners (newton_pair on).
#include "compute_rollkin_contacts.h"

#include "atom.h"
#include "domain.h"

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
  const int *mask = atom->mask;
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int j = list[k];
    const auto s = 3 * static_cast<std::size_t>(j);
    if (forward_x_)
      for (int a = 0; a < 3; ++a) buf[m++] = pos_[s + static_cast<std::size_t>(a)] + dx[a];
    if (shift && (mask[j] & domain->deform_groupbit))
      for (int a = 0; a < 3; ++a) buf[m++] = vel_[s + static_cast<std::size_t>(a)] + dv[a];
    else  // as LAMMPS's own pack_comm_vel: the velocity as it is
      for (int a = 0; a < 3; ++a) buf[m++] = vel_[s + static_cast<std::size_t>(a)];
    for (int a = 0; a < 3; ++a) buf[m++] = spin_[s + static_cast<std::size_t>(a)];
  }
  return m;
}

void ComputeRollkinContacts::unpack_forward_comm(int n, int first, double *buf) {
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    const auto s = 3 * static_cast<std::size_t>(i);
    if (forward_x_)
      for (int a = 0; a < 3; ++a) pos_[s + static_cast<std::size_t>(a)] = buf[m++];
    for (int a = 0; a < 3; ++a) vel_[s + static_cast<std::size_t>(a)] = buf[m++];
    for (int a = 0; a < 3; ++a) spin_[s + static_cast<std::size_t>(a)] = buf[m++];
  }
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
