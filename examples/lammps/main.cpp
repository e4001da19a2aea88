// rollkin-lmp: Debian's LAMMPS library with the compute style rollkin/contacts registered.
// Runs any LAMMPS input unchanged, like lmp (same command line: -in, -var, -log, -screen, ...),
// serially or under mpirun.
#include "compute_rollkin_contacts.h"

#include "input.h"
#include "lammps.h"

#include <mpi.h>

#include <cstdio>
#include <exception>

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  int status = 0;
  try {
    auto *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    rollkin_lammps::register_styles(lmp);
    lmp->input->file();
    delete lmp;
  } catch (const std::exception &e) {  // LAMMPS built with exceptions, or a C++ failure
    std::fprintf(stderr, "rollkin-lmp: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
    status = 1;
  }
  MPI_Finalize();
  return status;
}
