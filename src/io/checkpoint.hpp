#pragma once
// Checkpoints: everything a run needs to continue bitwise identically (the padded per-material
// volume fractions, densities and energies, node velocities, time, step, last time step and
// cost counters), plus the run bookkeeping (initial totals, error maxima so far, snapshots
// written), in one HDF5 file written atomically.
#include <filesystem>
#include <vector>

#include "core/simulation.hpp"
#include "io/xdmf_index.hpp"

namespace crater::io {

struct RunBookkeeping {
  ConservedTotals initial;
  double mass_error_max = 0.0, energy_error_max = 0.0;
  double mass_error_net_max = 0.0, energy_error_net_max = 0.0;
  std::vector<SnapshotRecord> snapshots;
};

struct Checkpoint {
  State state;
  double last_dt = 0.0;
  double cell_updates = 0.0;
  RunBookkeeping run;
};

void write_checkpoint(const std::filesystem::path& path, const Simulation& sim,
                      const RunBookkeeping& run);
// Reads a checkpoint for `problem` (its mesh and materials must match: checked).
Checkpoint read_checkpoint(const std::filesystem::path& path, const Problem& problem);

}  // namespace crater::io
