/*
 * cmd-sweep.c - `sweep PARAM=SPEC ...': parameters on a grid or drawn from
 * distributions, a start (or a campaign) per run in parallel, the rows as
 * CSV to a file and a summary here.  Progress shows on a terminal only.
 * `--shard K/N' runs one part of the sweep and writes its shard file;
 * `sweep --merge FILE...' reads the parts back and prints what the whole
 * sweep run here would have printed.
 */
#include "cli/cmd.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/campaign.h"
#include "airstart/files.h"
#include "cli/cmd-ensemble.h"
#include "cli/cmd-opt.h"
#include "cli/cmd-sweep-sum.h"
#include "cli/plot-store.h"

static int swp_sweep(cmd_ctx *, int, char **);

static const cmd_opt swp_opt_starts = {
	.name = "--starts", .arg = "N", .kind = CMD_OPT_LONG,
	.lo = 1, .hi = 1000000, .help = "runs per grid point (default 1)",
};
static const cmd_opt swp_opt_campaign = {
	.name = "--campaign", .kind = CMD_OPT_FLAG,
	.help = "each run a consecutive-start campaign",
};
static const cmd_opt swp_opt_max = {
	.name = "--max", .arg = "N", .kind = CMD_OPT_LONG, .lo = 1, .hi = 10000,
	.help = "with --campaign: starts at most per campaign (default 100)",
};
static const cmd_opt swp_opt_seed = {
	.name = "--seed", .arg = "S", .kind = CMD_OPT_LONG,
	.lo = 0, .hi = 2147483647L,
	.help = "seed of the draws: run i draws from S and i (default 1)",
};
static const cmd_opt swp_opt_threads = {
	.name = "--threads", .arg = "T", .kind = CMD_OPT_LONG, .lo = 1, .hi = 256,
	.help = "threads to run on (default one per core; the rows do not "
	        "depend on it)",
};
static const cmd_opt swp_opt_csv = {
	.name = "--csv", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "a row per run to FILE (- for standard output); Ctrl-C keeps "
	        "FILE and writes the rows so far to FILE.partial",
};
static const cmd_opt swp_opt_summary = {
	.name = "--summary", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "the summary as CSV too, a row per grid point with every "
	        "figure's quantiles and 95 % intervals (- for standard output)",
};
static const cmd_opt swp_opt_shard = {
	.name = "--shard", .arg = "K/N", .kind = CMD_OPT_TEXT,
	.help = "run only shard K of N (1 <= K <= N) and write its shard file "
	        "beside --csv FILE",
};
static const cmd_opt swp_opt_merge = {
	.name = "--merge", .arg = "FILE...", .kind = CMD_OPT_FILES,
	.help = "instead of PARAM=SPEC: join the shard files of one sweep and "
	        "print what the whole sweep prints",
};
static const cmd_opt *const swp_opts[] = {
	&swp_opt_starts, &swp_opt_campaign, &swp_opt_max, &swp_opt_seed,
	&swp_opt_threads, &swp_opt_csv, &swp_opt_summary, &cmd_opt_no_faults,
	&swp_opt_shard,
	&swp_opt_merge, &cmd_opt_ensemble, &cmd_opt_ensemble_seed, NULL
};

const cmd_entry cmd_sweep_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"sweep", NULL, "campaigns", 1, -1, "PARAM=SPEC... [OPTION...]",
	"vary parameters on a grid or at random, runs in parallel; "
	"--shard K/N runs a part, --merge FILE... joins the parts, "
	"--ensemble N runs it per drawn member",
	swp_sweep,
	cpl_args_sweep, swp_opts
};

typedef struct swp_args {
	char spec[8][512];      /* PARAM=SPEC, words after it joined */
	int nspec;
	long starts, threads, seed, max;
	int campaign;
	int no_faults;          /* --no-faults: run without the prepared */
	const char *csv;        /* NULL, "-" (here) or a file */
	const char *summary;    /* --summary FILE: NULL, "-" or a file */
	long shard_k, shard_n;  /* --shard K/N; 0/0: the whole sweep */
	int merge;              /* --merge: files[] are shard files */
	const char **files;     /* nfiles words of argv; owned array */
	int nfiles;
	const char *other;      /* an option --merge does not take */
	cmd_ens ens;            /* --ensemble N [--ensemble-seed S] */
} swp_args;

typedef struct swp_progress {
	cmd_ctx *ctx;
	int last_pct;
} swp_progress;

/* On a terminal only, and over itself: \r, never a new line per run. */
static void
swp_show_progress(void *ud, int done, int total)
{
	swp_progress *p = ud;
	int pct = total > 0 ? (int)(100L * done / total) : 100;

	if (pct == p->last_pct && done != total)
		return;
	p->last_pct = pct;
	fprintf(p->ctx->io.err, "\rsweep: %d of %d runs (%d %%)%s", done, total,
	        pct, done == total ? "\n" : "");
	fflush(p->ctx->io.err);
}

/* A word that is not an option or a new PARAM=SPEC continues the last
 * spec: a unit ("15..30/6 bar") or a split "uniform(15, 30)". */
static int
swp_spec_word(cmd_ctx *ctx, swp_args *a, const char *w)
{
	if (strchr(w, '=') != NULL) {
		if (a->nspec == 8)
			return ctx_error(ctx, "sweep: at most 8 parameters");
		snprintf(a->spec[a->nspec++], sizeof a->spec[0], "%s", w);
		return CMD_OK;
	}
	if (a->nspec == 0)
		return ctx_error(ctx, "sweep: '%s': give PARAM=SPEC, for example "
		                 "tank.pressure=15..30/6", w);
	if (strlen(a->spec[a->nspec - 1]) + strlen(w) + 2 >
	    sizeof a->spec[0])
		return ctx_error(ctx, "sweep: spec too long");
	strcat(a->spec[a->nspec - 1], " ");
	strcat(a->spec[a->nspec - 1], w);
	return CMD_OK;
}

/* "K/N" as two numbers; the range is as_sweep_set_shard's to check. */
static int
swp_shard_word(cmd_ctx *ctx, const char *w, swp_args *a)
{
	char *slash, *end;

	a->shard_k = strtol(w, &slash, 10);
	if (slash == w || *slash != '/' ||
	    (a->shard_n = strtol(slash + 1, &end, 10), end == slash + 1) ||
	    *end != '\0')
		return ctx_error(ctx, "sweep: --shard '%s': give K/N, shard K of N "
		                 "(1 <= K <= N), for example --shard 2/8", w);
	if (a->shard_k < 1 || a->shard_k > a->shard_n)
		return ctx_error(ctx, "sweep: --shard %s: shard K/N needs "
		                 "1 <= K <= N", w);
	return CMD_OK;
}

/* A word after --merge that is not an option is a shard file. */
static int
swp_file_word(swp_args *a, const char *w)
{
	a->files[a->nfiles++] = w;
	return CMD_OK;
}

/* What --merge allows: the files and --csv; the sweep is the files'. */
static int
swp_check_merge(cmd_ctx *ctx, const swp_args *a)
{
	if (a->other != NULL)
		return ctx_error(ctx, "sweep --merge: %s is not taken here: the "
		                 "sweep comes from the files' header; give "
		                 "--merge FILE... [--csv FILE] [--summary FILE]",
		                 a->other);
	if (a->nfiles == 0)
		return ctx_error(ctx, "sweep --merge: give the shard files "
		                 "(sweep --shard K/N --csv FILE wrote them)");
	return CMD_OK;
}

static int
swp_parse(cmd_ctx *ctx, int argc, char **argv, swp_args *a)
{
	int i, st;

	memset(a, 0, sizeof *a);
	a->starts = 1;
	a->seed = 1;
	a->max = 100;
	cmd_ens_init(&a->ens);
	a->files = calloc((size_t)argc, sizeof a->files[0]);
	if (a->files == NULL)
		return ctx_error(ctx, "sweep: out of memory");
	for (i = 1; i < argc; i++) {
		const char *w = argv[i];
		cmd_optval v;

		if (strncmp(w, "--", 2) != 0) {
			st = a->merge ? swp_file_word(a, w) :
			     swp_spec_word(ctx, a, w);
			if (st != CMD_OK)
				return st;
			continue;
		}
		if (cmd_opt_read(ctx, "sweep", swp_opts, argc, argv, &i, &v) !=
		    CMD_OK)
			return CMD_ERROR;
		/* --merge takes only the files and --csv: the first other
		 * option is refused once the words are all read */
		if (v.opt != &swp_opt_csv && v.opt != &swp_opt_merge &&
		    v.opt != &swp_opt_summary &&
		    a->other == NULL)
			a->other = w;
		st = CMD_OK;
		if (v.opt == &swp_opt_merge)
			a->merge = 1;
		else if (v.opt == &swp_opt_shard)
			st = swp_shard_word(ctx, v.text, a);
		else if (v.opt == &swp_opt_starts)
			a->starts = v.n;
		else if (v.opt == &swp_opt_threads)
			a->threads = v.n;
		else if (v.opt == &swp_opt_seed)
			a->seed = v.n;
		else if (v.opt == &swp_opt_max)
			a->max = v.n;
		else if (v.opt == &swp_opt_campaign)
			a->campaign = 1;
		else if (v.opt == &cmd_opt_no_faults)
			a->no_faults = 1;
		else if (v.opt == &swp_opt_csv)
			a->csv = v.text;
		else if (v.opt == &swp_opt_summary)
			a->summary = v.text;
		else
			cmd_ens_take(&a->ens, &v);
		if (st != CMD_OK)
			return st;
	}
	if (a->merge)
		return a->nspec > 0 ?
		       ctx_error(ctx, "sweep --merge: '%s' is not taken here: the "
		                 "sweep comes from the files' header; give "
		                 "--merge FILE... [--csv FILE] [--summary FILE]",
		                 a->spec[0]) :
		       swp_check_merge(ctx, a);
	if (a->nspec == 0)
		return cmd_usage(ctx, &cmd_sweep_entry);
	if (cmd_ens_check(ctx, "sweep", &a->ens) != CMD_OK)
		return CMD_ERROR;
	if (a->ens.members > 0 && a->shard_n > 0)
		return ctx_error(ctx, "sweep: --ensemble runs the whole sweep for "
		                 "each member; it does not take --shard");
	if (a->summary != NULL && strcmp(a->summary, "-") == 0 &&
	    a->csv != NULL && strcmp(a->csv, "-") == 0)
		return ctx_error(ctx, "sweep: --csv - and --summary - would both "
		                 "be standard output: give one of them a FILE");
	if (a->shard_n > 0 && a->summary != NULL)
		return ctx_error(ctx, "sweep: --shard writes a part; its summary "
		                 "is the merge's: give --summary FILE to sweep "
		                 "--merge");
	if (a->shard_n > 0 && a->csv == NULL)
		return ctx_error(ctx, "sweep: --shard %ld/%ld needs --csv FILE (or "
		                 "--csv - for standard output): the shard's rows "
		                 "for sweep --merge", a->shard_k, a->shard_n);
	return CMD_OK;
}

static as_sweep *
swp_build(cmd_ctx *ctx, const swp_args *a)
{
	as_scenario *own;
	const as_scenario *sc = cmd_fault_scenario(ctx, "sweep", a->no_faults,
	                                           &own);
	as_sweep *sw = sc != NULL ? as_sweep_new(sc) : NULL;
	as_campaign_opts o;
	char err[256];

	if (sc == NULL)
		return NULL;
	as_scenario_free(own);   /* the sweep took its own copy */
	if (sw == NULL) {
		ctx_error(ctx, "sweep: out of memory");
		return NULL;
	}
	for (int i = 0; i < a->nspec; i++) {
		if (as_sweep_add(sw, a->spec[i], err, sizeof err) != 0) {
			ctx_error(ctx, "%s", err);
			as_sweep_free(sw);
			return NULL;
		}
	}
	as_sweep_set_repeat(sw, (int)a->starts);
	as_sweep_set_seed(sw, (uint64_t)a->seed);
	as_sweep_set_threads(sw, (int)a->threads);
	if (a->shard_n > 0 &&
	    as_sweep_set_shard(sw, a->shard_k, a->shard_n, err, sizeof err) != 0) {
		ctx_error(ctx, "%s", err);
		as_sweep_free(sw);
		return NULL;
	}
	if (a->campaign) {
		as_campaign_opts_default(&o);
		o.max_starts = (int)a->max;
		as_sweep_set_campaign(sw, &o);
	}
	if (as_sweep_count(sw) < 0) {
		ctx_error(ctx, "sweep: too many runs (at most 1000000)");
		as_sweep_free(sw);
		return NULL;
	}
	return sw;
}

/* Every row, to fp or (fp NULL) to the command output: the CSV, or with
 * faults (the text for its header) the shard file.  0, -1 when fp could
 * not be written (errno says why), or -2 when the error is reported. */
static int
swp_write_csv(cmd_ctx *ctx, const as_sweep *sw, FILE *fp, const char *faults)
{
	char line[16384], err[256];
	long n = as_sweep_rows(sw);

	for (long i = -1; i < n; i++) {
		if (i < 0 && faults != NULL &&
		    as_sweep_shard_header(sw, faults, line, sizeof line, err,
		                          sizeof err) < 0) {
			ctx_error(ctx, "%s", err);
			return -2;
		}
		if (i < 0 && faults == NULL)
			as_sweep_csv_header(sw, line, sizeof line);
		else if (i >= 0 && faults != NULL)
			as_sweep_shard_row(sw, i, line, sizeof line);
		else if (i >= 0)
			as_sweep_csv_row(sw, i, line, sizeof line);
		if (fp == NULL)
			ctx_printf(ctx, "%s", line);
		else if (fputs(line, fp) == EOF)
			return -1;
	}
	return 0;
}

/* The CSV (or the shard file) through a temporary beside path
 * (airstart/files.h): a sweep that cannot finish writing leaves the file
 * that was there before. */
static int
swp_csv_file(cmd_ctx *ctx, const as_sweep *sw, const char *path,
             const char *faults)
{
	as_file_out *f;
	char err[700];

	if (strcmp(path, "-") == 0)
		return swp_write_csv(ctx, sw, NULL, faults) == 0 ? CMD_OK
		                                                 : CMD_ERROR;
	if ((f = as_file_begin(path, err, sizeof err)) == NULL)
		return ctx_error(ctx, "sweep: %s", err);
	errno = 0;
	int st = swp_write_csv(ctx, sw, as_file_stream(f), faults);
	int e = errno;

	if (st != 0) {
		as_file_discard(f);
		return st == -2 ? CMD_ERROR :
		       ctx_error(ctx, "sweep: %s: cannot write: %s", path,
		                 strerror(e));
	}
	if (as_file_commit(f, err, sizeof err) != 0)
		return ctx_error(ctx, "sweep: %s", err);
	return CMD_OK;
}

/* The faults text of cmd_faults_line (after "faults: "), for a shard's
 * header, so that the merge names the faults the shards ran with. */
static void
swp_faults_text(cmd_ctx *ctx, const as_scenario *sc, int no_faults,
                char *buf, size_t len)
{
	char line[1600];

	as_scenario_faults_line(sc, line, sizeof line);
	if (no_faults)
		snprintf(buf, len, "%s (--no-faults: %d prepared left out)", line,
		         as_scenario_fault_count(ctx->ses.sc));
	else
		snprintf(buf, len, "%s", line);
}

/* Beside a shard's file, what it holds and what comes next; on stderr
 * when the file itself goes to standard output. */
static void
swp_shard_note(cmd_ctx *ctx, const as_sweep *sw, const swp_args *a,
               const char *faults)
{
	int to_err = strcmp(a->csv, "-") == 0;
	as_sweep_about in;
	char note[4096];

	char rows[96];

	as_sweep_info(sw, &in);
	/* an empty shard (N above the run count) is still a part to merge */
	if (as_sweep_rows(sw) == 0)
		snprintf(rows, sizeof rows, "no runs, the sweep having %ld",
		         in.total);
	else
		snprintf(rows, sizeof rows, "%ld of %ld runs (rows %d, %d, ...)",
		         as_sweep_rows(sw), in.total, in.shard_k - 1,
		         in.shard_k - 1 + in.shard_n);
	snprintf(note, sizeof note, "faults: %s\nsweep: shard %d/%d: %s, seed "
	         "%ld, to %s%s; join the %d files with sweep --merge\n", faults,
	         in.shard_k, in.shard_n, rows, a->seed,
	         to_err ? "standard output" : a->csv,
	         to_err ? "" : " (and its .shard beside it)", in.shard_n);
	if (to_err) {
		fputs(note, ctx->io.err);
		fflush(ctx->io.err);
	} else {
		ctx_printf(ctx, "%s", note);
	}
}

/* After the rows: the summary (on standard error when the rows went to
 * standard output, so that what `--csv - >FILE' leaves is one table), the
 * answers, the plot's copy and --summary FILE. */
static int
swp_report(cmd_ctx *ctx, const as_sweep *sw, const swp_args *a)
{
	int to_err = a->csv != NULL && strcmp(a->csv, "-") == 0;

	swp_sum_text(ctx, to_err ? ctx->io.err : NULL, sw, a->campaign,
	             a->seed);
	swp_sum_answers(ctx, sw);
	plot_store_sweep(ctx, sw);
	return a->summary != NULL ? swp_sum_csv(ctx, sw, a->summary) : CMD_OK;
}

/* `sweep --merge FILE...': the whole sweep's CSV and summary from its
 * shards, as the unsharded run prints them. */
static int
swp_merge(cmd_ctx *ctx, swp_args *a)
{
	char faults[2048], err[1024];
	as_sweep_about in;
	as_sweep *sw;
	int st;

	sw = as_sweep_merge(ctx->ses.sc, a->nfiles, a->files, faults, sizeof faults,
	                    err, sizeof err);
	if (sw == NULL)
		return ctx_error(ctx, "%s", err);
	as_sweep_info(sw, &in);
	a->seed = (long)in.seed;
	a->campaign = in.campaign;
	st = a->csv != NULL ? swp_csv_file(ctx, sw, a->csv, NULL) : CMD_OK;
	if (st == CMD_OK && a->csv != NULL && strcmp(a->csv, "-") == 0) {
		fprintf(ctx->io.err, "faults: %s\n", faults);
		fflush(ctx->io.err);
	} else if (st == CMD_OK) {
		ctx_printf(ctx, "faults: %s\n", faults);
	}
	if (st == CMD_OK)
		st = swp_report(ctx, sw, a);   /* a merged sweep is one */
	as_sweep_free(sw);
	return st;
}

const char *
cmd_sweep_csv_path(const char *csv, int cut, char *buf, size_t len)
{
	/* an interrupted sweep's rows are not the sweep asked for: they go
	 * beside FILE under a name that says so, FILE is kept */
	if (csv == NULL || !cut || strcmp(csv, "-") == 0)
		return csv;
	snprintf(buf, len, "%s.partial", csv);
	return buf;
}

int
cmd_sweep_csv_cut(cmd_ctx *ctx, const char *csv, const char *path, int cut,
                  int st)
{
	if (st == CMD_OK && cut && path != NULL && path != csv)
		ctx_printf(ctx, "sweep: the rows of the runs that completed are "
		           "in %s; %s is as it was\n", path, csv);
	/* a CSV cut short is not the file asked for: the session's status
	 * says so, as a shell says an interrupted command */
	return st == CMD_OK && cut && csv != NULL ? CMD_SWEEP_INTERRUPTED : st;
}

/* Rows streamed to standard output as they finish, in run order. */
typedef struct swp_stream {
	cmd_ctx *ctx;
	const as_sweep *sw;
} swp_stream;

/* Row j, flushed: `sweep ... --csv - | head' shows it now.  A write that
 * fails (the reader has gone: EPIPE) stops the sweep; the command's
 * output check says so once. */
static int
swp_stream_row(void *ud, long j)
{
	swp_stream *s = ud;
	char line[16384];

	as_sweep_csv_row(s->sw, j, line, sizeof line);
	ctx_printf(s->ctx, "%s", line);
	errno = 0;
	if (fflush(s->ctx->io.out) == 0 && !ferror(s->ctx->io.out))
		return 0;
	if (s->ctx->io.out_errno == 0)
		s->ctx->io.out_errno = errno;
	return 1;
}

/* The CSV (or the shard's files) once the runs are in; a plain CSV to
 * standard output has already streamed. */
static int
swp_files(cmd_ctx *ctx, const as_sweep *sw, const swp_args *a,
          const char *csv, const char *faults, int streamed)
{
	int st;

	if (a->shard_n > 0 && strcmp(csv, "-") != 0) {
		/* FILE: this shard's rows as the whole sweep's CSV has them, for
		 * a spreadsheet or a cat of the parts; FILE.shard beside it: the
		 * rows to 17 digits with the header the merge checks */
		char side[4200];

		snprintf(side, sizeof side, "%s.shard", csv);
		st = swp_csv_file(ctx, sw, csv, NULL);
		if (st == CMD_OK)
			st = swp_csv_file(ctx, sw, side, faults);
		return st;
	}
	if (csv == NULL || streamed)
		return CMD_OK;
	return swp_csv_file(ctx, sw, csv, a->shard_n > 0 ? faults : NULL);
}

/* The sweep, or the shard, run here. */
static int
swp_run(cmd_ctx *ctx, const swp_args *a)
{
	swp_progress prog = { ctx, -1 };
	as_scenario *own;
	const as_scenario *sc;
	as_sweep *sw;
	char err[256], faults[2048], line[16384];
	int st, show, to_out = a->csv != NULL && strcmp(a->csv, "-") == 0;
	int streamed = to_out && a->shard_n == 0;
	swp_stream stream;

	if ((sw = swp_build(ctx, a)) == NULL)
		return CMD_ERROR;
	if (a->ens.members > 0) {
		as_sweep_set_interrupt(sw, ctx->interrupt);
		st = cmd_ens_sweep(ctx, &a->ens, sw, a->csv, a->campaign, a->seed,
		                   a->no_faults);
		as_sweep_free(sw);
		return st;
	}
	show = ctx->io.interactive && ctx->io.source == NULL && !ctx->io.quiet &&
	       isatty(fileno(ctx->io.err));
	as_sweep_set_interrupt(sw, ctx->interrupt);
	if (streamed) {
		/* the header now, each row as soon as it and those before it are
		 * done: a 5000-run sweep's first row after one start, not all */
		stream.ctx = ctx;
		stream.sw = sw;
		as_sweep_csv_header(sw, line, sizeof line);
		ctx_printf(ctx, "%s", line);
		fflush(ctx->io.out);
		as_sweep_set_row_fn(sw, swp_stream_row, &stream);
		show = 0;   /* the progress line would cut into the rows */
	}
	st = as_sweep_run(sw, show ? swp_show_progress : NULL, &prog, err,
	                  sizeof err);
	if (st != 0 && st != AS_CAMPAIGN_INTERRUPTED) {
		as_sweep_free(sw);
		/* the reader of the rows has gone: the command's output check
		 * says so, once */
		if (streamed && ferror(ctx->io.out))
			return CMD_ERROR;
		return ctx_error(ctx, "%s", err);
	}
	/* Ctrl-C: the runs that completed, and the session goes on */
	if (st != 0 && to_out)
		fprintf(ctx->io.err, "%ssweep: %s\n", show || ctx->io.interactive ?
		        "\n" : "", err);
	else if (st != 0)
		ctx_printf(ctx, "%ssweep: %s\n", show || ctx->io.interactive ?
		           "\n" : "", err);
	sc = cmd_fault_scenario(ctx, "sweep", a->no_faults, &own);
	if (sc == NULL) {
		as_sweep_free(sw);
		return CMD_ERROR;
	}
	swp_faults_text(ctx, sc, a->no_faults, faults, sizeof faults);
	int cut = st != 0;
	char partial[4096];
	const char *csv = cmd_sweep_csv_path(a->csv, cut, partial,
	                                     sizeof partial);

	st = swp_files(ctx, sw, a, csv, faults, streamed);
	int csv_st = cmd_sweep_csv_cut(ctx, a->csv, csv, cut, st);

	if (st == CMD_OK && a->shard_n > 0) {
		swp_shard_note(ctx, sw, a, faults);
	} else if (st == CMD_OK) {
		cmd_faults_line(ctx, sc, a->no_faults, to_out);
		st = swp_report(ctx, sw, a);
		if (st != CMD_OK)
			csv_st = st;
	}
	as_scenario_free(own);
	if (st == CMD_OK && show)
		ctx_printf(ctx, "(%d threads)\n", as_sweep_threads_used(sw));
	as_sweep_free(sw);
	return csv_st;
}

static int
swp_sweep(cmd_ctx *ctx, int argc, char **argv)
{
	swp_args a;
	int st = swp_parse(ctx, argc, argv, &a);

	if (st == CMD_OK)
		st = a.merge ? swp_merge(ctx, &a) : swp_run(ctx, &a);
	free(a.files);
	return st;
}
