#!/bin/sh
# The pictures `plot' writes, read as a report's reader would get them:
# PNG and PDF by their magic bytes, sizes and (where installed) file(1)
# and pdfinfo(1); the SVGs parsed (xmllint, then tests/repl/plot_check.py),
# which checks that a failed start is a failure's mark with its legend
# entry and never a vertex of a line, that a trace marks its events, that
# a histogram's counts add up, and that a map's failed cells are crosses.
# Needs no terminal.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-plotf.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "$*"; exit 1; }

"$airstart" -q -c "start; run
plot speed,bottle --png $tmp/a.png --pdf $tmp/a.pdf --svg $tmp/a.svg
sweep tank.pressure=12..30/7 control.mode=onoff,pid
plot sweep air_used_kg --svg $tmp/s.svg --png $tmp/s.png
sweep tank.pressure=12..30/4 tank.volume=0.5..2/3
plot map air_used_kg --svg $tmp/m.svg --pdf $tmp/m.pdf
sweep engine.crank_angle=uniform(0,720) tank.pressure=normal(15.5,1) --starts 80 --seed 3
plot hist air_used_kg --svg $tmp/h.svg; plot cdf air_used_kg --svg $tmp/c.svg" \
	</dev/null >"$tmp/out" 2>"$tmp/err" || { cat "$tmp/err"; exit 1; }

# PNG: the signature, its header's 1600 x 1000, more than a blank page
for f in a s; do
	head -c 8 "$tmp/$f.png" | od -An -tx1 | tr -d ' \n' |
		grep -qx '89504e470d0a1a0a' || fail "$f.png: no PNG signature"
	size=$(wc -c <"$tmp/$f.png")
	[ "$size" -gt 20000 ] || fail "$f.png: $size bytes, too few for a plot"
	dims=$(od -An -tu1 -j16 -N8 "$tmp/$f.png" | tr -s ' ' | sed 's/^ //')
	[ "$dims" = "0 0 6 64 0 0 3 232" ] || fail "$f.png: IHDR $dims, not 1600 x 1000"
	if command -v file >/dev/null 2>&1; then
		file "$tmp/$f.png" | grep -q 'PNG image data, 1600 x 1000' ||
			fail "file: $(file "$tmp/$f.png")"
	fi
done
# PDF: the header, the trailer, a page of 800 x 500 pt
for f in a m; do
	head -c 5 "$tmp/$f.pdf" | grep -q '%PDF-' || fail "$f.pdf: no %PDF header"
	tail -c 16 "$tmp/$f.pdf" | grep -q '%%EOF' || fail "$f.pdf: no %%EOF"
	grep -aq 'MediaBox \[ *0 0 800 500 *\]' "$tmp/$f.pdf" ||
		fail "$f.pdf: no 800 x 500 pt page"
	size=$(wc -c <"$tmp/$f.pdf")
	[ "$size" -gt 5000 ] || fail "$f.pdf: $size bytes"
	if command -v pdfinfo >/dev/null 2>&1; then
		pdfinfo "$tmp/$f.pdf" | grep -q '^Pages: *1$' || fail "pdfinfo: not one page"
	fi
done
for f in a s m h c; do
	xmllint --noout "$tmp/$f.svg" || fail "$f.svg is not well-formed XML"
done
python3 "$here/plot_check.py" "$tmp" || exit 1

# an unwritable PNG says where and why, and the session's status says so
"$airstart" -q -c "start; run 1 s; plot speed --png $tmp/no/such/dir.png" \
	</dev/null >/dev/null 2>"$tmp/err2" && fail "a PNG into no folder succeeded"
grep -q "plot: $tmp/no/such/dir.png" "$tmp/err2" || fail "error: $(cat "$tmp/err2")"
exit 0
