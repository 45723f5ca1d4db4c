/*
 * sweep_merge.c - the shard files of one sweep read back into the whole
 * sweep's rows.  The sweep is rebuilt from the first file's header (its
 * specs, seed and runs per point), so every row's parameters are drawn
 * again here and must equal the file's, and the metrics are read at the
 * full precision the shard wrote: the rows are then the unsharded run's
 * bit for bit, and sweep_out.c prints the same CSV and summary from them.
 * Everything that does not fit is refused with the file and line.
 */
#include "sim/sweep_impl.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/files.h"
#include "sim/units.h"

#define MERGE_MAX_FIELDS (SWEEP_MAX_PARAMS + 64)

typedef struct merge_file {
	const char *path;
	FILE *fp;
	long line;           /* of the last line read */
	char *buf;           /* that line, without its newline */
	size_t cap;
	int k, n;            /* shard k/n */
} merge_file;

typedef struct merge {
	as_sweep *sw;        /* built from the first header */
	char head[SWEEP_MAX_PARAMS + 16][4096]; /* the first file's header */
	int nhead;           /* its lines after the shard line, columns last */
	const char *first;   /* the first file's name */
	const char **shard_of; /* [n]: the file that gave shard k+1 */
	int n;
	long total;
	int max_starts;      /* a campaign's starts at most (its header's) */
	char *err;
	size_t errlen;
} merge;

/* The next line into f->buf without its newline: 1, 0 at the end, -1
 * (err set) when it has no newline, the mark of a file cut short. */
static int
merge_line(merge *mg, merge_file *f)
{
	ssize_t got = getline(&f->buf, &f->cap, f->fp);

	if (got < 0)
		return 0;
	f->line++;
	if (got == 0 || f->buf[got - 1] != '\n') {
		snprintf(mg->err, mg->errlen, "%s:%ld: the last line has no end: "
		         "the file is truncated (did its shard finish?)", f->path,
		         f->line);
		return -1;
	}
	f->buf[got - 1] = '\0';
	return 1;
}

/* Split a CSV line in place (quoted fields with doubled quotes, as
 * csvbuf_word writes them).  Returns the field count, or -1 for a quote
 * left open. */
static int
merge_split(char *s, char *field[], int max)
{
	int n = 0;

	for (;;) {
		char *out = s;

		if (n == max)
			return max + 1;
		field[n++] = s;
		if (*s == '"') {
			/* unquoted over itself, from the opening quote on */
			for (s++;; s++) {
				if (*s == '\0')
					return -1;
				if (*s == '"' && s[1] == '"')
					*out++ = *++s;
				else if (*s == '"')
					break;
				else
					*out++ = *s;
			}
			s++;
			if (*s != ',' && *s != '\0')
				return -1;
		} else {
			while (*s != ',' && *s != '\0')
				s++;
			out = s;
		}
		if (*s == '\0') {
			*out = '\0';
			return n;
		}
		*out = '\0';
		s++;
	}
}

static int
merge_fail(merge *mg, const merge_file *f, const char *what)
{
	snprintf(mg->err, mg->errlen, "%s:%ld: %s", f->path, f->line, what);
	return -1;
}

/* The sweep of the first file's header, from its "# KEY VALUE" lines. */
static int
merge_build(merge *mg, const as_scenario *sc, const merge_file *f)
{
	char why[4096];
	unsigned long long seed = 0, starts = 0;
	long rows = -1;
	int max = 0;
	as_sweep *sw = as_sweep_new(sc);
	as_campaign_opts o;

	if (sw == NULL) {
		snprintf(mg->err, mg->errlen, "sweep --merge: out of memory");
		return -1;
	}
	mg->sw = sw;
	for (int h = 0; h < mg->nhead - 1; h++) {
		const char *l = mg->head[h];

		if (sscanf(l, "# seed %llu", &seed) == 1 ||
		    sscanf(l, "# starts %llu", &starts) == 1 ||
		    sscanf(l, "# rows %ld", &rows) == 1 ||
		    sscanf(l, "# campaign max %d", &max) == 1)
			continue;
		if (strncmp(l, "# spec ", 7) == 0 &&
		    as_sweep_add(sw, l + 7, why, sizeof why) != 0) {
			snprintf(mg->err, mg->errlen, "%s:%d: %s", f->path, h + 2, why);
			return -1;
		}
	}
	if (starts < 1 || starts > 1000000 || rows < 0) {
		snprintf(mg->err, mg->errlen, "%s: the header has no '# starts' or "
		         "'# rows' line: not a whole shard header", f->path);
		return -1;
	}
	as_sweep_set_seed(sw, (uint64_t)seed);
	as_sweep_set_repeat(sw, (int)starts);
	as_campaign_opts_default(&o);
	mg->max_starts = o.max_starts;
	if (max > 0) {
		o.max_starts = max;
		mg->max_starts = max;
		as_sweep_set_campaign(sw, &o);
	}
	if (as_sweep_count(sw) != rows) {
		snprintf(mg->err, mg->errlen, "%s: the header says %ld rows, its "
		         "specs make %ld", f->path, rows, as_sweep_count(sw));
		return -1;
	}
	if (shard_metrics_known(mg->err, mg->errlen) != 0)
		return -1;
	shard_columns(sw, why, sizeof why);
	if (strcmp(why, mg->head[mg->nhead - 1]) != 0) {
		snprintf(mg->err, mg->errlen, "%s:%d: the columns are not this "
		         "build's for the header's specs (want '%.200s')", f->path,
		         mg->nhead + 1, why);
		return -1;
	}
	mg->total = rows;
	sw->rows = calloc((size_t)rows + 1, sizeof sw->rows[0]);
	if (sw->rows == NULL) {
		snprintf(mg->err, mg->errlen, "sweep --merge: out of memory for "
		         "%ld runs", rows);
		return -1;
	}
	sw->nrows = rows;
	return 0;
}

/* The shard line and the header after it, checked against the first
 * file's (or, for the first, kept and turned into the sweep). */
static int
merge_header(merge *mg, const as_scenario *sc, merge_file *f,
             char *faults, size_t flen)
{
	char tail;
	int h, rc, first = mg->sw == NULL;

	rc = merge_line(mg, f);
	if (rc < 0)
		return -1;
	if (rc == 0 || strncmp(f->buf, SHARD_MAGIC " ", strlen(SHARD_MAGIC) + 1)
	               != 0 ||
	    sscanf(f->buf + strlen(SHARD_MAGIC), " %d/%d%c", &f->k, &f->n,
	           &tail) != 2)
		return merge_fail(mg, f, "not a sweep shard file (it should begin "
		                  "'" SHARD_MAGIC " K/N'; give the files that "
		                  "sweep --shard K/N --csv FILE wrote)");
	if (f->n < 1 || f->k < 1 || f->k > f->n || f->n > SWEEP_MAX_ROWS)
		return merge_fail(mg, f, "shard K/N needs 1 <= K <= N (N at most "
		                  "1000000)");
	for (h = 0;; h++) {
		if ((rc = merge_line(mg, f)) < 0)
			return -1;
		if (rc == 0)
			return merge_fail(mg, f, "the file ends inside its header: "
			                  "truncated");
		if (first) {
			if (h == (int)(sizeof mg->head / sizeof mg->head[0]) ||
			    strlen(f->buf) >= sizeof mg->head[0])
				return merge_fail(mg, f, "header too long");
			snprintf(mg->head[h], sizeof mg->head[0], "%s", f->buf);
			mg->nhead = h + 1;
		} else if (h >= mg->nhead || strcmp(f->buf, mg->head[h]) != 0) {
			snprintf(mg->err, mg->errlen, "%s:%ld: '%.120s' is not '%.120s' "
			         "as in %s:%d: shards of different sweeps cannot be "
			         "merged", f->path, f->line, f->buf,
			         h < mg->nhead ? mg->head[h] : "(its columns)",
			         mg->first, h + 2);
			return -1;
		}
		if (f->buf[0] != '#')
			break;   /* the column line ends the header */
		if (first && strncmp(f->buf, "# faults ", 9) == 0)
			snprintf(faults, flen, "%s", f->buf + 9);
	}
	if (!first && h + 1 != mg->nhead)
		return merge_fail(mg, f, "the header is shorter than the first "
		                  "file's: shards of different sweeps");
	if (first) {
		mg->first = f->path;
		mg->n = f->n;
		mg->shard_of = calloc((size_t)f->n, sizeof mg->shard_of[0]);
		if (mg->shard_of == NULL) {
			snprintf(mg->err, mg->errlen, "sweep --merge: out of memory");
			return -1;
		}
		if (merge_build(mg, sc, f) != 0)
			return -1;
	} else if (f->n != mg->n) {
		snprintf(mg->err, mg->errlen, "%s:1: shard %d/%d, but %s is a "
		         "shard of %d: shards of different splits cannot be "
		         "merged", f->path, f->k, f->n, mg->first, mg->n);
		return -1;
	}
	if (mg->shard_of[f->k - 1] != NULL) {
		snprintf(mg->err, mg->errlen, "%s:1: shard %d/%d again (%s is "
		         "that shard already): give each shard once", f->path, f->k,
		         f->n, mg->shard_of[f->k - 1]);
		return -1;
	}
	mg->shard_of[f->k - 1] = f->path;
	return 0;
}

/* A number field as the shard wrote it: empty for "not reached". */
static int
merge_number(const char *s, double *v)
{
	char *end;

	if (*s == '\0') {
		*v = NAN;
		return 0;
	}
	errno = 0;
	*v = strtod(s, &end);
	return *end == '\0' && end != s ? 0 : -1;
}

/* A ';'-separated list of n entries (n >= 0: "" is none) in place. */
static int
merge_list(char *s, int n, char *item[])
{
	int k = 0;

	if (n == 0)
		return *s == '\0' ? 0 : -1;
	for (;;) {
		item[k++] = s;
		s = strchr(s, ';');
		if (s == NULL)
			return k == n ? 0 : -1;
		*s++ = '\0';
		if (k == n)
			return -1;
	}
}

/* A campaign row's fields (after its parameters) into c: its figures,
 * and the starts as far as the CSV and the summary read them. */
static int
merge_campaign(merge *mg, merge_file *f, char *field[], as_campaign *c)
{
	char *end, *oend, **succ = NULL, **air = NULL, **tfo = NULL;
	long n = strtol(field[1], &end, 10);
	long ok = strtol(field[0], &oend, 10), made_ok = 0;
	double b0, b1;
	int rc = -1;

	/* a campaign makes at most its header's starts, and its good ones
	 * are among them: the counts are checked before they size anything */
	if (*end != '\0' || end == field[1] || n < 0 || n > mg->max_starts)
		return merge_fail(mg, f, "starts is not a count of at most the "
		                  "header's campaign starts");
	if (*oend != '\0' || oend == field[0] || ok < 0 || ok > n)
		return merge_fail(mg, f, "starts_ok is not a count of at most "
		                  "its starts");
	c->starts_ok = (int)ok;
	c->starts = calloc((size_t)n + 1, sizeof c->starts[0]);
	succ = calloc((size_t)n + 1, sizeof *succ);
	air = calloc((size_t)n + 1, sizeof *air);
	tfo = calloc((size_t)n + 1, sizeof *tfo);
	if (c->starts == NULL || succ == NULL || air == NULL || tfo == NULL) {
		snprintf(mg->err, mg->errlen, "sweep --merge: out of memory");
		goto out;
	}
	c->n = (int)n;
	if (merge_number(field[2], &c->air_used_kg) != 0 ||
	    merge_number(field[3], &c->air_used_m3) != 0 ||
	    merge_number(field[4], &b0) != 0 || merge_number(field[5], &b1) != 0 ||
	    merge_list(field[6], c->n, succ) != 0 ||
	    merge_list(field[7], c->n, air) != 0 ||
	    merge_list(field[8], c->n, tfo) != 0) {
		merge_fail(mg, f, "a campaign's figures are not numbers, or its "
		           "lists not one entry per start");
		goto out;
	}
	for (int k = 0; k < c->n; k++) {
		as_metrics *m = &c->starts[k].m;

		m->started = m->ended = 1;
		m->success = strcmp(succ[k], "1") == 0;
		if ((!m->success && strcmp(succ[k], "0") != 0) ||
		    merge_number(air[k], &m->air_used_kg) != 0 ||
		    merge_number(tfo[k], &m->t_fuel_on_s) != 0) {
			merge_fail(mg, f, "a start's success, air or time to fuel-on "
			           "is not a number");
			goto out;
		}
		m->bottle_start_bar = m->bottle_end_bar = NAN;
		made_ok += m->success;
	}
	if (made_ok != c->starts_ok) {
		merge_fail(mg, f, "starts_ok is not the count of its starts' "
		           "successes");
		goto out;
	}
	if (c->n > 0) {
		c->starts[0].m.bottle_start_bar = b0;
		c->starts[c->n - 1].m.bottle_end_bar = b1;
	}
	rc = 0;
out:
	free(succ);
	free(air);
	free(tfo);
	return rc;
}

/* One row line into row i of the sweep. */
static int
merge_row(merge *mg, merge_file *f, long want)
{
	as_sweep *sw = mg->sw;
	char *field[MERGE_MAX_FIELDS + 1], text[600], *end;
	int nf = merge_split(f->buf, field, MERGE_MAX_FIELDS);
	int ncols = shard_ncols(sw), c;
	sweep_row *row = &sw->rows[want];
	long i;

	if (nf < 0)
		return merge_fail(mg, f, "a quoted field is not closed (a line cut "
		                  "short?)");
	if (nf != ncols) {
		snprintf(text, sizeof text, "%d fields, want %d (a line cut short "
		         "or not of this sweep)", nf, ncols);
		return merge_fail(mg, f, text);
	}
	i = strtol(field[0], &end, 10);
	if (*end != '\0' || end == field[0] || i != want) {
		snprintf(text, sizeof text, "row '%.40s', want row %ld here "
		         "(shard %d/%d holds rows %d, %d, ... in order)", field[0],
		         want, f->k, f->n, f->k - 1, f->k - 1 + f->n);
		return merge_fail(mg, f, text);
	}
	sweep_row_values(sw, i, row);
	for (int k = 0; k < sw->nparams; k++) {
		char v[256];

		sweep_shard_value(sw, k, row, v, sizeof v);
		/* the file's field is unquoted now: compare with v unquoted */
		if (!sw->par[k].numeric ? strcmp(field[1 + k],
		                                 sw->par[k].word[row->pick[k]]) != 0
		                        : strcmp(field[1 + k], v) != 0) {
			snprintf(text, sizeof text, "%s is %.40s, but row %ld of the "
			         "header's sweep has %s: not drawn by that sweep",
			         sw->par[k].column, field[1 + k], i, v);
			return merge_fail(mg, f, text);
		}
	}
	c = 1 + sw->nparams;
	if (sw->campaign && merge_campaign(mg, f, field + c, &row->c) != 0)
		return -1;
	for (int m = 0; !sw->campaign && m < as_metric_count(); m++, c++) {
		const char *name = as_metric_name(m);
		double *slot = shard_metric_slot(&row->m, name);

		if (strcmp(name, "outcome") == 0) {
			row->m.ended = strcmp(field[c], "none") != 0;
			row->m.success = strcmp(field[c], "success") == 0;
			if (row->m.ended && !row->m.success &&
			    strcmp(field[c], "failure") != 0)
				return merge_fail(mg, f, "outcome is not none, success "
				                  "or failure");
		} else if (strcmp(name, "reason") == 0) {
			snprintf(row->m.reason, sizeof row->m.reason, "%s", field[c]);
		} else if (slot == NULL || merge_number(field[c], slot) != 0) {
			snprintf(text, sizeof text, "%s: '%.40s' is not a number",
			         name, field[c]);
			return merge_fail(mg, f, text);
		}
	}
	/* a single start always runs to an outcome: "none" is a start the
	 * interlocks refused, which was never made */
	row->m.started = row->m.ended;
	row->done = 1;
	return 0;
}

static int
merge_file_rows(merge *mg, merge_file *f)
{
	long have = 0, rows = sweep_shard_rows(mg->total, f->k, f->n);
	int rc;
	char why[200];

	while ((rc = merge_line(mg, f)) > 0) {
		if (have == rows)
			return merge_fail(mg, f, "a row past the shard's last: not "
			                  "of the header's sweep");
		if (merge_row(mg, f, f->k - 1 + have * f->n) != 0)
			return -1;
		have++;
	}
	if (rc < 0)
		return -1;
	if (have < rows) {
		snprintf(why, sizeof why, "the file ends after %ld of the shard's "
		         "%ld rows: truncated (did shard %d/%d finish?)", have, rows,
		         f->k, f->n);
		return merge_fail(mg, f, why);
	}
	return 0;
}

static int
merge_one(merge *mg, const as_scenario *sc, merge_file *f, char *faults,
          size_t flen)
{
	int rc;

	char why[1024];

	f->fp = as_file_read(f->path, AS_READ_MAX, why, sizeof why);
	if (f->fp == NULL) {
		snprintf(mg->err, mg->errlen, "sweep --merge: cannot read %s",
		         why);
		return -1;
	}
	rc = merge_header(mg, sc, f, faults, flen);
	if (rc == 0)
		rc = merge_file_rows(mg, f);
	if (rc == 0 && ferror(f->fp)) {
		snprintf(mg->err, mg->errlen, "sweep --merge: reading %s failed",
		         f->path);
		rc = -1;
	}
	fclose(f->fp);
	free(f->buf);
	return rc;
}

as_sweep *
as_sweep_merge(const as_scenario *sc, int nfiles, const char *const files[],
               char *faults, size_t flen, char *err, size_t errlen)
{
	merge *mg = calloc(1, sizeof *mg);
	as_sweep *sw = NULL;
	int i, rc = 0;
	/* a shard written to a file has its merge data in FILE.shard beside
	 * the CSV; FILE itself is read when it is the shard data (a shard
	 * written to the standard output) */
	char (*side)[4104] = calloc(nfiles > 0 ? (size_t)nfiles : 1,
	                            sizeof *side);

	if (mg == NULL || side == NULL) {
		free(mg);
		free(side);
		snprintf(err, errlen, "sweep --merge: out of memory");
		return NULL;
	}
	mg->err = err;
	mg->errlen = errlen;
	if (flen > 0)
		faults[0] = '\0';
	if (nfiles < 1) {
		snprintf(err, errlen, "sweep --merge: give the shard files");
		rc = -1;
	}
	for (i = 0; rc == 0 && i < nfiles; i++) {
		merge_file f;

		memset(&f, 0, sizeof f);
		snprintf(side[i], sizeof side[i], "%s.shard", files[i]);
		f.path = access(side[i], R_OK) == 0 ? side[i] : files[i];
		rc = merge_one(mg, sc, &f, faults, flen);
	}
	for (i = 0; rc == 0 && i < mg->n; i++) {
		if (mg->shard_of[i] == NULL) {
			snprintf(err, errlen, "sweep --merge: shard %d/%d is missing "
			         "(%d files given; every shard 1..%d is needed)", i + 1,
			         mg->n, nfiles, mg->n);
			rc = -1;
		}
	}
	if (rc == 0) {
		sw = mg->sw;
		mg->sw = NULL;
	}
	as_sweep_free(mg->sw);
	free(mg->shard_of);
	free(mg);
	free(side);
	return sw;
}
