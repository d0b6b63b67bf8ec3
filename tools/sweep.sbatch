#!/bin/bash
# A sweep on a Slurm cluster: one array task per seed, each a whole reproduction written to
# OUT/seed-<N>/; then `scaffold sweep --collect OUT` builds sweep.json and sweep.md
# (docs/sweeps.md). Submit from the project's root:
#   jid=$(sbatch --parsable tools/sweep.sbatch out/sweep)
#   sbatch --dependency=afterok:$jid --wrap "build/app/scaffold sweep --collect out/sweep"
# Extra arguments go to `scaffold reproduce` (e.g. --quick, --track FILE).
#SBATCH --job-name=scaffold-sweep
#SBATCH --array=1-10
#SBATCH --cpus-per-task=2
#SBATCH --time=00:20:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
OUT=${1:?usage: sbatch tools/sweep.sbatch OUT [reproduce options]}
shift
SCAFFOLD=${SCAFFOLD:-build/app/scaffold}
SEED=${SLURM_ARRAY_TASK_ID:?run as a Slurm array job (SLURM_ARRAY_TASK_ID is the seed)}
mkdir -p "$OUT"
exec "$SCAFFOLD" reproduce --seed "$SEED" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$OUT/seed-$SEED" "$@"
