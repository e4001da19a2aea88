# The rolling and twisting resistance of the driver's benchmarks with `--rolling`
# (lammps_baseline.sh, dem_callgrind.sh): sourced, sets the array rolling_options.
# shellcheck disable=SC2034
rolling_options=(--mu-roll 0.1 --k-roll 1e5 --gamma-roll 50 --mu-twist 0.1 --k-twist 100 --gamma-twist 1)
