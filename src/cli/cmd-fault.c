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

static int flt_inject(cmd_ctx *, int, char **);
static int flt_faults(cmd_ctx *, int, char **);
static int flt_clear(cmd_ctx *, int, char **);

const cmd_entry cmd_inject_entry = {
	"inject", NULL, "faults", 1, -1,
	"KIND ARGS [WHEN] [for T]",
	"a fault now, at T, after T or on EVENT [+ DELAY]",
	flt_inject
};
const cmd_entry cmd_faults_entry = {
	"faults", NULL, "faults", 0, 0, "",
	"the active and scheduled faults with their ids", flt_faults
};
const cmd_entry cmd_clear_entry = {
	"clear", NULL, "faults", 1, 1, "ID|all",
	"remove a fault (or all), undoing its effect", flt_clear
};

/* Every word `inject' takes, for "did you mean" and completion. */
const char *const cmd_fault_kinds[] = {
	"misfire", "friction", "starter-wear", "valve", "leak",
	"ignition-delay", "crank-angle", "sensor", "allocation", NULL
};

/* `help inject': every kind with its arguments, one line each. */
const char *const cmd_fault_help[] = {
	"  misfire CYL[,CYL..]|all          cylinders burn nothing",
	"  friction [TERM] SCALE            static, coulomb, viscous, stribeck "
	"or all",
	"  starter-wear SCALE               starter torque times 0..1",
	"  valve stuck open|closed|OPENING  release valve ignores commands",
	"  leak RATE                        kg/s out of the bottle",
	"  ignition-delay S                 ignition live S after fuel-on",
	"  sensor noise SD|dropout|bias B   speed sensor: SD and B in rpm; "
	"dropout",
	"                                   holds the last reading",
	"  allocation Q                     allocation error q of Eq. 7.1",
	"  crank-angle DEG                  initial angle of the next start",
	"sensor faults act only in the feedback modes (pid, pid-aw, smc, and "
	"dual's",
	"switch); allocation only in pid, pid-aw and smc.",
	"WHEN: at T | after T | on EVENT [+ DELAY]; 'for D' ends it after D.",
	NULL
};

static const char *const flt_state_names[] = { "scheduled", "armed", "active" };

static int
flt_is_keyword(const char *w)
{
	return strcmp(w, "at") == 0 || strcmp(w, "after") == 0 ||
	       strcmp(w, "on") == 0 || strcmp(w, "for") == 0;
}

/* A quantity from argv[*i..] up to the next keyword, e.g. "2.5 s". */
static int
flt_value(cmd_ctx *ctx, int argc, char **argv, int *i, as_quantity q,
          const char *unit, const char *what, double *out)
{
	char text[128] = "", err[256];
	int j;

	for (j = *i; j < argc && !flt_is_keyword(argv[j]); j++) {
		if (strlen(text) + strlen(argv[j]) + 2 > sizeof text)
			return ctx_error(ctx, "inject: %s too long", what);
		if (j > *i)
			strcat(text, " ");
		strcat(text, argv[j]);
	}
	if (j == *i)
		return ctx_error(ctx, "inject: %s missing", what);
	*i = j;
	if (as_unit_parse(q, unit, text, out, err, sizeof err) != 0)
		return ctx_error(ctx, "inject: %s: %s", what, err);
	return CMD_OK;
}

static int
flt_cylinders(cmd_ctx *ctx, const char *list, unsigned *mask)
{
	char buf[32], *end;
	const char *p = list;
	long c, n = 0;

	if (as_scenario_format(ctx->sc, "engine.cylinders", buf,
	                       sizeof buf) == 0)
		n = strtol(buf, NULL, 10);
	if (n < 1 || n > 32)
		return ctx_error(ctx, "inject: cannot tell the cylinder count");
	if (strcmp(list, "all") == 0) {
		*mask = n == 32 ? ~0u : (1u << n) - 1u;
		return CMD_OK;
	}
	*mask = 0;
	for (;;) {
		c = strtol(p, &end, 10);
		if (end == p || (*end != ',' && *end != '\0'))
			return ctx_error(ctx, "inject misfire: '%s': give "
			                 "cylinder numbers 1..%ld as 3 or 2,5 or "
			                 "all", list, n);
		if (c < 1 || c > n)
			return ctx_error(ctx, "inject misfire: no cylinder %ld; "
			                 "this engine has cylinders 1..%ld", c, n);
		*mask |= 1u << (c - 1);
		if (*end == '\0')
			return CMD_OK;
		p = end + 1;
	}
}

/* sensor noise SD | dropout | bias B, SD and B in rpm by default. */
static int
flt_sensor(cmd_ctx *ctx, int argc, char **argv, int *i, as_fault *f)
{
	const char *w = *i < argc ? argv[*i] : "";

	(*i)++;
	if (strcmp(w, "dropout") == 0) {
		f->term = AS_SENSOR_DROPOUT;
		return CMD_OK;
	}
	if (strcmp(w, "noise") == 0) {
		f->term = AS_SENSOR_NOISE;
		return flt_value(ctx, argc, argv, i, AS_QTY_SPEED, "rpm",
		                 "sensor noise SD", &f->value);
	}
	if (strcmp(w, "bias") == 0) {
		f->term = AS_SENSOR_BIAS;
		return flt_value(ctx, argc, argv, i, AS_QTY_SPEED, "rpm",
		                 "sensor bias", &f->value);
	}
	return ctx_error(ctx, "usage: inject sensor noise SD|dropout|bias B");
}

/* The kind and its own arguments, argv[1] up to the first keyword. */
static int
flt_kind_args(cmd_ctx *ctx, int argc, char **argv, int *i, as_fault *f)
{
	const char *kind = argv[1];
	int t, k = as_fault_kind_parse(kind);

	*i = 2;
	switch (k) {
	case AS_FAULT_MISFIRE:
		if (*i >= argc || flt_is_keyword(argv[*i]))
			return ctx_error(ctx, "usage: inject misfire CYL[,CYL..]"
			                 "|all");
		return flt_cylinders(ctx, argv[(*i)++], &f->cylinders);
	case AS_FAULT_FRICTION:
		f->term = AS_FT_ALL;
		for (t = AS_FT_ALL; *i < argc && t <= AS_FT_STRIBECK; t++)
			if (strcmp(argv[*i], as_friction_term_name(t)) == 0) {
				f->term = t;
				(*i)++;
				break;
			}
		return flt_value(ctx, argc, argv, i, AS_QTY_NONE, "-",
		                 "friction scale", &f->value);
	case AS_FAULT_STARTER_WEAR:
		return flt_value(ctx, argc, argv, i, AS_QTY_NONE, "-",
		                 "starter-wear scale", &f->value);
	case AS_FAULT_VALVE_STUCK:
		if (*i >= argc || strcmp(argv[*i], "stuck") != 0)
			return ctx_error(ctx, "usage: inject valve stuck "
			                 "open|closed|OPENING");
		(*i)++;
		if (*i < argc && strcmp(argv[*i], "open") == 0) {
			f->value = 1.0;
			(*i)++;
			return CMD_OK;
		}
		if (*i < argc && strcmp(argv[*i], "closed") == 0) {
			f->value = 0.0;
			(*i)++;
			return CMD_OK;
		}
		return flt_value(ctx, argc, argv, i, AS_QTY_FRACTION, "-",
		                 "valve opening", &f->value);
	case AS_FAULT_LEAK:
		return flt_value(ctx, argc, argv, i, AS_QTY_MASS_FLOW, "kg/s",
		                 "leak rate", &f->value);
	case AS_FAULT_IGNITION_DELAY:
		return flt_value(ctx, argc, argv, i, AS_QTY_TIME, "s",
		                 "ignition delay", &f->value);
	case AS_FAULT_SENSOR:
		return flt_sensor(ctx, argc, argv, i, f);
	case AS_FAULT_ALLOCATION:
		return flt_value(ctx, argc, argv, i, AS_QTY_NONE, "-",
		                 "allocation q", &f->value);
	default:
		break;
	}
	{
		const char *best = cmd_fault_kinds[0];
		int j, d, bd = 1 << 30;

		for (j = 0; cmd_fault_kinds[j] != NULL; j++) {
			d = cmd_edit_distance(kind, cmd_fault_kinds[j]);
			if (d < bd) {
				bd = d;
				best = cmd_fault_kinds[j];
			}
		}
		return ctx_error(ctx, "unknown fault '%s'; did you mean '%s'? "
		                 "(misfire, friction, starter-wear, valve, "
		                 "leak, ignition-delay, sensor, allocation, "
		                 "crank-angle)", kind, best);
	}
}

/* at T | after T | on EVENT [+ DELAY], then for DURATION. */
static int
flt_trigger(cmd_ctx *ctx, int argc, char **argv, int i, as_fault *f,
            double now)
{
	int st, seen = 0;
	double v;

	while (i < argc) {
		const char *kw = argv[i++];

		if (strcmp(kw, "for") == 0) {
			if ((st = flt_value(ctx, argc, argv, &i, AS_QTY_TIME, "s",
			                    "duration", &f->duration)) != CMD_OK)
				return st;
			if (!(f->duration > 0))
				return ctx_error(ctx, "inject: the duration must "
				                 "be positive");
			continue;
		}
		if (seen++ || !flt_is_keyword(kw))
			return cmd_usage(ctx, &cmd_inject_entry);
		if (strcmp(kw, "on") == 0) {
			int ev;

			if (i >= argc)
				return ctx_error(ctx, "inject: on which event?");
			ev = as_event_parse(argv[i]);
			if (ev < 0 || ev == AS_EV_FAULT || ev == AS_EV_FAULT_CLEARED)
				return ctx_error(ctx, "inject: unknown event '%s'; "
				                 "see man airstart, EVENTS", argv[i]);
			f->trigger = AS_TRIG_ON;
			f->on = (as_event_kind)ev;
			f->at = 0.0;
			i++;
			if (i < argc && argv[i][0] == '+') {
				if (argv[i][1] == '\0')
					i++;
				else
					argv[i]++;
				if ((st = flt_value(ctx, argc, argv, &i,
				                    AS_QTY_TIME, "s", "delay",
				                    &f->at)) != CMD_OK)
					return st;
			}
			continue;
		}
		if ((st = flt_value(ctx, argc, argv, &i, AS_QTY_TIME, "s", "time",
		                    &v)) != CMD_OK)
			return st;
		f->trigger = AS_TRIG_AT;
		f->at = strcmp(kw, "after") == 0 ? now + v : v;
	}
	return CMD_OK;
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
	copy = as_scenario_dup(ctx->sc);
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

/* Only the feedback modes read the speed sensor, and only the torque
 * controllers go through the allocation: say so when the fault is moot. */
static void
flt_mode_note(cmd_ctx *ctx, const as_fault *f)
{
	char mode[32] = "";
	int feedback, torque;

	if (f->kind != AS_FAULT_SENSOR && f->kind != AS_FAULT_ALLOCATION)
		return;
	as_scenario_format(ctx->sc, "control.mode", mode, sizeof mode);
	torque = strcmp(mode, "pid") == 0 || strcmp(mode, "pid-aw") == 0 ||
	         strcmp(mode, "smc") == 0;
	feedback = torque || strcmp(mode, "dual") == 0;
	if (f->kind == AS_FAULT_SENSOR ? !feedback : !torque)
		ctx_info(ctx, "note: control.mode %s does not %s; the fault has "
		         "no effect in it\n", mode,
		         f->kind == AS_FAULT_SENSOR ? "read the speed sensor" :
		         "allocate a torque");
}

/*
 * A fault goes to the engine as it stands.  Before any start, or after one
 * has ended, that is an engine at rest, ready for the next press of start
 * (which takes the faults over); a refused fault leaves everything as it
 * was, so the fresh engine is made only when the fault is accepted.
 */
static int
flt_inject(cmd_ctx *ctx, int argc, char **argv)
{
	as_fault f;
	as_sim *target = ctx->sim, *fresh = NULL;
	as_sample smp;
	char err[256];
	int i, st, id;

	if (strcmp(argv[1], "crank-angle") == 0)
		return flt_crank_angle(ctx, argc, argv);
	memset(&f, 0, sizeof f);
	f.kind = (as_fault_kind)as_fault_kind_parse(argv[1]);
	if ((st = flt_kind_args(ctx, argc, argv, &i, &f)) != CMD_OK)
		return st;
	if (i < argc && !flt_is_keyword(argv[i]))
		return ctx_error(ctx, "inject %s: unexpected '%s'", argv[1],
		                 argv[i]);
	if (target == NULL || as_sim_metrics(target)->ended ||
	    as_sim_state(target) == AS_SEQ_STOPPED) {
		fresh = as_sim_new(ctx->sc, err, sizeof err);
		if (fresh == NULL)
			return ctx_error(ctx, "%s", err);
		if (target != NULL &&
		    as_sim_faults_carry(fresh, target, err, sizeof err) != 0) {
			as_sim_free(fresh);
			return ctx_error(ctx, "%s", err);
		}
		target = fresh;
	}
	as_sim_sample(target, &smp);
	if ((st = flt_trigger(ctx, argc, argv, i, &f, smp.t)) != CMD_OK) {
		as_sim_free(fresh);
		return st;
	}
	id = as_sim_fault_add(target, &f, err, sizeof err);
	if (id < 0) {
		as_sim_free(fresh);
		return ctx_error(ctx, "inject %s: %s", argv[1], err);
	}
	if (fresh != NULL)
		ctx_set_sim(ctx, fresh);
	if (f.trigger != AS_TRIG_NOW)
		ctx_info(ctx, "fault #%d scheduled\n", id);
	cmd_print_new_events(ctx);
	flt_mode_note(ctx, &f);
	return CMD_OK;
}

static void
flt_when(const as_fault_info *fi, char *buf, size_t len)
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
	else if (fi->f.trigger == AS_TRIG_ON && fi->f.at > 0)
		snprintf(buf, len, "on %s + %g s%s", as_event_name(fi->f.on),
		         fi->f.at, dur);
	else if (fi->f.trigger == AS_TRIG_ON)
		snprintf(buf, len, "on %s%s", as_event_name(fi->f.on), dur);
	else
		snprintf(buf, len, "at %.3f s%s", fi->t_due, dur);
}

static int
flt_faults(cmd_ctx *ctx, int argc, char **argv)
{
	as_fault_info fi;
	char what[96], when[96];
	int i, n = ctx->sim != NULL ? as_sim_fault_count(ctx->sim) : 0;

	(void)argc;
	(void)argv;
	if (n == 0) {
		ctx_printf(ctx, "no faults\n");
		return CMD_OK;
	}
	for (i = 0; i < n; i++) {
		as_sim_fault_at(ctx->sim, i, &fi);
		as_fault_describe(&fi.f, what, sizeof what);
		flt_when(&fi, when, sizeof when);
		ctx_printf(ctx, "#%-3d %-9s  %-36s  %s\n", fi.id,
		           flt_state_names[fi.state], what, when);
	}
	return CMD_OK;
}

static int
flt_clear(cmd_ctx *ctx, int argc, char **argv)
{
	const char *a = argv[1];
	char err[256], *end;
	long id = -1;
	int n;

	(void)argc;
	if (strcmp(a, "all") != 0) {
		id = strtol(a[0] == '#' ? a + 1 : a, &end, 10);
		if (end == a || *end != '\0' || id < 1)
			return ctx_error(ctx, "clear: '%s' is not a fault id; "
			                 "'faults' lists them", a);
	}
	if (ctx->sim == NULL) {
		if (id == -1)
			return CMD_OK;
		return ctx_error(ctx, "no fault #%ld; 'faults' lists them", id);
	}
	n = as_sim_fault_clear(ctx->sim, (int)id, err, sizeof err);
	if (n < 0)
		return ctx_error(ctx, "%s", err);
	cmd_print_new_events(ctx);
	return CMD_OK;
}
