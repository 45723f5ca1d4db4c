#!/bin/sh
# A sweep run as shards in separate processes, in parallel (GNU parallel
# when installed, else xargs -P 2), and merged is the unsharded sweep:
# its summary and grid points byte for byte (cmp) and its CSV row for
# row; a shard written to standard output (--csv -, as a Slurm job's
# output file) merges the same; so does a campaign sweep's.  Then the merge's refusals at the command
# line: a shard of another sweep, a missing shard, a truncated file.
# Needs no terminal.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-shard.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1

sweep='sweep tank.pressure=18..30/3 engine.crank_angle=uniform(0,720) friction.static_scale=normal(1,0.1) --starts 4 --seed 11'
n=3

"$airstart" -q -c "$sweep --csv whole.csv" >whole.out 2>whole.err ||
	{ cat whole.err; exit 1; }

if command -v parallel >/dev/null 2>&1; then
	seq $n | parallel -j 2 "\"$airstart\" -q -c '$sweep --shard {}/$n --csv shard-{}.csv' >note-{}.out"
else
	# the paths reach the shell through its environment: xargs replaces
	# its mark wherever it stands, in a temporary folder's name too
	export airstart sweep n
	seq $n | xargs -P 2 -I {} sh -c '"$airstart" -q -c "$sweep --shard {}/$n --csv shard-{}.csv" >note-{}.out'
fi || { echo "a shard failed"; cat note-*.out; exit 1; }
for k in $(seq $n); do
	[ -s shard-$k.csv ] && [ -s shard-$k.csv.shard ] ||
		{ echo "no shard-$k.csv or its .shard"; exit 1; }
	grep -q "^sweep: shard $k/$n: " note-$k.out ||
		{ echo "shard $k said:"; cat note-$k.out; exit 1; }
done

# any order of the files
"$airstart" -q -c "sweep --merge shard-3.csv shard-1.csv shard-2.csv --csv merged.csv" \
	>merged.out 2>merged.err || { cat merged.err; exit 1; }
cmp whole.out merged.out || { diff whole.out merged.out; exit 1; }
cmp whole.csv merged.csv || { diff whole.csv merged.csv | head; exit 1; }
[ -s merged.err ] && { echo "merge wrote to stderr:"; cat merged.err; exit 1; }
rows=$(($(wc -l <whole.csv) - 1))
[ "$rows" -eq 12 ] || { echo "$rows rows, want 3 points x 4 starts"; exit 1; }

# each shard's FILE holds its rows as the whole sweep's CSV has them: the
# parts' rows together are the whole's (the merge reads FILE.shard)
tail -n +2 whole.csv | sort >rows-whole
for k in $(seq $n); do tail -n +2 shard-$k.csv; done | sort >rows-parts
cmp rows-whole rows-parts || { diff rows-whole rows-parts | head; exit 1; }

# shard 2 again, to standard output: the merge data as in shard-2.csv.shard,
# its note on stderr
"$airstart" -q -c "$sweep --shard 2/$n --csv -" >stdout-2.csv 2>stdout-2.err ||
	{ cat stdout-2.err; exit 1; }
cmp shard-2.csv.shard stdout-2.csv || { diff shard-2.csv.shard stdout-2.csv; exit 1; }
grep -q "^sweep: shard 2/3: 4 of 12 runs" stdout-2.err ||
	{ cat stdout-2.err; exit 1; }

# a campaign sweep, two shards at once: the same summary and CSV
camp='sweep tank.pressure=15,30 --starts 2 --campaign --max 3'
"$airstart" -q -c "$camp --csv cwhole.csv" >cwhole.out || exit 1
export airstart camp
printf '1\n2\n' | xargs -P 2 -I {} sh -c '"$airstart" -q -c "$camp --shard {}/2 --csv cshard-{}.csv"' \
	>/dev/null || exit 1
"$airstart" -q -c "sweep --merge cshard-1.csv cshard-2.csv --csv cmerged.csv" \
	>cmerged.out || exit 1
cmp cwhole.out cmerged.out || { diff cwhole.out cmerged.out; exit 1; }
cmp cwhole.csv cmerged.csv || { diff cwhole.csv cmerged.csv; exit 1; }
grep -q 'starts (campaigns)' cmerged.out || { cat cmerged.out; exit 1; }

# refusals, each naming the file (and line)
refused() {
	want=$1
	shift
	if "$airstart" -q -c "sweep --merge $*" >bad.out 2>bad.err; then
		echo "merge of $* did not fail"
		exit 1
	fi
	grep -Fq -- "$want" bad.err ||
		{ echo "merge of $*: want '$want', got:"; cat bad.err; exit 1; }
}
"$airstart" -q -c "${sweep%--seed 11}--seed 12 --shard 2/$n --csv other-2.csv" \
	>/dev/null || exit 1
refused "other-2.csv.shard:2: '# seed 12' is not '# seed 11' as in shard-1.csv.shard:2" \
	shard-1.csv other-2.csv shard-3.csv
refused "shard 2/3 is missing" shard-1.csv shard-3.csv
head -c $(($(wc -c <shard-2.csv.shard) - 25)) shard-2.csv.shard >cut-2.csv
refused "cut-2.csv:14: the last line has no end: the file is truncated" \
	shard-1.csv cut-2.csv shard-3.csv
head -n 11 shard-2.csv.shard >short-2.csv
refused "short-2.csv:11: the file ends after 1 of the shard's 4 rows" \
	shard-1.csv short-2.csv shard-3.csv
exit 0
