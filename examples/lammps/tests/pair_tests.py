#!/usr/bin/env python3
"""LAMMPS runs of pair_style rollkin/granular (ctest lammps.pair_*).

  pair_faithful  with rolling_measure type1 transport project the style reproduces pair granular
                 (hooke, damping mass_velocity, limit_damping, tangential linear_history, rolling
                 sds, twisting marshall) on a small packing compressed by fix deform (re-neighbouring
                 and atom sorting included): positions, velocities, spins, forces and torques after
                 3000 steps to 1e-9 of their largest value (rounding: 1e-11 measured), on 1 and 2
                 ranks with newton on and off, and 100 disks in 2D; the default mode (type3,
                 exact) differs (> 1e-6)
  pair_restart   write_restart / read_restart continue the run with the stored springs (to 1e-9;
                 a fresh pair style, springs lost, differs); write_data writes pair_coeff lines
                 that read_data reads back to the same forces
  pair_errors    every bad coefficient or missing requirement stops the run with its message
  pair_objectivity
                 two pressed spheres with loaded springs turned rigidly by 90 degrees (fix move):
                 spun about n, the default mode's force and torque turn with the pair to 1e-12,
                 project's and pair granular's stay fixed in space (1.41); tumbled about a
                 transverse axis, the default mode's defect falls as dt^2 (fix move's velocity is
                 not its step's chord), project's and pair granular's stays (5.3)
  pair_slip      a ball launched sliding without spin on a fixed sphere of radius 10^4: slip falls
                 as v0 (1 - t/t*), stops at t* = 2 v0/(7 mu g), the ball rolls on at 5 v0/7 (exact
                 and project)
  pair_with_compute
                 the trajectory is bitwise the same with and without compute rollkin/contacts
                 (every step, dump local), 1 and 2 ranks
  pair_size_ratio
                 a ball launched sliding round a fixed sphere ten times larger (gravity towards its
                 centre): exact, project and pair granular all end rolling at 5 v0/7 (reported;
                 checked for exact)
  pair_single    single() (compute pair/local force p1-p9) rebuilds the force and torque compute()
                 applied on a pair with loaded sliding, rolling and twisting springs
  pair_hertz     hertz normal force: with type1 / project the style reproduces pair granular hertz
                 (its default damping, viscoelastic, and velocity; tangential linear_history, rolling
                 sds, twisting marshall) on pair_faithful's packing, 1 and 2 ranks, to 1e-9; and
                 two pressed approaching spheres give F_n = kn a delta + eta_n d v_n (a = sqrt(R_eff
                 delta), d = a m_eff, 1 or m_eff) to 1e-12 for each damping
Standard library only; the helpers are lammps_fixture.py's, the inputs the cases share
pair_inputs.py's; the cases are in pair_packing_cases.py, pair_error_cases.py,
pair_two_sphere_cases.py and pair_rolling_cases.py.
"""
from lammps_fixture import main_with
from pair_error_cases import case_errors
from pair_packing_cases import case_faithful, case_hertz, case_restart, case_with_compute
from pair_rolling_cases import case_size_ratio, case_slip
from pair_two_sphere_cases import case_objectivity, case_single


if __name__ == "__main__":
    main_with(__doc__, {"pair_faithful": case_faithful, "pair_restart": case_restart, "pair_errors": case_errors,
                        "pair_objectivity": case_objectivity, "pair_slip": case_slip,
                        "pair_with_compute": case_with_compute, "pair_single": case_single,
                        "pair_size_ratio": case_size_ratio,
                        "pair_hertz": case_hertz})
