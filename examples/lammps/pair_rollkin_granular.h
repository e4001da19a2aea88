// pair_style rollkin/granular: rollkin's objective contact law (include/rollkin/springs.hpp,
// theory §13) as a LAMMPS pair style for spheres (atom_style sphere), with pair_coeff modelled on
// pair granular's (docs/pair-style.md). The physics is rollkin::spring_update_unchecked; this class only
// maps the coefficients, keeps the history in LAMMPS's fix NEIGH_HISTORY and applies the result.
//
// p and q: LAMMPS's normal (x_i - x_j)/r points from j to i; rollkin's points out of p into q.
// So p = j and q = i of the neighbour list.
#pragma once

#include "pair.h"

#include <rollkin/spring_law.hpp>  // rollkin::StepRotation

namespace LAMMPS_NS {
class Fix;
}

#include <string>
#include <vector>

namespace rollkin_lammps {

/// The coefficients of one type pair, as given to pair_coeff (pair granular's meaning).
struct GranularCoeffs {
  int normal = 0;                       // 0 hooke (F = kn δ), 1 hertz (F = kn a δ, a = √(R_eff δ))
  double kn = 0, eta_n = 0;             // hooke|hertz kn eta_n
  int damping = 2;                      // 0 mass_velocity, 1 velocity, 2 viscoelastic (pair granular's default)
  double kt = 0, xt = 0, mu = 0;        // tangential linear_history kt x_gamma_t mu
  int rolling = 0;                      // 0 none, 1 sds
  double kr = 0, gr = 0, mur = 0;       // rolling sds kr gamma_r mu_r
  int twisting = 0;                     // 0 none, 1 sds, 2 marshall
  double ktw = 0, gtw = 0, mutw = 0;    // twisting sds ktw gamma_tw mu_tw
  int measure = 0;                      // rolling_measure: 0 type3, 1 type1
  int transport = 0;                    // transport: 0 exact, 1 classical, 2 project
  double cutoff = -1;                   // cutoff value (< 0: from the radii)
  static constexpr int kSize = 19;      // doubles in to_array / from_array (restart files)
  void to_array(double *a) const;
  void from_array(const double *a);
  std::string words() const;            // the pair_coeff words after "I J" (write_data)
  /// the contact radius a = √(R_eff δ) enters (hertz, viscoelastic, any twisting)
  bool needs_arm() const { return normal == 1 || damping == 2 || twisting != 0; }
  /// a coefficient of the law depends on the contact (law_of: hertz's kn, a damping by m_eff or
  /// a, rolling's and twisting's)
  bool per_contact() const { return needs_arm() || damping != 0 || rolling != 0; }
};

/// The pair style "rollkin/granular".
class PairRollkinGranular : public LAMMPS_NS::Pair {
 public:
  explicit PairRollkinGranular(LAMMPS_NS::LAMMPS *instance);
  ~PairRollkinGranular() override;
  void compute(int eflag, int vflag) override;
  void settings(int narg, char **arg) override;
  void coeff(int narg, char **arg) override;
  void init_style() override;
  double init_one(int i, int j) override;
  void write_restart(FILE *fp) override;
  void read_restart(FILE *fp) override;
  void write_data(FILE *fp) override;
  void write_data_all(FILE *fp) override;
  double single(int i, int j, int itype, int jtype, double rsq, double factor_coul, double factor_lj,
                double &fforce) override;
  void transfer_history(double *source, double *target) override;
  double memory_usage() override;

  /// Doubles of history per neighbour: tangential (3), rolling (3), twist, normal (3).
  static constexpr int kHistory = 10;

 private:
  void allocate();
  void error_all(const std::string &message);
  void add_placeholder();  // fix DUMMY where fix NEIGH_HISTORY will be
  struct Law;    // a type pair's law; its per-contact coefficients set for each contact
  struct Atoms;  // the per-atom arrays a contact reads, fetched once per compute()
  struct Work;   // one contact's history and response, reused from contact to contact
  struct Queue;  // pairs()'s touching pairs, evaluated in lanes in blocks
  /// One contact (single()): the law's response w.r for the overlapping pair (i, j) at squared
  /// distance rsq with history `hist` (not written; w.h its working copy), time step dt:
  /// rollkin::spring_update_unchecked's response (contact_failed stops the run unless ok).
  void contact(const Atoms &a, int i, int j, double rsq, Law &law, double dt, const double *hist, Work &w);
  /// Queues the touching pair (i, j) for the law in lanes: the geometry's checks and the law's
  /// coefficients (law_of) now, in entry order (a failure stops the run after the entries queued
  /// before it: contact_failed, the first failing entry named).
  template <bool Turns, bool Off>
  void queue_contact(Queue &q, const Atoms &a, int i, int j, double rsq, Law &law, double dt, double *hist,
                     const rollkin::StepRotation<double, 3> *rot, const double *del);
  /// The queued pairs through the law in lanes, then applied in entry order: force and torque on
  /// i and j (j's when newton or owned), ev_tally_xyz, the history written when `write_history`.
  template <bool Off>
  void flush(Queue &q, const Atoms &a, double dt, bool write_history);
  /// The run stopped naming atoms i and j, with the checked law's message (the cold path);
  /// `geometry`: the radii or the centres failed, else the law's inputs or result.
  [[noreturn]] void contact_failed(const Atoms &a, int i, int j, Law &law, double dt, const double *hist,
                                   bool geometry);
  /// laws_ of the type pairs (i, j) and (j, i) from their coefficients (init_one, after mixing).
  void set_law(int i, int j);
  /// compute()'s loop over the neighbour list: the touching pairs queued (queue_contact) and
  /// evaluated in blocks by rollkin::spring_update_lanes (flush), bitwise the law one contact at a
  /// time. `Turns` (turns_): with every atom's step rotation computed once
  /// (pair_law::step_rotations; else the identity, which transport project does not use). `Off`
  /// (off_): no type pair has rolling or twisting, whose arithmetic is compiled out.
  template <bool Turns, bool Off>
  void pairs(bool update_history);

  std::vector<GranularCoeffs> coeffs_;  // (ntypes+1)^2, [i*(ntypes+1)+j]
  std::vector<Law> laws_;               // the same indexing (set_law)
  std::vector<double> maxrad_;          // largest radius per type
  LAMMPS_NS::Fix *fix_history_ = nullptr;
  int freeze_group_bit_ = 0;
  bool lammps_transfer_ = false;  // every type pair uses transport project: pair granular's transfer
  bool turns_ = false;            // a type pair uses transport exact or classical: step_rotations
  bool off_ = false;              // no type pair has rolling or twisting: pairs<Turns, true>
  std::vector<rollkin::StepRotation<double, 3>> rot_;  // pair_law::step_rotations, grown with atom->nmax
  GranularCoeffs &at(int i, int j) { return coeffs_[static_cast<std::size_t>(i * (ntypes_ + 1) + j)]; }
  int ntypes_ = 0;
};

/// Adds "rollkin/granular" to this LAMMPS instance's pair styles.
void register_pair_style(LAMMPS_NS::LAMMPS *lmp);

}  // namespace rollkin_lammps
