/*
 * cmd-fault.c - the instructor's malfunctions: `inject' a fault now, at a
 * time or on an event, for a while or until cleared; `faults' lists them
 * and `clear' removes them.  The engine keeps the faults (src/sim/faults.c);
 * this file only reads the words.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"
#include "cli/cmd-plant-fault.h"

static int flt_inject(cmd_ctx *, int, char **);
static int flt_faults(cmd_ctx *, int, char **);
static int flt_clear(cmd_ctx *, int, char **);

const cmd_entry cmd_inject_entry = {
	.flags = 0,
	"inject", NULL, "faults", 1, -1,
	"KIND ARGS [WHEN] [for T]",
	"prepare a fault for every start: now, at T, after T, on EVENT, when COND",
	flt_inject,
	cpl_args_inject, NULL
};
const cmd_entry cmd_faults_entry = {
	.flags = 0,
	"faults", NULL, "faults", 0, 0, "",
	"the prepared faults, and their state in the start", flt_faults,
	NULL, NULL
};
const cmd_entry cmd_clear_entry = {
	.flags = 0,
	"clear", NULL, "faults", 1, 1, "ID|all",
	"remove a prepared fault (or all), undoing its effect", flt_clear,
	cpl_args_clear, NULL
};

/* `help inject' after the fault words and the modes they act in: the
 * triggers, one line each. */
static const char *const flt_trigger_help[] = {
	"WHEN: at T | after T | on EVENT [+ DELAY] | when COND; 'for D' ends it",
	"after D.  COND: ATOM [and|or ATOM]... [once|every], and before or;",
	"ATOM: time|revs|speed|bottle <|>|<=|>= VALUE, or event NAME, e.g.",
	"  inject leak 0.05 when speed > 100 rpm and time > 3 s or event ignition",
	"once (the default) applies it at the first false -> true of COND,",
	"every at each; a COND true when the fault is armed applies it at once.",
	"Every start of every command (start, campaign, compare, size, sweep,",
	"watch) arms the prepared faults at their triggers, timed from its own",
	"start button; --no-faults leaves them out; save and load keep them.",
	NULL
};

/* With a plant: the engine a fault is for, and the plant's own faults
 * (cmd-plant-fault.c, src/sim/plant_faults.c). */
static const char *const flt_plant_help[] = {
	"With a plant loaded (plant FILE), 'engine NAME' after the fault names",
	"the engine it is for (else the one 'engine' chose): it lands in that",
	"engine's faults only, in each of its starts.  The receiver and",
	"compressor faults are the plant's own: their WHEN reads the plant's",
	"clock (status's t = ...), bottle is the receiver's pressure (for a",
	"compressor the lowest it charges) and events are any engine's; speed",
	"and revs are refused.  A time or a pressure acts where it comes true;",
	"an event at the end of the plant's interval (plant.sync) it falls in.",
	"'events' logs them by the part's name; 'save FILE' keeps them, e.g.",
	"  inject misfire 3 engine G2",
	"  inject receiver R1 isolated on fuel-on",
	NULL
};

static const char *const flt_state_names[] = { "scheduled", "armed", "active" };

static int
flt_is_keyword(const char *w)
{
	return strcmp(w, "at") == 0 || strcmp(w, "after") == 0 ||
	       strcmp(w, "on") == 0 || strcmp(w, "for") == 0;
}

static int
flt_cylinders(const cmd_ctx *ctx)
{
	char buf[32];

	if (as_scenario_format(ctx->ses.sc, "engine.cylinders", buf,
	                       sizeof buf) != 0)
		return 0;
	return (int)strtol(buf, NULL, 10);
}

/* A start pressed and not yet over: what `inject' and `clear' also change
 * now, besides the prepared faults. */
static int
flt_under_way(const as_sim *sim)
{
	return sim != NULL && as_sim_metrics(sim)->started &&
	       !as_sim_metrics(sim)->ended &&
	       as_sim_state(sim) != AS_SEQ_STOPPED;
}

/* A start whose faults are those of the scenario as it stands: not yet
 * pressed (at rest at 0 s), so a new fault goes to it as well. */
static int
flt_not_started(const as_sim *sim)
{
	return sim != NULL && !as_sim_metrics(sim)->started;
}

/* When a prepared fault applies, relative to each start's button (now:
 * the words for a fault with no trigger).  The one wording of a fault's
 * trigger, for one engine's faults and a plant's. */
void
cmd_fault_trigger(const as_fault *f, const char *now, char *buf, size_t len)
{
	char dur[48] = "";

	if (f->duration > 0)
		snprintf(dur, sizeof dur, " for %g s", f->duration);
	if (f->trigger == AS_TRIG_WHEN) {
		char cond[512];

		as_fault_trigger_format(f, cond, sizeof cond);
		snprintf(buf, len, "%s%s", cond, dur);
	} else if (f->trigger == AS_TRIG_AT)
		snprintf(buf, len, "at %.3f s%s", f->at, dur);
	else if (f->trigger == AS_TRIG_ON && f->at > 0)
		snprintf(buf, len, "on %s + %g s%s", as_event_name(f->on), f->at,
		         dur);
	else if (f->trigger == AS_TRIG_ON)
		snprintf(buf, len, "on %s%s", as_event_name(f->on), dur);
	else
		snprintf(buf, len, "%s%s", now, dur);
}

static void
flt_trigger_text(const as_fault *f, char *buf, size_t len)
{
	cmd_fault_trigger(f, "from the start button", buf, len);
}

/* crank-angle is the initial position of the next start: a scenario
 * setting, changed on a copy so that a refused value changes nothing. */
static int
flt_crank_angle(cmd_ctx *ctx, int argc, char **argv)
{
	char text[256], err[512];
	as_scenario *copy;

	if (argc < 3)
		return ctx_error(ctx, "usage: inject crank-angle DEG");
	for (int i = 2; i < argc; i++)
		if (flt_is_keyword(argv[i]))
			return ctx_error(ctx, "inject crank-angle: applies to the "
			                 "next start; it takes no trigger");
	if (cmd_join(argc, argv, 2, text, sizeof text) != 0)
		return ctx_error(ctx, "inject: value too long");
	copy = as_scenario_dup(ctx->ses.sc);
	if (copy == NULL)
		return ctx_error(ctx, "out of memory");
	if (as_scenario_set(copy, "engine.crank_angle", text, err,
	                    sizeof err) != 0) {
		as_scenario_free(copy);
		return ctx_error(ctx, "inject crank-angle: %s", err);
	}
	ctx_set_scenario(ctx, copy);
	ctx_info(ctx, "engine.crank_angle = %s for the next start\n", text);
	return CMD_OK;
}

/* The modes a fault acts in, by their property in the library's table of
 * modes: the sensor faults where a controller reads the speed, the
 * allocation fault where it asks a torque; 0 for the others (all modes). */
static unsigned
flt_mode_need(const as_fault *f)
{
	return f->kind == AS_FAULT_SENSOR ? AS_MODEF_FEEDBACK :
	       f->kind == AS_FAULT_ALLOCATION ? AS_MODEF_TORQUE : 0u;
}

/* Say so when the fault is moot in the scenario's mode. */
static void
flt_mode_note(cmd_ctx *ctx, const as_scenario *sc, const as_fault *f)
{
	char mode[32] = "";
	unsigned need = flt_mode_need(f);
	int has;

	if (need == 0)
		return;
	as_scenario_format(sc, "control.mode", mode, sizeof mode);
	has = as_mode_flags(mode);
	if (has >= 0 && ((unsigned)has & need) == 0)
		ctx_info(ctx, "note: control.mode %s does not %s; the fault has "
		         "no effect in it\n", mode,
		         f->kind == AS_FAULT_SENSOR ? "read the speed sensor" :
		         "allocate a torque");
}

/* The parser's message as `inject' words it: "usage: inject ...", and
 * "inject KIND: ..." without the kind said twice. */
static int
flt_parse_error(cmd_ctx *ctx, const char *kind, const char *err)
{
	size_t n = strlen(kind);

	if (strncmp(err, "usage: ", 7) == 0)
		return ctx_error(ctx, "usage: inject %s", err + 7);
	if (as_fault_kind_parse(kind) < 0)
		return ctx_error(ctx, "%s", err);
	if (strncmp(err, kind, n) == 0 && err[n] == ':' && err[n + 1] == ' ')
		err += n + 2;
	return ctx_error(ctx, "inject %s: %s", kind, err);
}

/*
 * A fault joins the prepared faults of the scenario, which every start of
 * every command arms at its trigger.  A start under way gets it too, now
 * or at its trigger in that start; "after T" counts from this moment and
 * is kept as the "at" time it became, and "now" means, for the following
 * starts, from their start button on (a broken part stays broken).  An
 * "at" time this start has passed waits for the next one.  A refused
 * fault changes nothing.
 */
static int
flt_inject(cmd_ctx *ctx, int argc, char **argv)
{
	as_fault f;
	as_sample smp;
	char text[512], err[512], what[96], when[600];
	int id, live = flt_under_way(ctx->ses.sim), late = 0;
	double now = 0.0;

	if (ctx->trainee_view)
		return ctx_error(ctx, "inject: the trainee's view cannot inject "
		                 "faults; 'view instructor' first");
	/* a plant: the fault is one engine's, or the plant's own air's */
	if (ctx->ses.plant != NULL)
		return plant_fault_inject(ctx, argc, argv, flt_parse_error,
		                          flt_mode_note);
	if (strcmp(argv[1], "crank-angle") == 0)
		return flt_crank_angle(ctx, argc, argv);
	if (cmd_join(argc, argv, 1, text, sizeof text) != 0)
		return ctx_error(ctx, "inject: the fault is too long");
	if (live) {
		as_sim_sample(ctx->ses.sim, &smp);
		now = smp.t;
	}
	if (as_fault_parse(text, flt_cylinders(ctx), now, &f, err,
	                   sizeof err) != 0)
		return flt_parse_error(ctx, argv[1], err);
	if (f.kind == AS_FAULT_LEAK && ctx->ses.sim != NULL) {
		/* the leak is in the receiver in use now, and stays there for
		 * every start, whichever is selected later */
		as_receivers r;

		as_sim_receivers(ctx->ses.sim, &r);
		if (f.term != 0 && r.count < 2)
			return ctx_error(ctx, "inject %s: the plant has one "
			                 "receiver; 'set tank.count 2' first, or "
			                 "leave out 'receiver %d'", argv[1],
			                 f.term);
		/* one named stays named; else the one in use now */
		if (f.term == 0 && r.count == 2 && (r.use == 1 || r.use == 2))
			f.term = r.use;
	}
	id = as_scenario_fault_add(ctx->ses.sc, &f, err, sizeof err);
	if (id < 0)
		return ctx_error(ctx, "inject %s: %s", argv[1], err);
	late = live && f.trigger == AS_TRIG_AT && f.at < now;
	if ((live && !late) || flt_not_started(ctx->ses.sim)) {
		if (as_sim_fault_add_id(ctx->ses.sim, id, &f, err, sizeof err) < 0) {
			as_scenario_fault_clear(ctx->ses.sc, id, NULL, 0);
			return ctx_error(ctx, "inject %s: %s", argv[1], err);
		}
	}
	as_fault_describe(&f, what, sizeof what);
	flt_trigger_text(&f, when, sizeof when);
	ctx_info(ctx, "fault #%d prepared: %s, %s, in every start\n", id, what,
	         when);
	if (late)
		ctx_printf(ctx, "note: this start is at %.3f s, past %g s: the fault "
		         "waits for the next start\n", now, f.at);
	/* a start under way logs the fault as it applies; one not yet
	 * pressed logs it again when the button makes its own start, so its
	 * arming here is no news (as `reset' treats its faults) */
	if (ctx->ses.sim != NULL && flt_not_started(ctx->ses.sim))
		ctx->ses.events_shown = as_sim_event_count(ctx->ses.sim);
	else if (ctx->ses.sim != NULL)
		cmd_print_new_events(ctx);
	flt_mode_note(ctx, ctx->ses.sc, &f);
	return CMD_OK;
}

/* When a fault acts, from its state: since (until) when it applies,
 * when it is due, or its trigger; the one wording for one engine's
 * faults and a plant's (cmd-plant-fault.c). */
void
cmd_fault_when(const as_fault_info *fi, const char *now, char *buf,
               size_t len)
{
	char dur[48] = "";

	if (fi->f.duration > 0)
		snprintf(dur, sizeof dur, " for %g s", fi->f.duration);
	if (fi->state == AS_FAULT_ACTIVE && isfinite(fi->t_clear))
		snprintf(buf, len, "since %.3f s, until %.3f s", fi->t_applied,
		         fi->t_clear);
	else if (fi->state == AS_FAULT_ACTIVE)
		snprintf(buf, len, "since %.3f s", fi->t_applied);
	else if (fi->state == AS_FAULT_ARMED)
		snprintf(buf, len, "due at %.3f s%s", fi->t_due, dur);
	else if (fi->f.trigger == AS_TRIG_WHEN || fi->f.trigger == AS_TRIG_ON ||
	         !isfinite(fi->t_due))
		cmd_fault_trigger(&fi->f, now, buf, len);
	else
		snprintf(buf, len, "at %.3f s%s", fi->t_due, dur);
}

static void
flt_when(const as_fault_info *fi, char *buf, size_t len)
{
	cmd_fault_when(fi, "from the start button", buf, len);
}

/* One prepared fault: its state in the start (pressed) or "prepared". */
static void
flt_list_one(cmd_ctx *ctx, int id, const as_fault *f, int started)
{
	as_fault_info fi;
	char what[96], when[600];
	const char *state = "prepared";

	as_fault_describe(f, what, sizeof what);
	flt_trigger_text(f, when, sizeof when);
	if (started && as_sim_fault_find(ctx->ses.sim, id, &fi) == 0) {
		state = flt_state_names[fi.state];
		flt_when(&fi, when, sizeof when);
	} else if (started) {
		/* gone from this start, or added after its time had passed */
		state = f->duration > 0 ? "expired" : "next";
	}
	ctx_printf(ctx, "#%-3d %-9s  %-36s  %s\n", id, state, what, when);
}

static int
flt_faults(cmd_ctx *ctx, int argc, char **argv)
{
	as_fault_info fi;
	as_fault f;
	char what[96], when[600];
	int i, id, n = as_scenario_fault_count(ctx->ses.sc), shown = 0, hidden = 0;
	int started = ctx->ses.sim != NULL && as_sim_metrics(ctx->ses.sim)->started;

	(void)argc;
	(void)argv;
	if (ctx->ses.plant != NULL)
		return plant_fault_list(ctx);
	for (i = 0; i < n; i++) {
		id = as_scenario_fault_at(ctx->ses.sc, i, &f);
		if (exercise_fault_hidden(ctx, id)) {
			hidden++;
			continue;
		}
		flt_list_one(ctx, id, &f, started);
		shown++;
	}
	/* a fault of this start alone (the dashboard's compare columns or
	 * a library caller put it there): listed, marked as such */
	for (i = 0; ctx->ses.sim != NULL && i < as_sim_fault_count(ctx->ses.sim); i++) {
		int j, prepared = 0;

		as_sim_fault_at(ctx->ses.sim, i, &fi);
		for (j = 0; j < n; j++)
			prepared |= as_scenario_fault_at(ctx->ses.sc, j, NULL) == fi.id;
		if (prepared)
			continue;
		as_fault_describe(&fi.f, what, sizeof what);
		flt_when(&fi, when, sizeof when);
		ctx_printf(ctx, "#%-3d %-9s  %-36s  %s (this start only)\n",
		           fi.id, flt_state_names[fi.state], what, when);
		shown++;
	}
	if (hidden > 0)
		ctx_printf(ctx, "%d prepared fault%s hidden (the trainee's view; "
		           "shown once %s)\n", hidden, hidden == 1 ? "" : "s",
		           hidden == 1 ? "it acts" : "they act");
	else if (shown == 0)
		ctx_printf(ctx, "no faults\n");
	return CMD_OK;
}

/* From the prepared faults and from the start (whose effect ends now). */
static int
flt_clear(cmd_ctx *ctx, int argc, char **argv)
{
	const char *a = argv[1];
	char err[256], *end;
	as_fault_info fi;
	long id = -1;
	int n = 0, in_sim;

	(void)argc;
	if (strcmp(a, "all") != 0) {
		id = strtol(a[0] == '#' ? a + 1 : a, &end, 10);
		if (end == a || *end != '\0' || id < 1 || id > 1000000)
			return ctx_error(ctx, "clear: '%s' is not a fault id; "
			                 "'faults' lists them", a);
	}
	if (ctx->ses.plant != NULL)
		return plant_fault_clear(ctx, id);
	in_sim = ctx->ses.sim != NULL && (id == -1 ?
	         as_sim_fault_count(ctx->ses.sim) > 0 :
	         as_sim_fault_find(ctx->ses.sim, (int)id, &fi) == 0);
	if (as_scenario_fault_clear(ctx->ses.sc, (int)id, err, sizeof err) > 0)
		n++;
	if (in_sim && as_sim_fault_clear(ctx->ses.sim, (int)id, err,
	                                 sizeof err) > 0)
		n++;
	if (n == 0 && id != -1)
		return ctx_error(ctx, "no fault #%ld; 'faults' lists them", id);
	if (ctx->ses.sim != NULL)
		cmd_print_new_events(ctx);
	return CMD_OK;
}

/* A line per fault word from the library's table, the modes the
 * mode-bound ones act in from its table of modes, then the triggers. */
void
cmd_fault_help(cmd_ctx *ctx)
{
	char fb[96], tq[96];

	for (int i = 0; i < as_fault_word_count(); i++) {
		const as_fault_word *fw = as_fault_word_at(i);
		char head[64];

		snprintf(head, sizeof head, "%s %s", fw->name, fw->args);
		cmd_help_item(ctx, 33, head, fw->help);
	}
	as_mode_list(AS_MODEF_FEEDBACK, fb, sizeof fb);
	as_mode_list(AS_MODEF_TORQUE, tq, sizeof tq);
	ctx_printf(ctx, "sensor faults act only where a controller reads the "
	           "speed\n(%s); the allocation fault only where it asks a "
	           "torque\n(%s).\n", fb, tq);
	for (int i = 0; flt_trigger_help[i] != NULL; i++)
		ctx_printf(ctx, "%s\n", flt_trigger_help[i]);
	cmd_help_item(ctx, 33, "receiver R isolated|leak RATE",
	              "a plant's receiver: its valve stuck shut (no engine "
	              "draws on it, no compressor charges it), or RATE kg/s to "
	              "the room (0.0001 .. 0.5; g/s, kg/h)");
	cmd_help_item(ctx, 33, "compressor C failed",
	              "a plant's compressor delivers nothing");
	for (int i = 0; flt_plant_help[i] != NULL; i++)
		ctx_printf(ctx, "%s\n", flt_plant_help[i]);
}

const as_scenario *
cmd_fault_scenario(cmd_ctx *ctx, const char *cmd, int no_faults,
                   as_scenario **own)
{
	*own = NULL;
	if (!no_faults)
		return ctx->ses.sc;
	*own = as_scenario_dup(ctx->ses.sc);
	if (*own == NULL) {
		ctx_error(ctx, "%s: out of memory", cmd);
		return NULL;
	}
	as_scenario_fault_clear(*own, -1, NULL, 0);
	return *own;
}

void
cmd_faults_line(cmd_ctx *ctx, const as_scenario *sc, int no_faults,
                int csv)
{
	char line[1600], left[64] = "";
	int n = as_scenario_fault_count(ctx->ses.sc);

	as_scenario_faults_line(sc, line, sizeof line);
	if (no_faults)
		snprintf(left, sizeof left, " (--no-faults: %d prepared left out)",
		         n);
	if (csv) {
		fprintf(ctx->io.err, "faults: %s%s\n", line, left);
		fflush(ctx->io.err);
	} else {
		ctx_printf(ctx, "faults: %s%s\n", line, left);
	}
}

static void
flt_warn(cmd_ctx *ctx, const char *what, int id, const char *text)
{
	if (ctx->io.source != NULL)
		fprintf(ctx->io.err, "%s:%ld: ", ctx->io.source, ctx->io.line);
	fprintf(ctx->io.err, "save: warning: fault #%d (%s) %s\n", id, text, what);
}

void
cmd_faults_save_warnings(cmd_ctx *ctx)
{
	as_fault_info fi;
	char what[96];
	int i, j, prepared, live = flt_under_way(ctx->ses.sim);

	for (i = 0; ctx->ses.sim != NULL && i < as_sim_fault_count(ctx->ses.sim); i++) {
		as_sim_fault_at(ctx->ses.sim, i, &fi);
		as_fault_describe(&fi.f, what, sizeof what);
		for (j = prepared = 0; j < as_scenario_fault_count(ctx->ses.sc); j++)
			prepared |= as_scenario_fault_at(ctx->ses.sc, j, NULL) == fi.id;
		if (!prepared)
			flt_warn(ctx, "belongs to this start alone; not saved", fi.id,
			         what);
		else if (live && fi.state != AS_FAULT_SCHEDULED)
			flt_warn(ctx, "is saved at its trigger; its state in the "
			         "start under way is not", fi.id, what);
	}
	fflush(ctx->io.err);
}
