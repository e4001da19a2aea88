// compute ID group rollkin/contacts [keyword value ...]: rollkin's measures at every contact of
// a granular pair style, as a LAMMPS compute (see docs/lammps.md for the commands and columns).
//
// Per contact (local array, for dump local): the ids of the pair (p first), the branch vector,
// the overlap, the deformation rates (normal, sliding), Type 1 rolling x n, twist, Type 3
// rolling and optionally the mode coordinates. Global vector (thermo, fix ave/time): contact
// count, coordination numbers, means and standard deviations of |Type 3|, |Type 1 x n| and
// |twist|, reduced over the ranks. The touching pairs of the neighbour list are gathered into
// a contact list and measured by rollkin's batched spheres kernels (batch::measures, every
// output in one pass, written straight into the local array); a contact with a status other
// than ok is redone by examples/dem/measure.hpp's measure_contact, the per-contact code of the
// driver and rollkin-analyze. The statistics are measure.hpp's definitions, from one-pass sums
// (moment_sums.hpp) reduced over the ranks in one MPI_Allreduce per evaluation. The pairs of the
// neighbour list are read out of it once per build (compute_rollkin_contacts_walk.h). Nothing is
// allocated per evaluation once the buffers have grown to the contact count.
//
// p and q: LAMMPS's normal (x_i - x_j)/r points from j to i; rollkin's points out of p into q.
// So p = j and q = i of the pair style's neighbour list.
#pragma once

#include "compute.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace rollkin_lammps {

/// The compute style "rollkin/contacts".
class ComputeRollkinContacts : public LAMMPS_NS::Compute {
 public:
  ComputeRollkinContacts(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
  ~ComputeRollkinContacts() override;
  void init() override;
  void compute_vector() override;
  void compute_local() override;
  int pack_forward_comm(int n, int *list, double *buf, int pbc_flag, int *pbc) override;
  void unpack_forward_comm(int n, int first, double *buf) override;
  int pack_reverse_comm(int n, int first, double *buf) override;
  void unpack_reverse_comm(int n, int *list, double *buf) override;
  double memory_usage() override;

  /// Global vector entries (1-based in LAMMPS, c_ID[k]).
  static constexpr int kVectorSize = 13;
  /// Doubles per atom in the compute's copy of the state: x, v, omega (state_).
  static constexpr std::size_t kStateStride = 9;

 private:
  template <int Dim>
  void evaluate();  // walks the contacts: the contact list and the vector
  template <int Dim>
  void fill_rows();  // the local array of the contact list
  bool ghost_positions_stale() const;  // a fix changed the box since LAMMPS's ghost communication
  void ensure_current();
  void fill_vector_timing();

  double diameter_ = 0;  // D-bar for the normalisation; <= 0: the group's mean diameter
  double rate_ = 1;      // strain rate for the normalisation
  bool modes_ = false;   // mode coordinates in the local array
  bool affine_ = false;  // add the affine velocity L x (for fix deform remap x)
  bool timing_ = false;  // last vector entry: seconds spent in this compute (max over ranks)

  LAMMPS_NS::bigint evaluated_step_ = -1;  // step of the last evaluation (-1: none since init)
  LAMMPS_NS::bigint rows_step_ = -1;       // step of the local array
  double seconds_ = 0;                     // time spent evaluating, this rank

  // x, v and omega of owned and ghost atoms as the evaluation used them, kStateStride per atom:
  // the ghosts' v and omega by the compute's own forward comm, and their x too when the box
  // changed since LAMMPS's ghost communication (forward_x_), else copied from atom->x (current)
  std::vector<double> state_;
  bool forward_x_ = false;
  std::vector<int> count_;          // contacts per owned and ghost atom (reverse comm)
  std::vector<double> rows_;        // local array storage, ncols per contact
  std::vector<double *> row_ptr_;
  std::vector<double> vec_;
  struct Workspace;  // the candidates, the contact list and statuses (compute_rollkin_contacts_work.h)
  std::unique_ptr<Workspace> work_;
};

/// Adds "rollkin/contacts" to this LAMMPS instance's compute styles.
void register_styles(LAMMPS_NS::LAMMPS *lmp);

}  // namespace rollkin_lammps

/// For ctypes (the stock lmp's python command): registers the styles in the LAMMPS instance
/// `lmp` (a LAMMPS_NS::LAMMPS*). Returns 0 on success.
extern "C" int rollkin_lammps_register(void *lmp);
