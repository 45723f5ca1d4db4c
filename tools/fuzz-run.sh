#!/bin/sh
# Run each fuzz target for SECONDS on its corpus, one after the other
# (one job each: the machine is shared), and say for each how many inputs
# it ran and how many edges it covered.  A finding (crash, leak, sanitizer
# report, timeout, out of memory) leaves its input in
# BUILD/findings/NAME/ and the log's end on the output, and fails.
# With FUZZ_SEED set in the environment every target draws its mutations
# from that seed: CI does, so that its few seconds are a prefix of what a
# longer run with the same seed tried (a slower machine runs fewer of the
# same inputs, not others), and a finding there is one found here first.
# Without it libFuzzer picks a seed of its own each run, to explore.
# Usage: sh tools/fuzz-run.sh BUILD SECONDS NAME...
b=$1
secs=$2
shift 2
bad=0
mkdir -p "$b/log"
for name; do
	mkdir -p "$b/findings/$name"
	log=$b/log/$name.log
	# stdin is /dev/null: nothing a target runs may wait on a terminal
	"$b/fuzz/fuzz_$name" ${FUZZ_SEED:+-seed="$FUZZ_SEED"} \
		-max_total_time="$secs" -timeout=25 \
		-rss_limit_mb=2048 -print_final_stats=1 -dict="$b/airstart.dict" \
		-artifact_prefix="$b/findings/$name/" "$b/corpus/$name" \
		</dev/null >"$log" 2>&1
	rc=$?
	runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
	cov=$(sed -n 's/.* cov: \([0-9]*\) .*/\1/p' "$log" | tail -n 1)
	if [ "$rc" -eq 0 ]; then
		echo "fuzz $name: ${runs:-?} inputs in $secs s, ${cov:-?} edges, no finding"
	else
		echo "FAIL fuzz $name: exit status $rc after ${runs:-?} inputs; the input is in $b/findings/$name/"
		tail -n 40 "$log" | sed 's/^/    /'
		bad=1
	fi
done
exit $bad
