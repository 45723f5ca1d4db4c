#!/bin/sh
# mc-array.sh - one shard of the sweep in mc.env, as one task of a Slurm
# job array (submit.sh submits it with --array=1-$SHARDS; a failed shard K
# alone again: sbatch --array=K mc-array.sh).  Each task writes
# shard-K.csv and its shard-K.csv.shard beside it, its log shard-J_K.log
# (J the array's job id).
#SBATCH --job-name=airstart-mc
#SBATCH --cpus-per-task=2
#SBATCH --output=shard-%A_%a.log
set -eu
. ./mc.env
k=$SLURM_ARRAY_TASK_ID
"$AIRSTART" -q -c "$SWEEP --threads $SLURM_CPUS_PER_TASK --shard $k/$SHARDS --csv shard-$k.csv"
