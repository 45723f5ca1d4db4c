#!/bin/sh
# mc-merge.sh - join the shards of the sweep in mc.env into mc.csv (the
# table) and mc.txt (the summary), byte for byte what the sweep unsharded
# gives.  submit.sh runs it once every shard has succeeded; the merge
# refuses to start when a shard is missing, and names it.
#SBATCH --job-name=airstart-mc-merge
#SBATCH --output=merge-%j.log
set -eu
. ./mc.env
# the list of shards is made here, on the node, when the job runs: in an
# `sbatch --wrap' the shell would expand it at submission, before any
# shard exists
"$AIRSTART" -q -c "sweep --merge $(echo shard-*.csv) --csv mc.csv" >mc.txt
