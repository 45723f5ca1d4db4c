/*
 * plant_snap.c - one frame of a plant, copied out of the engine library:
 * each engine's sample, state and alarms, the receivers' gauges and the
 * compressors', and the words of the plant view's rows.  Every figure is
 * the library's (as_plant_sim, as_plant_receiver_state,
 * as_plant_compressor_running); the view decides nothing.  Pure: no
 * curses.
 */
#include "view/plant_snap.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PS_BAR 1e-5
#define PS_RPM (60.0 / (2.0 * M_PI))

/* Fuel given, in the engine's own states (as_seq_state's comments). */
static int
ps_fuel_on(as_seq_state st)
{
	return st == AS_SEQ_FUEL_ON || st == AS_SEQ_FIRING ||
	       st == AS_SEQ_RUNNING;
}

static void
ps_engine(const as_plant *p, int i, view_plant_engine *e)
{
	const as_plant_desc *d = as_plant_desc_of(p);
	const as_scenario *sc = as_plant_desc_scenario(d, i);
	const as_sim *s = as_plant_sim(p, i);
	as_sample smp;

	as_sim_sample(s, &smp);
	snprintf(e->name, sizeof e->name, "%s", as_plant_desc_engine(d, i)->name);
	snprintf(e->role, sizeof e->role, "%s",
	         as_plant_role_name(as_plant_desc_engine(d, i)->role));
	e->started = as_sim_metrics(s)->started;
	e->state = e->started ? smp.state : AS_SEQ_READY;
	e->rpm = smp.speed * PS_RPM;
	e->starter_bar = smp.p_starter * PS_BAR;
	e->purge_pct = as_scenario_purges(sc) ? smp.purge * 100.0 : NAN;
	e->gas_pct = as_scenario_has_gas(sc) ? smp.gas_lel * 100.0 : NAN;
	e->fuel_on = ps_fuel_on(e->state);
	e->gas_on = e->fuel_on && as_scenario_has_gas(sc);
	e->alarms = as_sim_alarms(s);
	e->t = smp.t;
}

/* One line of the alarm list: hot when it stands or awaits its
 * acknowledgement. */
static void
ps_alarm(view_plant_snap *o, int hot, const char *text)
{
	if (o->nalarm == VIEW_PLANT_ALARMS)
		return;
	o->alarm_hot[o->nalarm] = hot;
	snprintf(o->alarm[o->nalarm++], sizeof o->alarm[0], "%.*s",
	         (int)sizeof o->alarm[0] - 1, text);
}

/* Engine i's failure and its alarm records not yet cleared and
 * acknowledged, as the panel's alarm list has them. */
static void
ps_engine_alarms(const as_plant *p, int i, view_plant_snap *o)
{
	const as_sim *s = as_plant_sim(p, i);
	view_plant_engine *e = &o->eng[i];
	char line[VIEW_PLANT_ROW_W + 200];

	if (e->state == AS_SEQ_FAILED) {
		snprintf(line, sizeof line, "%s FAILED: %s", e->name,
		         as_sim_metrics(s)->reason);
		ps_alarm(o, 1, line);
	}
	for (int k = 0; k < as_sim_alarm_count(s); k++) {
		as_alarm_info a;

		if (as_sim_alarm_at(s, k, &a) != 0 || a.state == AS_AL_CLEARED)
			continue;
		e->unacked += a.state == AS_AL_ACTIVE ||
		              a.state == AS_AL_CLEARED_UNACKED;
		snprintf(line, sizeof line, "%s %s (%s)%s%s", e->name,
		         as_alarm_kind_name(a.kind), as_alarm_state_name(a.state),
		         a.text[0] != '\0' ? ": " : "", a.text);
		ps_alarm(o, a.state != AS_AL_ACKED, line);
	}
}

static void
ps_air(const as_plant *p, view_plant_snap *o)
{
	const as_plant_desc *d = as_plant_desc_of(p);
	double scale = 0.0;

	for (int c = 0; c < o->nc; c++) {
		const as_plant_compressor *cp = as_plant_desc_compressor(d, c);
		view_plant_compressor *vc = &o->cmp[c];

		snprintf(vc->name, sizeof vc->name, "%s", cp->name);
		vc->running = as_plant_compressor_running(p, c);
		vc->rate_m3h = cp->rate * 3600.0;
		vc->cut_in_bar = cp->cut_in * PS_BAR;
		vc->cut_out_bar = cp->cut_out * PS_BAR;
		scale = fmax(scale, vc->cut_out_bar);
	}
	for (int r = 0; r < o->nr; r++)
		scale = fmax(scale, as_plant_desc_receiver(d, r)->pressure * PS_BAR);
	for (int r = 0; r < o->nr; r++) {
		const as_plant_receiver *rd = as_plant_desc_receiver(d, r);
		view_plant_receiver *vr = &o->rcv[r];
		double pg, temp, mass;

		as_plant_receiver_state(p, r, &pg, &temp, &mass);
		snprintf(vr->name, sizeof vr->name, "%s", rd->name);
		vr->volume_m3 = rd->volume;
		vr->bar = pg * PS_BAR;
		vr->kelvin = temp;
		vr->kg = mass;
		vr->scale_bar = scale;
	}
}

void
view_plant_snap_of(const as_plant *p, int sel, view_plant_snap *o)
{
	const as_plant_desc *d = as_plant_desc_of(p);

	memset(o, 0, sizeof *o);
	snprintf(o->name, sizeof o->name, "%s", as_plant_desc_name(d));
	o->t = as_plant_time(p);
	o->ne = as_plant_desc_engines(d);
	o->nr = as_plant_desc_receivers(d);
	o->nc = as_plant_desc_compressors(d);
	o->sel = sel >= 0 && sel < o->ne ? sel : 0;
	for (int i = 0; i < o->ne; i++)
		ps_engine(p, i, &o->eng[i]);
	for (int i = 0; i < o->ne; i++)
		ps_engine_alarms(p, i, o);
	ps_air(p, o);
}

void
view_plant_head(int wide, char *buf, size_t len)
{
	snprintf(buf, len, "%-4s %-15s %-9s %10s %9s  %-11s %-7s%s", "ENG",
	         "ROLE", "STATE", "SPEED", "STARTER", "PURGE/FUEL", "GAS",
	         wide ? "  EXHAUST" : "");
}

void
view_plant_row(const view_plant_engine *e, int wide, char *buf, size_t len)
{
	char pf[16], gas[16] = "no gas", lel[24] = "";
	int purging = e->state == AS_SEQ_READY ||
	              e->state == AS_SEQ_CRANKING ||
	              e->state == AS_SEQ_PURGING;

	/* the purge while it counts (a gas engine before fuel-on), else
	 * whether the fuel is given */
	if (isfinite(e->purge_pct) && purging)
		snprintf(pf, sizeof pf, "purge %3.0f %%", fmin(e->purge_pct, 999.0));
	else
		snprintf(pf, sizeof pf, "fuel %s", e->fuel_on ? "on" : "off");
	if (isfinite(e->gas_pct)) {
		snprintf(gas, sizeof gas, "gas %s", e->gas_on ? "on" : "off");
		if (wide)
			snprintf(lel, sizeof lel, "  %5.1f %%LEL", e->gas_pct);
	}
	snprintf(buf, len, "%-4s %-15s %-9s %6.1f rpm %5.2f bar  %-11s %-7s%s",
	         e->name, e->role[0] != '\0' ? e->role : "?",
	         as_seq_state_name(e->state), e->rpm, e->starter_bar, pf, gas,
	         lel);
}

void
view_plant_compressor_text(const view_plant_compressor *c, char *buf,
                           size_t len)
{
	snprintf(buf, len, "%-4s %-7s %5.1f m3/h free air  cut-in %5.2f bar  "
	         "cut-out %5.2f bar", c->name, c->running ? "running" :
	         "stopped", c->rate_m3h, c->cut_in_bar, c->cut_out_bar);
}

int
view_plant_first(int ne, int room, int sel, int first)
{
	if (room < 1)
		room = 1;
	if (sel < first)
		first = sel;
	if (sel >= first + room)
		first = sel - room + 1;
	if (first > ne - room)
		first = ne - room;
	return first < 0 ? 0 : first;
}
