/*
 * fuzz_units.c - the value-with-unit parser.  Input: a byte choosing the
 * quantity, a byte choosing its default unit (the one a bare number is
 * read in) among those it accepts, then the text ("24.9 bar").  Beyond
 * not crashing, a value it accepts must be finite, and must come back bit
 * for bit through what the scenario saver writes: the shortest decimal
 * text, and the exact display value in each of the quantity's units read
 * again with that unit.  A failure is a finding (abort).
 */
#include "fuzz.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/units.h"

/* The n-th space-separated word of list into w (n wraps); "" if none.
 * Returns the number of words. */
static unsigned fz_word(const char *list, unsigned n, char *w, size_t len)
{
	unsigned count = 0, k;
	const char *p;

	for (p = list; *p; p++)
		count += (p == list || p[-1] == ' ') && *p != ' ';
	w[0] = '\0';
	if (count == 0)
		return 0;
	n %= count;
	for (p = list, k = 0; *p; p++) {
		if (!((p == list || p[-1] == ' ') && *p != ' '))
			continue;
		if (k++ == n) {
			size_t m = strcspn(p, " ");
			snprintf(w, len, "%.*s", (int)m, p);
			break;
		}
	}
	return count;
}

static void fz_fail(const char *what, as_quantity q, const char *text,
                    double si, const char *more)
{
	fprintf(stderr, "fuzz: %s: %s '%s' -> %.17g SI (%s)\n", what,
	        as_quantity_name(q), text, si, more);
	abort();
}

/* Every unit of q: the exact display value, written and read back. */
static void fz_back(as_quantity q, const char *text, double si)
{
	const char *list = as_unit_list(q);
	char unit[48], num[64], again[128], err[512];
	double out, si2;
	unsigned i, count = fz_word(list, 0, unit, sizeof unit);

	for (i = 0; i < count; i++) {
		fz_word(list, i, unit, sizeof unit);
		if (unit_display_exact(q, unit, si, &out) != 0)
			continue;   /* no such double: the saver writes SI */
		unit_shortest(out, num, sizeof num);
		snprintf(again, sizeof again, "%s %s", num, unit);
		if (as_unit_parse(q, unit, again, &si2, err, sizeof err) != 0)
			fz_fail("display value refused", q, text, si, err);
		if (si2 != si)
			fz_fail("display value reads back different", q, text,
			        si, again);
	}
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	as_quantity q;
	char unit[48], num[64], err[512], *text;
	double si = 0.0, back, x;
	size_t n;

	if (size < 2)
		return 0;
	q = (as_quantity)(data[0] % AS_QTY_COUNT_);
	fz_word(as_unit_list(q), data[1], unit, sizeof unit);
	if ((text = fz_cstring(data + 2, size - 2)) == NULL)
		return 0;
	n = unit_scan_number(text, &x);
	if (n > strlen(text) || (n > 0 && !isfinite(x)))
		fz_fail("unit_scan_number", q, text, x, "length or value");
	if (unit_parse_named(q, unit, "fuzz.value", text, &si,
	                     err, sizeof err) == 0) {
		if (!isfinite(si))
			fz_fail("not finite", q, text, si, unit);
		unit_shortest(si, num, sizeof num);
		back = strtod(num, NULL);
		if (back != si)
			fz_fail("shortest text reads back different", q, text,
			        si, num);
		fz_back(q, text, si);
	}
	free(text);
	return 0;
}
