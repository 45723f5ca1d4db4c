/*
 * test_sweep_shard.c - a sweep split into shards and merged back is the
 * unsharded sweep: the same rows at full precision, the same CSV, the same
 * summary and grid points, whatever the number of shards (empty shards
 * included); and a merge refuses what is not one whole sweep.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/campaign.h"

/* A list of words, a grid and a draw: every kind of column a shard
 * writes (and the onoff rows leave effort_bar_s empty, not reached). */
static const char *const specs[] = {
	"control.mode=onoff,pid", "tank.pressure=18..28/2",
	"engine.crank_angle=uniform(0,720)"
};
#define NSPECS 3
#define REPEAT 2
#define NROWS (2 * 2 * REPEAT)

static char tmpdir[256];

static int
setup(void **state)
{
	(void)state;
	snprintf(tmpdir, sizeof tmpdir, "%s/airstart-shard.XXXXXX",
	         getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
	return mkdtemp(tmpdir) == NULL ? -1 : 0;
}

static int
teardown(void **state)
{
	char cmd[300];

	(void)state;
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
	return system(cmd) == 0 ? 0 : -1;
}

/* Rows campaigns of at most 3 starts instead of single starts. */
static int campaigns;

static as_sweep *
build(const as_scenario *sc, long seed, int k, int n)
{
	as_sweep *sw = as_sweep_new(sc);
	as_campaign_opts o;
	char err[512];

	assert_non_null(sw);
	for (int i = 0; i < NSPECS; i++)
		if (as_sweep_add(sw, specs[i], err, sizeof err) != 0)
			fail_msg("%s: %s", specs[i], err);
	as_sweep_set_repeat(sw, REPEAT);
	as_sweep_set_seed(sw, (uint64_t)seed);
	as_sweep_set_threads(sw, 2);
	as_campaign_opts_default(&o);
	o.max_starts = 3;
	as_sweep_set_campaign(sw, campaigns ? &o : NULL);
	if (n > 0 && as_sweep_set_shard(sw, k, n, err, sizeof err) != 0)
		fail_msg("shard %d/%d: %s", k, n, err);
	if (as_sweep_run(sw, NULL, NULL, err, sizeof err) != 0)
		fail_msg("run: %s", err);
	return sw;
}

/* Run shard k/n and write its file; returns the path (static buffer). */
static const char *
write_shard(const as_scenario *sc, long seed, int k, int n, const char *tag)
{
	static char path[8][320];
	static int slot;
	char line[16384], err[256];
	as_sweep *sw = build(sc, seed, k, n);
	char *p = path[slot++ % 8];
	FILE *fp;

	snprintf(p, sizeof path[0], "%s/%s-%d-of-%d.csv", tmpdir, tag, k, n);
	fp = fopen(p, "w");
	assert_non_null(fp);
	if (as_sweep_shard_header(sw, "none", line, sizeof line, err,
	                          sizeof err) < 0)
		fail_msg("header: %s", err);
	fputs(line, fp);
	for (long j = 0; j < as_sweep_rows(sw); j++) {
		as_sweep_shard_row(sw, j, line, sizeof line);
		fputs(line, fp);
	}
	assert_int_equal(fclose(fp), 0);
	as_sweep_free(sw);
	return p;
}

static as_sweep *
merge(const as_scenario *sc, int nfiles, const char *const files[],
      char *err, size_t errlen)
{
	char faults[256];
	as_sweep *sw = as_sweep_merge(sc, nfiles, files, faults, sizeof faults,
	                              err, errlen);

	if (sw != NULL)
		assert_string_equal(faults, "none");
	return sw;
}

static void
same_summary(const as_sweep_summary *a, const as_sweep_summary *b)
{
	assert_int_equal(a->runs, b->runs);
	assert_int_equal(a->starts, b->starts);
	assert_int_equal(a->ok, b->ok);
	assert_int_equal(a->n_fuel_on, b->n_fuel_on);
	for (int q = 0; q < 3; q++) {
		assert_memory_equal(&a->air_kg[q], &b->air_kg[q], sizeof(double));
		assert_memory_equal(&a->t_fuel_on_s[q], &b->t_fuel_on_s[q],
		                    sizeof(double));
		if (!isnan(a->starts_ok[q]) || !isnan(b->starts_ok[q]))
			assert_memory_equal(&a->starts_ok[q], &b->starts_ok[q],
			                    sizeof(double));
	}
}

/* Every row, the CSV, the summary and the grid points of the merge are
 * the unsharded run's. */
static void
same_sweep(const as_sweep *whole, const as_sweep *m)
{
	char a[16384], b[16384];
	as_sweep_summary sa, sb;

	assert_int_equal(as_sweep_rows(m), as_sweep_rows(whole));
	as_sweep_csv_header(whole, a, sizeof a);
	as_sweep_csv_header(m, b, sizeof b);
	assert_string_equal(a, b);
	for (long i = 0; i < as_sweep_rows(whole); i++) {
		as_sweep_shard_row(whole, i, a, sizeof a);
		as_sweep_shard_row(m, i, b, sizeof b);
		assert_string_equal(a, b);
		as_sweep_csv_row(whole, i, a, sizeof a);
		as_sweep_csv_row(m, i, b, sizeof b);
		assert_string_equal(a, b);
	}
	as_sweep_summarize(whole, &sa);
	as_sweep_summarize(m, &sb);
	same_summary(&sa, &sb);
	assert_int_equal(as_sweep_points(m), as_sweep_points(whole));
	for (int g = 0; g < as_sweep_points(whole); g++) {
		as_sweep_point_label(whole, g, a, sizeof a);
		as_sweep_point_label(m, g, b, sizeof b);
		assert_string_equal(a, b);
		as_sweep_summarize_point(whole, g, &sa);
		as_sweep_summarize_point(m, g, &sb);
		same_summary(&sa, &sb);
	}
}

/* Shards 1/3, 2/3, 3/3, merged in any order, are the unsharded sweep. */
static void
test_merge_equals_whole(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sweep *whole = build(sc, 7, 0, 0), *m;
	const char *files[3];
	char err[1024];

	(void)state;
	assert_int_equal(as_sweep_rows(whole), NROWS);
	files[0] = write_shard(sc, 7, 3, 3, "a");
	files[1] = write_shard(sc, 7, 1, 3, "a");
	files[2] = write_shard(sc, 7, 2, 3, "a");
	m = merge(sc, 3, files, err, sizeof err);
	if (m == NULL)
		fail_msg("merge: %s", err);
	same_sweep(whole, m);
	as_sweep_free(m);
	as_sweep_free(whole);
	as_scenario_free(sc);
}

/* The same for a campaign sweep: each row's campaign figures and the
 * starts the summary reads come back from the lists of its line. */
static void
test_campaign_merge(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sweep *whole, *m;
	const char *files[2];
	char own[2][320], err[1024];
	as_sweep_summary s;

	(void)state;
	campaigns = 1;
	whole = build(sc, 4, 0, 0);
	snprintf(own[0], sizeof own[0], "%s", write_shard(sc, 4, 2, 2, "c"));
	snprintf(own[1], sizeof own[1], "%s", write_shard(sc, 4, 1, 2, "c"));
	files[0] = own[0];
	files[1] = own[1];
	m = merge(sc, 2, files, err, sizeof err);
	if (m == NULL)
		fail_msg("merge: %s", err);
	same_sweep(whole, m);
	/* more than one start somewhere, so the lists were lists */
	as_sweep_summarize(m, &s);
	assert_true(s.starts > s.runs);
	as_sweep_free(m);
	as_sweep_free(whole);
	as_scenario_free(sc);
	campaigns = 0;
}

/* Row j of shard K/N is row K-1+jN of the whole sweep, at full precision,
 * for every N: one shard, two, and more shards than rows (the empty ones
 * still count as parts). */
static void
test_rows_whatever_n(void **state)
{
	static const int ns[] = { 1, 2, 5, NROWS + 2 };
	as_scenario *sc = tu_nominal();
	as_sweep *whole = build(sc, 3, 0, 0);
	char a[16384], b[16384], err[1024];

	(void)state;
	for (size_t t = 0; t < sizeof ns / sizeof ns[0]; t++) {
		const char *files[NROWS + 2];
		char *own[NROWS + 2], tag[16];
		int n = ns[t];

		snprintf(tag, sizeof tag, "n%d", n);
		for (int k = 1; k <= n; k++) {
			as_sweep *sh = build(sc, 3, k, n);

			for (long j = 0; j < as_sweep_rows(sh); j++) {
				as_sweep_shard_row(sh, j, a, sizeof a);
				as_sweep_shard_row(whole, k - 1 + j * n, b, sizeof b);
				assert_string_equal(a, b);
			}
			assert_int_equal(as_sweep_rows(sh),
			                 k <= NROWS ? (NROWS - k) / n + 1 : 0);
			as_sweep_free(sh);
		}
		if (n == NROWS + 2) {
			as_sweep *m;

			for (int k = 1; k <= n; k++) {
				own[k - 1] = strdup(write_shard(sc, 3, k, n, tag));
				assert_non_null(own[k - 1]);
				files[k - 1] = own[k - 1];
			}
			m = merge(sc, n, files, err, sizeof err);
			if (m == NULL)
				fail_msg("merge of %d: %s", n, err);
			same_sweep(whole, m);
			as_sweep_free(m);
			for (int k = 0; k < n; k++)
				free(own[k]);
		}
	}
	as_sweep_free(whole);
	as_scenario_free(sc);
}

static void
merge_fails(const as_scenario *sc, int n, const char *const files[],
            const char *says)
{
	char err[1024];
	as_sweep *m = merge(sc, n, files, err, sizeof err);

	if (m != NULL)
		fail_msg("merge did not fail (want '%s')", says);
	if (strstr(err, says) == NULL)
		fail_msg("'%s' does not say '%s'", err, says);
}

/* Copy the first bytes of src to a new file. */
static const char *
cut(const char *src, long bytes, const char *name)
{
	static char path[320];
	char buf[65536];
	FILE *in = fopen(src, "r"), *out;
	size_t got;

	assert_non_null(in);
	got = fread(buf, 1, sizeof buf, in);
	fclose(in);
	assert_true((long)got > bytes);
	snprintf(path, sizeof path, "%s/%s", tmpdir, name);
	out = fopen(path, "w");
	assert_non_null(out);
	fwrite(buf, 1, (size_t)bytes, out);
	fclose(out);
	return path;
}

/* Offset of the start of line n (1-based) of a file. */
static long
line_at(const char *path, int n)
{
	FILE *fp = fopen(path, "r");
	long off = 0;
	int c, line = 1;

	assert_non_null(fp);
	while (line < n && (c = getc(fp)) != EOF) {
		off++;
		line += c == '\n';
	}
	fclose(fp);
	return off;
}

static void
test_merge_refuses(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sweep *sw = as_sweep_new(sc);
	char s1[320], s2[320], s3[320], other[320], err[256];
	const char *f[3];
	long rows_at;

	(void)state;
	assert_int_equal(as_sweep_set_shard(sw, 0, 4, err, sizeof err), -1);
	assert_non_null(strstr(err, "shard K/N needs 1 <= K <= N"));
	assert_int_equal(as_sweep_set_shard(sw, 5, 4, err, sizeof err), -1);
	assert_int_equal(as_sweep_set_shard(sw, 4, 4, err, sizeof err), 0);
	as_sweep_free(sw);

	snprintf(s1, sizeof s1, "%s", write_shard(sc, 5, 1, 3, "r"));
	snprintf(s2, sizeof s2, "%s", write_shard(sc, 5, 2, 3, "r"));
	snprintf(s3, sizeof s3, "%s", write_shard(sc, 6, 3, 3, "r"));
	/* another seed's shard 3 */
	f[0] = s1, f[1] = s2, f[2] = s3;
	merge_fails(sc, 3, f, "shards of different sweeps cannot be merged");
	snprintf(s3, sizeof s3, "%s", write_shard(sc, 5, 3, 3, "r"));
	merge_fails(sc, 2, f, "shard 3/3 is missing");
	f[2] = s1;
	merge_fails(sc, 3, f, "shard 1/3 again");
	/* shard 2 of another split */
	snprintf(other, sizeof other, "%s", write_shard(sc, 5, 2, 4, "r"));
	f[1] = other, f[2] = s3;
	merge_fails(sc, 3, f, "shards of different splits");
	/* truncated: inside a row, and at the end of a row.  Line 1 names
	 * the shard, 5 key lines and a spec line each follow, then the
	 * columns: the first row is line 11, the second 12. */
	rows_at = line_at(s2, 1 + 5 + NSPECS + 1 + 2);
	f[1] = cut(s2, rows_at + 40, "cut-in-row.csv");
	merge_fails(sc, 3, f, "cut-in-row.csv:12: the last line has no end");
	f[1] = cut(s2, rows_at, "cut-at-row.csv");
	merge_fails(sc, 3, f, "cut-at-row.csv:11: the file ends after 1 of "
	            "the shard's 3 rows: truncated");
	f[1] = cut(s2, 30, "cut-header.csv");
	merge_fails(sc, 3, f, "the last line has no end");
	as_scenario_free(sc);
}

/* A reason holding a comma and a quote is quoted in the shard file (as
 * csvbuf_word writes it) and comes back whole. */
static void
test_quoted_reason(void **state)
{
	as_scenario *sc = tu_nominal();
	const char *f[1];
	char path[320], line[16384], err[1024], edited[340];
	static const char plain[] = ",running on its own at ";
	static const char quoted[] = ",\"running, \"\"quoted\"\", its own at ";
	FILE *in, *out;
	as_sweep *m;
	int changed = 0;

	(void)state;
	snprintf(path, sizeof path, "%s", write_shard(sc, 2, 1, 1, "q"));
	snprintf(edited, sizeof edited, "%s.edited", path);
	in = fopen(path, "r");
	out = fopen(edited, "w");
	assert_non_null(in);
	assert_non_null(out);
	while (fgets(line, sizeof line, in) != NULL) {
		char *at = strstr(line, plain), *rest;

		if (at != NULL && !changed) {
			/* ,running on its own at 180 rpm, -> ,"running, ""quoted"",
			 * its own at 180 rpm", */
			rest = strchr(at + 1, ',');
			assert_non_null(rest);
			*at = '\0';
			*rest = '\0';
			fprintf(out, "%s%s%s\",%s", line, quoted,
			        at + strlen(plain), rest + 1);
			changed = 1;
		} else {
			fputs(line, out);
		}
	}
	fclose(in);
	assert_int_equal(fclose(out), 0);
	assert_true(changed);
	f[0] = edited;
	m = merge(sc, 1, f, err, sizeof err);
	if (m == NULL)
		fail_msg("merge: %s", err);
	as_sweep_csv_row(m, 0, line, sizeof line);
	if (strstr(line, quoted) == NULL)
		fail_msg("row 0 '%s' has lost the quoted reason", line);
	as_sweep_free(m);
	as_scenario_free(sc);
}

/* Every metric has its place in a shard row (a metric added to the table
 * and not to the shard writer fails here first). */
static void
test_every_metric(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sweep *sw = build(sc, 1, 1, 8);
	char line[16384], err[256];

	(void)state;
	assert_true(as_sweep_shard_header(sw, "none", line, sizeof line, err,
	                                  sizeof err) > 0);
	for (int i = 0; i < as_metric_count(); i++)
		assert_non_null(strstr(line, as_metric_name(i)));
	as_sweep_free(sw);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_merge_equals_whole),
		cmocka_unit_test(test_rows_whatever_n),
		cmocka_unit_test(test_campaign_merge),
		cmocka_unit_test(test_merge_refuses),
		cmocka_unit_test(test_quoted_reason),
		cmocka_unit_test(test_every_metric),
	};

	return cmocka_run_group_tests(tests, setup, teardown);
}
