#!/bin/sh
# slurm.sh - the README's Slurm recipe (tools/slurm/) on a real Slurm: a
# single-node cluster (Debian's slurm-wlm and munge) started here as root
# from its own configuration in a temporary folder, and stopped after.
#   - the README shows each file of tools/slurm/ exactly as shipped;
#   - submit.sh's job array and merge give mc.csv and mc.txt byte for byte
#     what the sweep gives unsharded;
#   - a failed shard cancels the merge (it does not wait forever), and the
#     README's recovery (sbatch --array=K, then the merge again) gives the
#     same bytes.
# The scripts run unchanged; only mc.env's values are made small (4
# shards, 400 starts) and airstart's path is this build's.
# Skips (77) when not root or Slurm is not installed, except under CI=true,
# where the suite must not pass without it.
top=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
bad() { echo "$*"; fail=1; }
skip() {
	if [ "${CI:-}" = true ]; then
		echo "slurm: cannot run under CI: $*"
		exit 1
	fi
	echo "$*"
	exit 77
}

# the README's blocks are the files (checked before any daemon starts)
for f in "$top"/tools/slurm/*; do
	name=tools/slurm/$(basename "$f")
	awk -v name="$name" '
		index($0, "`" name "`") == 1 { on = 1; next }
		on && /^    / { print substr($0, 5); got = 1; next }
		on && got && /^$/ { print ""; next }
		on && got { exit }' "$top/README.md" | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}' >"${TMPDIR:-/tmp}/slurm-readme.$$"
	cmp -s "$f" "${TMPDIR:-/tmp}/slurm-readme.$$" ||
		bad "README: the block after \`$name\` is not the file: $(diff "$f" "${TMPDIR:-/tmp}/slurm-readme.$$" | head -5)"
	rm -f "${TMPDIR:-/tmp}/slurm-readme.$$"
done

[ "$(id -u)" = 0 ] || skip "not root: the test starts munged, slurmctld and slurmd"
for p in munged mungekey slurmctld slurmd sbatch squeue scontrol; do
	command -v "$p" >/dev/null 2>&1 ||
		skip "$p is not installed (Debian: slurm-wlm munge)"
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-slurm.XXXXXX") || exit 1
chmod 755 "$tmp"   # munged wants its socket's folders open to all
host=$(hostname -s)
port=$((20000 + $$ % 20000))
export SLURM_CONF="$tmp/slurm.conf"
stop() {
	scontrol shutdown >/dev/null 2>&1
	for f in slurmd slurmctld munge/munged; do
		[ -f "$tmp/$f.pid" ] && kill "$(cat "$tmp/$f.pid")" 2>/dev/null
	done
	sleep 1
	rm -rf "$tmp"
}
trap stop EXIT INT TERM

mkdir "$tmp/munge" "$tmp/sock" "$tmp/state" "$tmp/spool" "$tmp/work"
chmod 700 "$tmp/munge"
chmod 755 "$tmp/sock"
mungekey --create --keyfile="$tmp/munge/munge.key" || exit 1
munged --socket="$tmp/sock/munge.socket" --key-file="$tmp/munge/munge.key" \
	--log-file="$tmp/munge/munged.log" --pid-file="$tmp/munge/munged.pid" \
	--seed-file="$tmp/munge/munged.seed" || {
	cat "$tmp/munge/munged.log"; exit 1; }
cat >"$SLURM_CONF" <<EOF
ClusterName=airstarttest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$tmp/sock/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
NodeName=$host CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -f "$SLURM_CONF" && slurmd -f "$SLURM_CONF" || {
	cat "$tmp"/*.log; exit 1; }
i=0
until sinfo -h -o %T 2>/dev/null | grep -q idle; do
	i=$((i + 1))
	[ $i -gt 60 ] && { echo "the node never came up"; cat "$tmp"/*.log; exit 1; }
	sleep 0.5
done

# the recipe's files, mc.env made small; and the same sweep unsharded
cd "$tmp/work" || exit 1
cp "$top"/tools/slurm/* .
sed -e 's/^SHARDS=.*/SHARDS=4/' -e 's/--starts 100000/--starts 400/' \
	-e "s|^AIRSTART=.*|AIRSTART=$airstart|" "$top/tools/slurm/mc.env" >mc.env
. ./mc.env
[ "$SHARDS" = 4 ] && case $SWEEP in *'--starts 400 '*) ;; *) false ;; esac ||
	{ echo "mc.env's lines changed: update this test's sed"; exit 1; }
"$airstart" -q -c "$SWEEP --csv $tmp/full.csv" >"$tmp/full.txt" ||
	{ echo "the unsharded sweep failed"; exit 1; }

# wait_gone JOB...: until Slurm no longer queues or runs them (120 s)
wait_gone() {
	i=0
	while squeue -h -j "$(echo "$@" | tr ' ' ,)" 2>/dev/null | grep -q .; do
		i=$((i + 1))
		[ $i -gt 240 ] && { echo "jobs $* still queued: $(squeue)"; return 1; }
		sleep 0.5
	done
}
# state JOB: what Slurm says of it (COMPLETED, CANCELLED, FAILED, ...)
state() {
	scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' '
}
same_as_unsharded() {  # WHAT
	cmp -s mc.csv "$tmp/full.csv" || bad "$1: mc.csv differs from the unsharded sweep's CSV"
	cmp -s mc.txt "$tmp/full.txt" || bad "$1: mc.txt differs: $(diff mc.txt "$tmp/full.txt" | head -5)"
}

sh submit.sh >submit.out || { echo "submit.sh failed: $(cat submit.out)"; exit 1; }
array=$(sed -n 's/^array job \([0-9]*\): 4 shards; merge job \([0-9]*\) after them$/\1/p' submit.out)
merge=$(sed -n 's/^array job \([0-9]*\): 4 shards; merge job \([0-9]*\) after them$/\2/p' submit.out)
[ -n "$array" ] && [ -n "$merge" ] || { echo "submit.sh said: $(cat submit.out)"; exit 1; }
wait_gone "$array" "$merge" || exit 1
[ "$(state "$merge")" = "COMPLETED " ] || bad "the merge job: $(state "$merge")"
[ -f "shard-${array}_4.log" ] || bad "no log shard-${array}_4.log: $(ls)"
same_as_unsharded "the job array and merge"

# a shard that fails: its CSV cannot be written (a folder in its place)
rm -f shard-* mc.csv mc.txt merge-*.log
mkdir shard-3.csv
sh submit.sh >submit.out || { echo "submit.sh failed: $(cat submit.out)"; exit 1; }
array=$(sed -n 's/^array job \([0-9]*\):.*/\1/p' submit.out)
merge=$(sed -n 's/.*merge job \([0-9]*\) after them$/\1/p' submit.out)
wait_gone "$array" "$merge" || bad "the merge waits for ever after a failed shard"
case $(state "$merge") in
CANCELLED*) ;;
*) bad "after a failed shard the merge job is $(state "$merge"), not cancelled" ;;
esac
[ -f mc.csv ] && bad "a merge ran without shard 3"
# the README's recovery: the shard again, then the merge after it
rmdir shard-3.csv
again=$(sbatch --parsable --array=3 mc-array.sh) || bad "sbatch --array=3 failed"
again=${again%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$again" mc-merge.sh)
merge=${merge%%;*}
wait_gone "$again" "$merge" || exit 1
[ "$(state "$merge")" = "COMPLETED " ] || bad "the merge after the recovery: $(state "$merge")"
same_as_unsharded "after recovering shard 3"
exit $fail
