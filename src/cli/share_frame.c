/*
 * share_frame.c - the session half of a shared session: the frame a
 * trainee's panel draws, built from the session as the instructor's
 * dashboard builds its own (the same snapshot and marks) and filtered so
 * that no event naming a fault goes out; the gate of a trainee's
 * commands (a control room's, CMD_TRAINEE in their entries, and what the
 * exercise allows); and a trainee's command run in the session through
 * the normal dispatcher, its output sent back.
 */
#include "cli/share_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/plant.h"
#include "cli/cmd.h"
#include "cli/script.h"
#include "view/estimate.h"

/* The engine's sample slot of the trainees' trend (0 the trace, 1 the
 * instructor's dashboard, 2 the exercise's assessment). */
#define SHARE_SINK 3

static void
sh_sink(void *ud, const as_sample *smp)
{
	view_trend_push(((share_server *)ud)->trend, smp);
}

void
share_hook(cmd_ctx *ctx, share_server *sv, int on)
{
	/* set again at every poll: a simulation made since the last one
	 * (a start, a restore) has no sink, and a sample earlier than the
	 * trend's newest begins a new trend */
	if (ctx->ses.sim != NULL)
		as_sim_set_sink(ctx->ses.sim, SHARE_SINK, on ? sh_sink : NULL,
		                on ? sv : NULL, VIEW_TREND_BIN0);
}

/* Whether the exercise allows ce besides a control room's own. */
static int
sh_exercise_allows(const cmd_ctx *ctx, const cmd_entry *ce)
{
	for (int i = 0; ctx->ses.ex.state != EX_NONE && i < ctx->ses.ex.nallow; i++)
		if (strcmp(ctx->ses.ex.allow[i], ce->name) == 0)
			return 1;
	return 0;
}

static int
sh_may(const cmd_ctx *ctx, const cmd_entry *ce)
{
	return ce != NULL && ((ce->flags & CMD_TRAINEE) ||
	                      sh_exercise_allows(ctx, ce));
}

/* The commands a trainee has, in `help' order: the entries' word. */
static const char *
sh_allowed_list(const cmd_ctx *ctx, char *buf, size_t len)
{
	size_t o = 0;

	buf[0] = '\0';
	for (int i = 0; i < cmd_count() && o < len; i++)
		if (sh_may(ctx, cmd_at(i)))
			o += (size_t)snprintf(buf + o, len - o, "%s%s",
			                      o > 0 ? ", " : "", cmd_at(i)->name);
	return buf;
}

int
share_trainee_allowed(const cmd_ctx *ctx, const char *line, char *why,
                      size_t whylen)
{
	char w[64], list[320];
	const cmd_entry *ce;
	size_t n;

	line += strspn(line, " \t");
	if (strpbrk(line, ";\\") != NULL) {
		snprintf(why, whylen, "one command to a line from the trainee's "
		         "view (no ';' or '\\')");
		return 0;
	}
	n = strcspn(line, " \t");
	if (n == 0 || line[0] == '#')
		return 1;                /* nothing to run */
	snprintf(w, sizeof w, "%.*s", (int)(n < sizeof w ? n : sizeof w - 1),
	         line);
	ce = cmd_lookup(w);
	if (sh_may(ctx, ce))
		return 1;
	snprintf(why, whylen, "%s: %s from the trainee's view (it has: %s)",
	         ce != NULL ? ce->name : w, ce != NULL ? "not allowed" :
	         "not a command", sh_allowed_list(ctx, list, sizeof list));
	return 0;
}

int
share_exercise_allow(cmd_ctx *ctx, int argc, char **argv)
{
	cmd_exercise *ex = &ctx->ses.ex;

	if (argc < 3)
		return ctx_error(ctx, "usage: exercise allow COMMAND...");
	for (int i = 2; i < argc; i++) {
		const cmd_entry *ce = cmd_lookup(argv[i]);
		int k;

		if (ce == NULL)
			return ctx_error(ctx, "exercise allow: '%s' is not a "
			                 "command", argv[i]);
		/* what reads or writes files, waits on a terminal or a socket,
		 * runs many starts or ends the session stays the instructor's */
		if ((ce->flags & CMD_SANDBOX_REFUSED) || ce == &cmd_quit_entry)
			return ctx_error(ctx, "exercise allow: '%s' stays the "
			                 "instructor's (it reads or writes files, "
			                 "holds the terminal, or ends the session)",
			                 ce->name);
		for (k = 0; k < ex->nallow; k++)
			if (strcmp(ex->allow[k], ce->name) == 0)
				break;
		if (k < ex->nallow || (ce->flags & CMD_TRAINEE))
			continue;            /* the trainee has it already */
		if (ex->nallow == EX_ALLOW)
			return ctx_error(ctx, "exercise allow: at most %d commands "
			                 "besides a control room's", EX_ALLOW);
		snprintf(ex->allow[ex->nallow++], sizeof ex->allow[0], "%s",
		         ce->name);
	}
	return CMD_OK;
}

/*
 * The one filter of what reaches a trainee, frames and answers alike:
 * the engine says which events are causes (as_event_is_cause: a fault
 * acting or taken out, whoever gave it, exercise or `f' menu); the
 * trainee sees their symptoms on the gauges, in the alarms and in the
 * sequence's own events, never the cause by name.
 */
int
share_event_shown(const as_event *ev)
{
	return !as_event_is_cause(ev->kind);
}

void
share_filter_snap(const cmd_ctx *ctx, const as_sim *sim, view_snap *sn)
{
	int n = as_sim_event_count(sim), i;
	int keep[VIEW_EVENTS], kept = 0;   /* a ring of the newest kept */

	(void)ctx;
	for (i = 0; i < n; i++)
		if (share_event_shown(as_sim_event_at(sim, i)))
			keep[kept++ % VIEW_EVENTS] = i;
	sn->ev_total = kept;
	sn->nev = kept < VIEW_EVENTS ? kept : VIEW_EVENTS;
	sn->misfire = 0;
	for (i = 0; i < sn->nev; i++)
		sn->ev[i] = *as_sim_event_at(sim, keep[(kept - sn->nev + i) %
		                                      VIEW_EVENTS]);
}

/* With a plant loaded: the plant view's rows and the chosen engine's
 * panel, its causes filtered as the single engine's are; the trend is
 * the trainee's to gather from the frames (the plant's engines are not
 * the server's to hook). */
static void
sh_build_plant(cmd_ctx *ctx, share_frame *f)
{
	const as_plant *p = ctx->ses.plant;
	const as_plant_desc *d = as_plant_desc_of(p);
	int i = (int)ctx->ses.plant_sel;
	const as_sim *s = as_plant_sim(p, i);

	f->plant = 1;
	view_plant_snap_of(p, i, &f->pl);
	view_marks_from(as_plant_desc_scenario(d, i), &f->mk);
	snprintf(f->scenario, sizeof f->scenario, "%s %s (%s)",
	         as_plant_desc_engine(d, i)->name,
	         as_plant_role_name(as_plant_desc_engine(d, i)->role),
	         as_scenario_name(as_plant_desc_scenario(d, i)));
	view_snap_of(s, as_sim_metrics(s)->started, &f->snap);
	share_filter_snap(ctx, s, &f->snap);
	f->snap.next_alarms = f->snap.alarms;
	f->snap.low_air_bar = as_sim_low_air_pressure(s) * VIEW_BAR;
	view_trend_clear(&f->trend);
}

int
share_build(cmd_ctx *ctx, share_server *sv)
{
	share_frame *f = sv->frame;
	const as_sim *live = NULL, *src;
	as_sim *next = NULL;
	char err[256];

	if (ctx->ses.plant != NULL) {
		memset(f, 0, sizeof *f);
		f->frozen = ctx->frozen;
		f->trainees = share_trainees(ctx);
		sh_build_plant(ctx, f);
		return memcmp(f, sv->sent, sizeof *f) != 0;
	}

	/* the plant `reset' leaves, nothing done to it, is made again by the
	 * next start from the settings: the panel reads that one, as
	 * `status' and the instructor's panel do (cmd_next_sim) */
	if (ctx->ses.sim != NULL && !cmd_sim_untouched(ctx->ses.sim))
		live = ctx->ses.sim;
	else
		next = cmd_next_sim(ctx, err, sizeof err);
	src = live != NULL ? live : next != NULL ? next : sv->preview;
	memset(f, 0, sizeof *f);
	view_marks_from(ctx->ses.sc, &f->mk);
	share_air(ctx, sv, src, &f->mk);
	snprintf(f->scenario, sizeof f->scenario, "%s",
	         as_scenario_name(ctx->ses.sc));
	f->frozen = ctx->frozen;
	f->trainees = share_trainees(ctx);
	if (src != NULL) {
		view_snap_of(src, live != NULL, &f->snap);
		share_filter_snap(ctx, src, &f->snap);
	}
	as_sim_free(next);
	f->snap.next_alarms = sv->next_alarms;
	f->snap.low_air_bar = sv->low_air_bar;
	if (live != NULL)
		f->trend = *sv->trend;
	else
		view_trend_clear(&f->trend);
	return memcmp(f, sv->sent, sizeof *f) != 0;
}

/* A batch trainee's answer: the events its command logged (from event
 * first of the session's start, those share_event_shown lets through),
 * then what the command said.  A panel lists the events from its frames
 * and gets the command's text alone.  Returns a string to free, or NULL
 * (out of memory). */
static char *
sh_answer(const cmd_ctx *ctx, const share_peer *p, int first,
          const char *said)
{
	char *text = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&text, &len);
	int n = ctx->ses.sim != NULL ? as_sim_event_count(ctx->ses.sim) : 0;

	if (m == NULL)
		return NULL;
	for (int i = first; !p->panel && !ctx->io.quiet && i < n; i++) {
		const as_event *ev = as_sim_event_at(ctx->ses.sim, i);

		if (!share_event_shown(ev))
			continue;
		fprintf(m, "%8.3f s  %-14s  %s\n", ev->t, as_event_name(ev->kind),
		        ev->text);
	}
	fputs(said != NULL ? said : "", m);
	fclose(m);
	return text;
}

void
share_run_line(cmd_ctx *ctx, share_server *sv, share_peer *p,
               const char *line)
{
	int ostatus = ctx->status, oview = ctx->trainee_view;
	int oorigin = ctx->origin;
	int opane = ctx->io.event_pane;
	int oshown = ctx->ses.events_shown, st, first;
	const as_sim *osim = ctx->ses.sim;
	long oline = ctx->io.line;
	char why[320], shown[160], *buf = NULL, *text;
	size_t len;

	if (!share_trainee_allowed(ctx, line, why, sizeof why)) {
		(void)share_queue(p, SHARE_TEXT, why, strlen(why));
		share_note(sv, "share: trainee %d: '%s' refused", p->no,
		           share_shown(line, shown, sizeof shown));
		return;
	}
	/* typed at the panel: errors read `error: msg'; the instructor's
	 * exit status and the events the prompt has still to print stay
	 * the instructor's; the command sees the trainee's view, and prints
	 * no event itself: the answer has those the filter lets through */
	first = osim != NULL ? as_sim_event_count(osim) : 0;
	ctx->trainee_view = 1;
	ctx->origin = p->no;          /* the journal says who */
	ctx->io.event_pane = 1;
	st = script_run_captured(ctx, line, &buf);
	ctx->origin = oorigin;
	ctx->io.line = oline;
	ctx->status = ostatus;
	ctx->trainee_view = oview;
	ctx->io.event_pane = opane;
	/* the instructor's prompt prints what the trainee's command logged
	 * (all of a new start's events) with its next command that does */
	if (ctx->ses.sim != osim)
		first = 0;
	ctx->ses.events_shown = ctx->ses.sim == osim ? oshown : 0;
	text = sh_answer(ctx, p, first, buf);
	free(buf);
	len = text != NULL ? strlen(text) : 0;
	while (len > 0 && text[len - 1] == '\n')
		text[--len] = '\0';
	if (len == 0)
		snprintf(why, sizeof why, "%s: %s", line, st == CMD_OK ? "ok" :
		         "failed");
	(void)share_queue(p, SHARE_TEXT, len > 0 ? text : why, len > 0 ?
	                  (len < SHARE_TEXT_MAX ? len : SHARE_TEXT_MAX) :
	                  strlen(why));
	free(text);
	share_note(sv, "share: trainee %d ran '%s': %s", p->no,
	           share_shown(line, shown, sizeof shown),
	           st == CMD_OK ? "ok" : "failed");
	sv->ran = 1;
}
