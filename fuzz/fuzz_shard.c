/*
 * fuzz_shard.c - sweep shard files (`sweep --shard K/N --csv FILE')
 * merged as `sweep --merge FILE...' merges them (as_sweep_merge), on the
 * built-in scenario as the seeds were written from it.  The input is up
 * to four shard files split at "%%" lines (the merge checks them against
 * each other: the same header, each shard once, its rows in place); a
 * merge that is accepted is then read as `sweep --merge' prints it: its
 * CSV rows, its summary and each point's.
 */
#include "fuzz.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"

#define FZ_SHARD_FILES 4

static as_scenario *fz_base;

/* What the merged sweep says, as sweep_out.c and cmd-sweep.c ask it. */
static void fz_shard_read(const as_sweep *sw)
{
	char buf[8192];
	as_sweep_summary s;
	long rows = as_sweep_rows(sw);

	if (rows < 0 || rows > as_sweep_count(sw))
		abort();   /* more rows than the sweep it rebuilt makes */
	(void)as_sweep_csv_header(sw, buf, sizeof buf);
	for (long i = 0; i < rows; i++) {
		(void)as_sweep_csv_row(sw, i, buf, sizeof buf);
		(void)as_sweep_metrics(sw, i);
	}
	as_sweep_summarize(sw, &s);
	for (int g = 0, n = as_sweep_points(sw); g < n; g++) {
		(void)as_sweep_point_label(sw, g, buf, sizeof buf);
		as_sweep_summarize_point(sw, g, &s);
	}
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char name[FZ_SHARD_FILES][1024], faults[2048], err[1024];
	const char *files[FZ_SHARD_FILES], *dir = fz_tmpdir();
	const uint8_t *p = data, *end = data + size;
	as_sweep *sw;
	int n = 0;

	if (fz_base == NULL &&
	    (fz_base = as_scenario_new_default(err, sizeof err)) == NULL) {
		fprintf(stderr, "fuzz_shard: the built-in scenario: %s\n", err);
		abort();
	}
	if (dir == NULL)
		return 0;
	/* part k ends at a line "%%" (the last part at the input's end) */
	while (n < FZ_SHARD_FILES) {
		const uint8_t *q = p;
		size_t len;

		while (q < end && !(end - q >= 3 && q[0] == '%' && q[1] == '%' &&
		                    q[2] == '\n' && (q == data || q[-1] == '\n')))
			q++;
		len = (size_t)(q - p);
		if (n == FZ_SHARD_FILES - 1)
			len = (size_t)(end - p);   /* the last takes the rest */
		snprintf(name[n], sizeof name[n], "%s/s%d.csv", dir, n + 1);
		if (fz_write(dir, name[n] + strlen(dir) + 1, p, len) != 0)
			return 0;
		files[n] = name[n];
		n++;
		if (q >= end || n == FZ_SHARD_FILES)
			break;
		p = q + 3;
	}
	sw = as_sweep_merge(fz_base, n, files, faults, sizeof faults, err,
	                    sizeof err);
	if (sw != NULL) {
		if (memchr(faults, '\0', sizeof faults) == NULL)
			abort();   /* the faults text left unterminated */
		fz_shard_read(sw);
		as_sweep_free(sw);
	} else if (memchr(err, '\0', sizeof err) == NULL || err[0] == '\0') {
		abort();   /* refused without saying why */
	}
	if (getenv("FUZZ_SHOW") != NULL)
		printf("%s\n", sw != NULL ? "merged" : err);
	return 0;
}
