/*
 * cmd-trace.c - streaming the gauges of every start to a CSV file at a
 * fixed interval of simulated time, in the units its header names.
 *
 * The rows go to a temporary beside the file (airstart/files.h) and take
 * its name when the trace closes (`trace off', the next `trace', the end
 * of the session): until then the old file is there as it was, and a
 * session killed in the middle of a run leaves it so.  A FIFO or a device
 * (/dev/stdout, a named pipe for a live plot) gets the rows as they come.
 */
#include "cli/cmd.h"

#include <errno.h>
#include <math.h>
#include <string.h>

#include "airstart/files.h"
#include "airstart/params.h"
#include "cli/plot-store.h"
#include "cli/runs.h"

static int trc_trace(cmd_ctx *, int, char **);

const cmd_entry cmd_trace_entry = {
	.flags = 0,
	"trace", NULL, "report", 1, 3, "FILE.csv [INTERVAL] | off",
	"stream the gauges to CSV (every 10 ms)",
	trc_trace,
	NULL, NULL
};

#define TRC_PI 3.14159265358979323846
#define TRC_DT_MIN 1e-4   /* s: the floor of the interval (man page) */

/* Every column names its unit; `start' numbers the starts of the session
 * (1, 2, ...) so that one file can hold several, and `state' is a word. */
static const char trc_header[] =
	"start,t_s,crank_deg,speed_rpm,p_tank_bar,p_pipe_bar,p_starter_bar,"
	"t_tank_K,valve_pct,rack_units,tq_starter_Nm,tq_piston_Nm,"
	"tq_friction_Nm,tq_load_Nm,air_flow_kg_s,air_used_kg,purge_pct,"
	"purge_revs,gas_lel_pct,state,setpoint_bar\n";

/* The number of the start the rows come from: the session's record counts
 * the starts that reached an outcome, and the one under way is pending
 * until it does (runs.c).  1 when the record could not be kept. */
static int
trc_start_number(const cmd_ctx *ctx)
{
	const runs_list *rl = ctx->ses.runs;
	int n = rl != NULL ? rl->n + (rl->pending != 0) : 0;

	return n > 0 ? n : 1;
}

/*
 * Called by the engine between integrator steps.  A failed write raises
 * the interrupt flag, so the run stops after this step; seq_after_run
 * reports it with the script's FILE:LINE and turns the trace off.
 */
static void
trc_row(void *ud, const as_sample *s)
{
	cmd_ctx *ctx = ud;
	FILE *fp = ctx->trace.fp;
	char sp[32] = "";   /* empty: no pressure-control valve (onoff) */

	plot_store_sample(ctx, s);   /* what `plot' draws of this start */
	if (ctx->sandbox.on && ctx->sandbox.samples_left-- <= 0 &&
	    ctx->interrupt != NULL)
		*ctx->interrupt = 1;   /* the fuzz targets' budget is spent */
	if (fp == NULL || ctx->trace.write_failed)
		return;
	if (isfinite(s->setpoint))
		snprintf(sp, sizeof sp, "%.6g", s->setpoint / 1e5);
	if (fprintf(fp, "%d,%.9g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,"
	            "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%s,%s\n",
	            trc_start_number(ctx),
	            s->t, s->crank_angle * 180.0 / TRC_PI,
	            s->speed * 30.0 / TRC_PI, s->p_tank / 1e5, s->p_pipe / 1e5,
	            s->p_starter / 1e5, s->t_tank, s->valve * 100.0, s->rack,
	            s->tq_starter, s->tq_piston, s->tq_friction, s->tq_load,
	            s->air_flow, s->air_used, s->purge * 100.0, s->purge_revs,
	            s->gas_lel * 100.0, as_seq_state_name(s->state), sp) < 0) {
		ctx->trace.write_failed = 1;
		ctx->trace.write_errno = errno;
		if (ctx->interrupt != NULL)
			*ctx->interrupt = 1;
	}
}

/*
 * The new file is opened before the old one is closed, so that a path that
 * cannot be written leaves the running trace as it was.
 */
static int
trc_trace(cmd_ctx *ctx, int argc, char **argv)
{
	char text[256], err[700];
	double dt = 0.01;
	as_file_out *f;
	FILE *fp;
	int st;

	if (strcmp(argv[1], "off") == 0) {
		if (argc > 2)
			return cmd_usage(ctx, &cmd_trace_entry);
		return trace_close(ctx);
	}
	if (argc > 2) {
		cmd_join(argc, argv, 2, text, sizeof text);
		if (as_unit_parse(AS_QTY_TIME, "s", text, &dt, err,
		                  sizeof err) != 0)
			return ctx_error(ctx, "trace: interval '%s': expected a "
			                 "time such as 10 ms", text);
		if (!(dt >= TRC_DT_MIN) || !isfinite(dt))
			return ctx_error(ctx, "trace: interval %s is below the "
			                 "floor of 0.1 ms (a row per 0.1 ms is "
			                 "already 300000 rows for a 30 s start)",
			                 text);
	}
	if (strlen(argv[1]) >= sizeof ctx->trace.path)
		return ctx_error(ctx, "trace: file name too long");
	f = as_file_begin(argv[1], err, sizeof err);
	if (f == NULL)
		return errno == ENXIO || errno == EISDIR ?
		       ctx_error(ctx, "trace: %s", err) :
		       ctx_error(ctx, "trace: cannot open %s: %s", argv[1],
		                 strerror(errno));
	/* A loss in the old file is reported; the new trace still starts. */
	st = trace_close(ctx);
	fp = as_file_stream(f);
	ctx->trace.file = f;
	ctx->trace.fp = fp;
	ctx->trace.dt = dt;
	errno = 0;
	ctx->trace.write_failed = fputs(trc_header, fp) < 0;
	ctx->trace.write_errno = errno;
	snprintf(ctx->trace.origin, sizeof ctx->trace.origin, "%s",
	         ctx->io.source != NULL ? ctx->io.source : "");
	ctx->trace.origin_line = ctx->io.line;
	snprintf(ctx->trace.path, sizeof ctx->trace.path, "%s", argv[1]);
	if (ctx->ses.sim != NULL)
		trace_attach(ctx, ctx->ses.sim);
	ctx_info(ctx, "tracing to %s every %g s\n", argv[1], dt);
	return st;
}

void
trace_attach(cmd_ctx *ctx, as_sim *sim)
{
	/* the slot is always on: without a file it keeps `plot''s samples
	 * alone, every PLOT_REC_DT; with one, the file's rows are those */
	as_sim_set_trace(sim, trc_row, ctx, ctx->trace.fp != NULL ?
	                 ctx->trace.dt : PLOT_REC_DT);
}

/* The trace's writer closed: committed (the file takes its new content)
 * or, after a lost row, discarded (the old file stays).  *kept is 1 when
 * the file is as it was before the trace. */
static int
trc_finish(ctx_trace *t, int commit, int *kept, char *err, size_t errlen)
{
	as_file_out *f = t->file;

	*kept = !as_file_through(f);
	t->file = NULL;
	t->fp = NULL;
	t->write_failed = 0;
	if (!commit) {
		as_file_discard(f);
		return -1;
	}
	if (as_file_commit(f, err, errlen) == 0) {
		*kept = 0;
		return 0;
	}
	return -1;
}

int
trace_close(cmd_ctx *ctx)
{
	ctx_trace *t = &ctx->trace;
	const char *src = ctx->io.source;
	long line = ctx->io.line;
	char err[700];
	int failed, kept, st = CMD_OK;

	if (t->fp == NULL)
		return CMD_OK;
	if (ctx->ses.sim != NULL)
		as_sim_set_trace(ctx->ses.sim, NULL, NULL, 0.0);
	failed = t->write_failed || ferror(t->fp);
	if (trc_finish(t, !failed, &kept, err, sizeof err) != 0) {
		/* at the end of the session no line asked for the close: the
		 * `trace' line did */
		if (ctx->io.source == NULL && t->origin[0] != '\0') {
			ctx->io.source = t->origin;
			ctx->io.line = t->origin_line;
		}
		if (failed)
			st = ctx_error(ctx, "trace %s: write failed (%s); %s",
			               t->path, strerror(t->write_errno), kept ?
			               "the file is as it was before the trace" :
			               "the file is incomplete");
		else
			st = ctx_error(ctx, "trace %s%s", err, kept ? "; the "
			               "file is as it was before the trace" : "");
		ctx->io.source = src;
		ctx->io.line = line;
	}
	if (ctx->ses.sim != NULL)
		trace_attach(ctx, ctx->ses.sim);   /* on for `plot' alone */
	return st;
}

/* A row could not be written (the run stopped there): say so with the
 * path, at the script's FILE:LINE, and turn the trace off so that the
 * session can go on (the next `trace' opens a file again). */
int
trace_failed(cmd_ctx *ctx)
{
	ctx_trace *t = &ctx->trace;
	int e = t->write_errno, kept = 0;
	as_sample now = { 0 };

	if (ctx->ses.sim != NULL)
		as_sim_sample(ctx->ses.sim, &now);
	if (t->fp != NULL) {
		if (ctx->ses.sim != NULL)
			as_sim_set_trace(ctx->ses.sim, NULL, NULL, 0.0);
		trc_finish(t, 0, &kept, NULL, 0);
		if (ctx->ses.sim != NULL)
			trace_attach(ctx, ctx->ses.sim);
	}
	/* a file keeps what it held before the trace: half a trace is not
	 * put in its place */
	return ctx_error(ctx, "trace %s: write failed (%s): the run stopped "
	                 "at t = %.3f s; tracing is off%s", t->path, strerror(e),
	                 now.t, kept ? " and the file is as it was before the "
	                 "trace" : "");
}
