/*
 * cmd-plant-fault.c - `inject', `faults' and `clear' while a plant is
 * loaded: an engine's fault for one engine ("inject misfire 3 engine G2";
 * without the engine words, the engine `engine NAME' chose), and the
 * plant's own ("inject receiver R1 isolated", "inject receiver R2 leak
 * 0.05 kg/s", "inject compressor C1 failed").  The plant keeps and
 * decides them (src/sim/plant_faults.c); this file reads the words and
 * shows the table.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "airstart/params.h"
#include "airstart/plant.h"
#include "airstart/plant_faults.h"
#include "airstart/words.h"
#include "cli/cmd-plant-fault.h"
#include "cli/complete_impl.h"

/* The plant's own faults' events its log keeps (plant_faults.h's
 * ring). */
#define PF_LOG_KEPT 64

static const char *const pf_state_names[] = { "scheduled", "armed", "active" };

static const as_plant_desc *
pf_desc(const cmd_ctx *ctx)
{
	return as_plant_desc_of(ctx->ses.plant);
}

/* The engine named, or -1 after an error with the nearest name and the
 * engines there are. */
static int
pf_engine(cmd_ctx *ctx, const char *name)
{
	const as_plant_desc *d = pf_desc(ctx);
	char names[AS_PLANT_MAX_ENGINES * (AS_PLANT_NAME_MAX + 2)] = "";
	int i = as_plant_desc_find(d, name), best = 0, bd = 1 << 30;

	if (i >= 0)
		return i;
	for (int k = 0; k < as_plant_desc_engines(d); k++) {
		const char *nm = as_plant_desc_engine(d, k)->name;
		int dist = as_edit_distance(name, nm);
		if (dist < bd) {
			bd = dist;
			best = k;
		}
		strcat(names, k ? ", " : "");
		strcat(names, nm);
	}
	if (bd <= 2)
		ctx_error(ctx, "inject: no engine '%s' in plant %s; did you mean "
		          "'%s'? (its engines: %s)", name, as_plant_desc_name(d),
		          as_plant_desc_engine(d, best)->name, names);
	else
		ctx_error(ctx, "inject: no engine '%s' in plant %s; its engines: "
		          "%s", name, as_plant_desc_name(d), names);
	return -1;
}

/* The plant's own: "R1: fault #2: isolated, now (t = 0.000 s), until
 * cleared". */
static int
pf_inject_air(cmd_ctx *ctx, const char *text)
{
	as_plant_fault pf;
	char err[600], what[96], when[640], now[64];
	int id;

	if (as_plant_fault_parse(ctx->ses.plant, text, &pf, err,
	                         sizeof err) != 0)
		return ctx_error(ctx, "inject: %s", err);
	if ((id = as_plant_fault_add(ctx->ses.plant, &pf, err,
	                             sizeof err)) < 0)
		return ctx_error(ctx, "inject %s: %s", text, err);
	as_plant_fault_describe(&pf, what, sizeof what);
	snprintf(now, sizeof now, "now (plant t = %.3f s)",
	         as_plant_time(ctx->ses.plant));
	cmd_fault_trigger(&pf.f, now, when, sizeof when);
	if (pf.f.trigger == AS_TRIG_AT)
		snprintf(when, sizeof when, "at %.3f s on the plant's clock",
		         pf.f.at);
	if (pf.f.trigger == AS_TRIG_AT && pf.f.duration > 0)
		snprintf(when + strlen(when), sizeof when - strlen(when),
		         " for %g s", pf.f.duration);
	ctx_info(ctx, "%s: fault #%d: %s, %s%s\n",
	         as_plant_fault_part_name(ctx->ses.plant, &pf), id, what, when,
	         pf.f.duration > 0 ? "" : ", until cleared");
	return CMD_OK;
}

/* The words "engine NAME" taken out of argv (the last pair, wherever
 * it stands: after the fault as a rule, before it as well): the engine's
 * index, the chosen engine's without them, or -1 after an error. */
static int
pf_take_engine(cmd_ctx *ctx, int *argc, char **argv)
{
	for (int j = *argc - 1; j >= 1; j--) {
		int i;
		if (strcmp(argv[j], "engine") != 0)
			continue;
		if (j + 1 >= *argc) {
			ctx_error(ctx, "inject: engine which? e.g. inject misfire 3 "
			          "engine %s", as_plant_desc_engine(pf_desc(ctx), 0)
			          ->name);
			return -1;
		}
		if ((i = pf_engine(ctx, argv[j + 1])) < 0)
			return -1;
		for (int k = j; k + 2 < *argc; k++)
			argv[k] = argv[k + 2];
		*argc -= 2;
		return i;
	}
	return (int)ctx->ses.plant_sel;
}

int
plant_fault_inject(cmd_ctx *ctx, int argc, char **argv, flt_error_fn perr,
                   flt_note_fn note)
{
	as_plant_fault pf;
	char text[512], err[600], what[96], when[640];
	const char *name;
	int i, id;

	if (strcmp(argv[1], "receiver") == 0 || strcmp(argv[1], "compressor") == 0) {
		if (cmd_join(argc, argv, 1, text, sizeof text) != 0)
			return ctx_error(ctx, "inject: the fault is too long");
		return pf_inject_air(ctx, text);
	}
	if (strcmp(argv[1], "crank-angle") == 0)
		return ctx_error(ctx, "inject crank-angle: with a plant, each "
		                 "engine's crank angle is its scenario's "
		                 "engine.crank_angle (the plant file's set lines)");
	if ((i = pf_take_engine(ctx, &argc, argv)) < 0)
		return CMD_ERROR;
	name = as_plant_desc_engine(pf_desc(ctx), i)->name;
	if (argc < 2)
		return ctx_error(ctx, "usage: inject KIND ARGS [WHEN] [for T] "
		                 "engine %s", name);
	if (cmd_join(argc, argv, 1, text, sizeof text) != 0)
		return ctx_error(ctx, "inject: the fault is too long");
	if (as_plant_engine_fault_parse(ctx->ses.plant, i, text, &pf, err,
	                                sizeof err) != 0)
		return perr(ctx, argv[1], err);
	if ((id = as_plant_fault_add(ctx->ses.plant, &pf, err, sizeof err)) < 0)
		return ctx_error(ctx, "inject %s: %s", argv[1], err);
	as_fault_describe(&pf.f, what, sizeof what);
	cmd_fault_trigger(&pf.f, "from the start button", when, sizeof when);
	ctx_info(ctx, "%s: fault #%d prepared: %s, %s, in every start of %s\n",
	         name, id, what, when, name);
	note(ctx, as_plant_desc_scenario(pf_desc(ctx), i), &pf.f);
	return CMD_OK;
}

/* When a fault acts, from its state: in the single engine's words. */
static void
pf_when(const as_plant_fault_info *pi, char *buf, size_t len)
{
	as_fault_info fi;

	memset(&fi, 0, sizeof fi);
	fi.id = pi->id;
	fi.f = pi->pf.f;
	fi.state = pi->state;
	fi.t_due = pi->t_due;
	fi.t_applied = pi->t_applied;
	fi.t_clear = pi->t_clear;
	cmd_fault_when(&fi, "from the start button", buf, len);
}

static void
pf_list_one(cmd_ctx *ctx, const as_plant_fault_info *fi)
{
	const as_plant *p = ctx->ses.plant;
	char what[96], when[700], leaked[48] = "";
	const char *state;

	as_plant_fault_describe(&fi->pf, what, sizeof what);
	if (fi->pf.part != AS_PP_ENGINE) {
		state = pf_state_names[fi->state];
		pf_when(fi, when, sizeof when);
		if (fi->pf.kind == AS_PF_LEAK && fi->leaked > 0)
			snprintf(leaked, sizeof leaked, "; %.3f kg let out",
			         fi->leaked);
		if (fi->state != AS_FAULT_ACTIVE && fi->pf.f.trigger == AS_TRIG_AT)
			snprintf(when, sizeof when, "at %.3f s (the plant's clock)",
			         fi->t_due);
	} else {
		const as_sim *s = as_plant_sim(p, fi->pf.index);
		int started = as_sim_metrics(s)->started;
		cmd_fault_trigger(&fi->pf.f, "from the start button", when,
		                  sizeof when);
		state = "prepared";
		if (started && fi->in_start) {
			state = pf_state_names[fi->state];
			pf_when(fi, when, sizeof when);
		} else if (started) {
			state = fi->pf.f.duration > 0 ? "expired" : "next";
		}
	}
	ctx_printf(ctx, "%-4s #%-3d %-9s  %-36s  %s%s\n",
	           as_plant_fault_part_name(p, &fi->pf), fi->id, state, what,
	           when, leaked);
}

/* An engine's faults its own scenario gave it (not injected here). */
static int
pf_list_engine_own(cmd_ctx *ctx, int i)
{
	const as_sim *s = as_plant_sim(ctx->ses.plant, i);
	as_plant_fault_info pi;
	as_fault_info fi;
	int shown = 0;

	for (int k = 0; k < as_sim_fault_count(s); k++) {
		char what[96];
		int ours = 0;
		as_sim_fault_at(s, k, &fi);
		for (int j = 0; j < as_plant_fault_count(ctx->ses.plant); j++)
			ours |= as_plant_fault_at(ctx->ses.plant, j, &pi) == fi.id &&
			        pi.pf.part == AS_PP_ENGINE;
		if (ours)
			continue;
		as_fault_describe(&fi.f, what, sizeof what);
		ctx_printf(ctx, "%-4s #%-3d %-9s  %-36s  (from its scenario)\n",
		           as_plant_desc_engine(pf_desc(ctx), i)->name, fi.id,
		           pf_state_names[fi.state], what);
		shown++;
	}
	return shown;
}

int
plant_fault_list(cmd_ctx *ctx)
{
	as_plant_fault_info fi;
	int n = as_plant_fault_count(ctx->ses.plant), shown = 0;

	if (ctx->trainee_view && n > 0) {
		ctx_printf(ctx, "%d fault%s of the plant hidden (the trainee's "
		           "view)\n", n, n == 1 ? "" : "s");
		return CMD_OK;
	}
	for (int i = 0; i < n; i++) {
		as_plant_fault_at(ctx->ses.plant, i, &fi);
		pf_list_one(ctx, &fi);
		shown++;
	}
	for (int i = 0; i < as_plant_desc_engines(pf_desc(ctx)); i++)
		shown += pf_list_engine_own(ctx, i);
	if (shown == 0)
		ctx_printf(ctx, "no faults\n");
	return CMD_OK;
}

int
plant_fault_clear(cmd_ctx *ctx, long id)
{
	char err[300];
	int n = as_plant_fault_clear(ctx->ses.plant, (int)id, err, sizeof err);

	if (n < 0)
		return ctx_error(ctx, "%s", err);
	if (!ctx->io.quiet)
		ctx_info(ctx, "%d fault%s cleared\n", n, n == 1 ? "" : "s");
	return CMD_OK;
}

int
plant_fault_save(cmd_ctx *ctx, const char *path)
{
	const as_plant *p = ctx->ses.plant;
	char err[700];
	int n = as_plant_fault_count(p);

	if (as_plant_save(p, path, err, sizeof err) != 0)
		return ctx_error(ctx, "save: %s", err);
	ctx_info(ctx, "saved plant %s to %s (%d fault%s in [faults]); its "
	         "engines' scenarios are named, not written\n",
	         as_plant_desc_name(as_plant_desc_of(p)), path, n,
	         n == 1 ? "" : "s");
	return CMD_OK;
}

/* The plant's own faults that took effect or ended after t0 (s on its
 * clock), a line each from the plant's log: what a start or a run of the
 * plant did to its air. */
void
plant_fault_news(cmd_ctx *ctx, double t0)
{
	const as_plant *p = ctx->ses.plant;
	as_plant_fault_event e;
	as_plant_fault f;

	if (ctx->io.quiet || ctx->trainee_view)
		return;
	for (int k = 0; k < as_plant_fault_event_count(p); k++) {
		if (as_plant_fault_event_at(p, k, &e) != 0 || !(e.t > t0))
			continue;
		memset(&f, 0, sizeof f);
		f.part = e.part;
		f.index = e.index;
		if (e.kind == AS_EV_FAULT)
			ctx_printf(ctx, "%s: fault %s from %.3f s\n",
			           as_plant_fault_part_name(p, &f), e.text, e.t);
		else
			ctx_printf(ctx, "%s: fault %s at %.3f s\n",
			           as_plant_fault_part_name(p, &f), e.text, e.t);
	}
}

/* One line of the plant's log, as the single engine's `events' prints
 * its own with the name of the part before it. */
typedef struct pf_line {
	double t;
	int rank;            /* engines by name, the plant's parts after */
	int seq;             /* the order logged, for ties */
	const char *who;
	int kind;
	char text[200];
} pf_line;

static int
pf_line_cmp(const void *a, const void *b)
{
	const pf_line *x = a, *y = b;

	if (x->t != y->t)
		return x->t < y->t ? -1 : 1;
	if (x->rank != y->rank)
		return x->rank < y->rank ? -1 : 1;
	return (x->seq > y->seq) - (x->seq < y->seq);
}

/* The rank of engine i among the engines by name (the file's order
 * decides nothing). */
static int
pf_rank(const as_plant_desc *d, int i)
{
	int r = 0;

	for (int k = 0; k < as_plant_desc_engines(d); k++)
		r += strcmp(as_plant_desc_engine(d, k)->name,
		            as_plant_desc_engine(d, i)->name) < 0;
	return r;
}

int
plant_fault_events(cmd_ctx *ctx)
{
	const as_plant *p = ctx->ses.plant;
	const as_plant_desc *d = as_plant_desc_of(p);
	int ne = as_plant_desc_engines(d), n = 0, cap = PF_LOG_KEPT;
	pf_line *l;

	for (int i = 0; i < ne; i++)
		cap += as_sim_event_count(as_plant_sim(p, i));
	if ((l = calloc((size_t)cap, sizeof *l)) == NULL)
		return ctx_error(ctx, "out of memory");
	for (int i = 0; i < ne; i++) {
		const as_sim *s = as_plant_sim(p, i);
		for (int k = 0; k < as_sim_event_count(s) && n < cap; k++, n++) {
			const as_event *ev = as_sim_event_at(s, k);
			l[n].t = as_plant_engine_clock(p, i) + ev->t;
			l[n].rank = pf_rank(d, i);
			l[n].who = as_plant_desc_engine(d, i)->name;
			l[n].kind = (int)ev->kind;
			snprintf(l[n].text, sizeof l[n].text, "%s", ev->text);
			l[n].seq = n;
		}
	}
	for (int k = 0; k < as_plant_fault_event_count(p) && n < cap; k++) {
		as_plant_fault_event e;
		as_plant_fault f;
		if (as_plant_fault_event_at(p, k, &e) != 0)
			continue;
		memset(&f, 0, sizeof f);
		f.part = e.part;
		f.index = e.index;
		l[n].t = e.t;
		l[n].rank = ne;
		l[n].who = as_plant_fault_part_name(p, &f);
		l[n].kind = e.kind;
		snprintf(l[n].text, sizeof l[n].text, "%s", e.text);
		l[n].seq = n;
		n++;
	}
	qsort(l, (size_t)n, sizeof *l, pf_line_cmp);
	for (int k = 0; k < n; k++)
		/* the trainee's: symptoms, no causes */
		if (!ctx->trainee_view ||
		    !as_event_is_cause((as_event_kind)l[k].kind))
			ctx_printf(ctx, "%8.3f s  %-4s  %-14s  %s\n", l[k].t, l[k].who,
		           as_event_name((as_event_kind)l[k].kind), l[k].text);
	if (n == 0)
		ctx_printf(ctx, "no events yet: 'start all' or 'run TIME'\n");
	free(l);
	return CMD_OK;
}

/* "R1 isolated, R2 leak 0.05 kg/s, C1 failed": what acts on the plant's
 * air now; "" when nothing does. */
void
plant_fault_acting(const as_plant *p, char *buf, size_t len)
{
	const as_plant_desc *d = as_plant_desc_of(p);
	size_t o = 0;

	buf[0] = '\0';
	for (int r = 0; r < as_plant_desc_receivers(d) && o < len; r++) {
		const char *nm = as_plant_desc_receiver(d, r)->name;
		if (as_plant_receiver_isolated(p, r))
			o += (size_t)snprintf(buf + o, len - o, "%s%s isolated",
			                      o ? ", " : "", nm);
		if (as_plant_receiver_leak(p, r) > 0 && o < len)
			o += (size_t)snprintf(buf + o, len - o, "%s%s leak %g kg/s",
			                      o ? ", " : "", nm,
			                      as_plant_receiver_leak(p, r));
	}
	for (int c = 0; c < as_plant_desc_compressors(d) && o < len; c++)
		if (as_plant_compressor_failed(p, c))
			o += (size_t)snprintf(buf + o, len - o, "%s%s failed",
			                      o ? ", " : "",
			                      as_plant_desc_compressor(d, c)->name);
}

/* Completion of `inject' with a plant: the parts' words and names, the
 * engines after "engine"; 1 when that is all there is to offer. */
int
plant_fault_complete(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	static const char *const rk[] = { "isolated", "leak", NULL };
	static const char *const ck[] = { "failed", NULL };
	const as_plant_desc *d;

	if (ctx->ses.plant == NULL)
		return 0;
	d = pf_desc(ctx);
	if (nw == 1) {
		cpl_add(c, "receiver");
		cpl_add(c, "compressor");
		return 0;
	}
	if (strcmp(w[nw - 1], "engine") == 0) {
		plant_cpl_engines(c, ctx, 0);
		return 1;
	}
	if (strcmp(w[1], "receiver") == 0 || strcmp(w[1], "compressor") == 0) {
		int rcv = w[1][0] == 'r';
		if (nw == 2)
			for (int k = 0; k < (rcv ? as_plant_desc_receivers(d) :
			                     as_plant_desc_compressors(d)); k++)
				cpl_add(c, rcv ? as_plant_desc_receiver(d, k)->name :
				        as_plant_desc_compressor(d, k)->name);
		else if (nw == 3)
			cpl_words(c, rcv ? rk : ck);
		else
			return 0;
		return 1;
	}
	/* after the fault's own words, the engine it is for */
	if (nw >= 3)
		cpl_add(c, "engine");
	return 0;
}
