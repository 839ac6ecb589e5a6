// irme/batch_mpi/batch_mpi.hpp — `irme batch` on MPI ranks (optional target irme::batch_mpi,
// built when CMake finds an MPI; docs/batch.md).
//
// Rank 0 prepares the batch (the same checks and state as the serial driver), then hands out the
// rows not done one at a time to whichever rank asks (dynamic assignment), and records each
// row's results line when its rank reports that the row's folder is in place; it assembles
// results.csv at the end, so the file is byte-identical to the serial run's for any number of
// ranks. Ranks 1..R−1 run rows (run_row). With one rank it is the serial
// driver. MPI_Init is only called here, and only when launched_by_mpi() is true: a plain `irme`
// never touches MPI.
#pragma once

#include <optional>

#include "irme/reliability/batch.hpp"

namespace irme::batch_mpi {

// True when the process was started by an MPI launcher: mpirun/mpiexec (OMPI_COMM_WORLD_SIZE,
// PMI_SIZE) or Slurm's srun with PMIx/PMI2 (PMIX_RANK, PMI_RANK).
bool launched_by_mpi();

struct MpiOutcome {
  bool root = false;                                // this is rank 0
  std::optional<reliability::BatchSummary> summary; // rank 0, when the batch finished
};

// Runs the batch over MPI_COMM_WORLD (MPI_Init ... MPI_Finalize inside). Rank 0 throws
// InputError for a bad batch set-up (as the serial driver does); the other ranks then throw the
// same error.
MpiOutcome run_batch_mpi(const reliability::Manifest& m, const reliability::BatchOptions& o,
                         const reliability::RowRunner& runner);

}  // namespace irme::batch_mpi
