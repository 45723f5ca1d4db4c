#!/bin/sh
# submit.sh - run the sweep in mc.env on Slurm: the job array of its
# shards, then the merge, which starts only when every shard has
# succeeded.  Run it in a folder every node sees, holding mc.env and
# these scripts: sh submit.sh.  When a shard fails, Slurm cancels the
# merge (--kill-on-invalid-dep) instead of leaving it pending forever;
# README "Sweeps on a cluster" says how to run the shard and the merge
# again.
set -eu
. ./mc.env
# --parsable prints "JOBID" or "JOBID;CLUSTER"
array=$(sbatch --parsable --array=1-"$SHARDS" mc-array.sh)
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" \
	--kill-on-invalid-dep=yes mc-merge.sh)
merge=${merge%%;*}
echo "array job $array: $SHARDS shards; merge job $merge after them"
