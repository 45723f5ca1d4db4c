/*
 * assess.c - the penalties of an exercise (airstart/assess.h), kept as a
 * plain value that a front end feeds with what the simulation shows.
 */
#include "airstart/assess.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *const av_names[AS_AV_COUNT] = {
	"speed", "bottle", "pipe", "starter", "gas", "running", "receivers"
};
static const char *const av_units[AS_AV_COUNT] = {
	"rpm", "bar", "bar", "bar", "%LEL", "engines", "bar"
};
static const double av_per_si[AS_AV_COUNT] = {
	AS_RPM, 1e-5, 1e-5, 1e-5, 100.0, 1.0, 1e-5
};

int
as_assess_var_plant(as_assess_var v)
{
	return v == AS_AV_RUNNING || v == AS_AV_RECEIVERS;
}

const char *
as_assess_var_name(as_assess_var v)
{
	return v >= 0 && v < AS_AV_COUNT ? av_names[v] : "?";
}

int
as_assess_var_parse(const char *name)
{
	for (int i = 0; i < AS_AV_COUNT; i++)
		if (strcmp(name, av_names[i]) == 0)
			return i;
	return -1;
}

const char *
as_assess_var_unit(as_assess_var v, double *per_si)
{
	if (v < 0 || v >= AS_AV_COUNT) {
		*per_si = 1.0;
		return "";
	}
	*per_si = av_per_si[v];
	return av_units[v];
}

int
as_assess_valid(const as_assess *a, char *err, size_t errlen)
{
	if (a->nlimits < 0 || a->nlimits > AS_ASSESS_LIMITS) {
		snprintf(err, errlen, "%d limits (at most %d)", a->nlimits,
		         AS_ASSESS_LIMITS);
		return -1;
	}
	for (int i = 0; i < a->nlimits; i++)
		if (a->limit[i].var < 0 || a->limit[i].var >= AS_AV_COUNT ||
		    (a->limit[i].at_end != 0 && a->limit[i].at_end != 1)) {
			snprintf(err, errlen, "limit %d watches variable %d", i + 1,
			         (int)a->limit[i].var);
			return -1;
		}
	for (int i = 0; i < AS_IL_COUNT; i++)
		if (a->refused[i] < 0) {
			snprintf(err, errlen, "a negative count of refused starts");
			return -1;
		}
	if (a->starts < 0 || a->late_alarms < 0 || a->no_purge < 0 ||
	    a->failed < 0 || !(a->failed_weight >= 0.0) ||
	    memchr(a->abort_reason, '\0', sizeof a->abort_reason) == NULL ||
	    memchr(a->late_who, '\0', sizeof a->late_who) == NULL) {
		snprintf(err, errlen, "a negative count or an unterminated "
		         "abort reason");
		return -1;
	}
	return 0;
}

void
as_assess_init(as_assess *a)
{
	memset(a, 0, sizeof *a);
	a->ack_within = 30.0;
	a->ack_weight = 5.0;
	a->interlock_weight = 10.0;
	a->purge_weight = 20.0;
	a->abort_lel = 0.40;
	a->time_limit = INFINITY;
	a->pass = 70.0;
}

int
as_assess_add_limit(as_assess *a, as_assess_var var, int upper,
                    double value, double weight, char *err, size_t errlen)
{
	as_assess_limit *l;

	if (var < 0 || var >= AS_AV_COUNT) {
		snprintf(err, errlen, "no such variable");
		return -1;
	}
	if (a->nlimits >= AS_ASSESS_LIMITS) {
		snprintf(err, errlen, "at most %d limits", AS_ASSESS_LIMITS);
		return -1;
	}
	if (!isfinite(value) || !(weight > 0) || !isfinite(weight)) {
		snprintf(err, errlen, "the limit must be a finite number and "
		         "the weight a positive number of points per second");
		return -1;
	}
	l = &a->limit[a->nlimits++];
	memset(l, 0, sizeof *l);
	l->var = var;
	l->upper = upper != 0;
	l->value = value;
	l->weight = weight;
	return 0;
}

int
as_assess_add_require(as_assess *a, as_assess_var var, int upper,
                      double value, double weight, char *err, size_t errlen)
{
	if (as_assess_add_limit(a, var, upper, value, weight, err, errlen) != 0)
		return -1;
	a->limit[a->nlimits - 1].at_end = 1;
	return 0;
}

void
as_assess_begin(as_assess *a)
{
	as_assess keep = *a;

	as_assess_init(a);
	a->nlimits = keep.nlimits;
	for (int i = 0; i < keep.nlimits; i++) {
		a->limit[i] = keep.limit[i];
		a->limit[i].t_out = 0.0;
	}
	a->ack_within = keep.ack_within;
	a->ack_weight = keep.ack_weight;
	a->interlock_weight = keep.interlock_weight;
	a->purge_weight = keep.purge_weight;
	a->failed_weight = keep.failed_weight;
	a->abort_lel = keep.abort_lel;
	a->time_limit = keep.time_limit;
	a->pass = keep.pass;
}

void
as_assess_new_sim(as_assess *a)
{
	a->have_prev = 0;
	a->gas_on = 0;
	a->alarm_done = 0;
	a->alarm_from = 0.0;
}

static void
av_values(const as_sample *smp, double *v)
{
	v[AS_AV_SPEED] = smp->speed;
	v[AS_AV_BOTTLE] = smp->p_tank;
	v[AS_AV_PIPE] = smp->p_pipe;
	v[AS_AV_STARTER] = smp->p_starter;
	v[AS_AV_GAS] = smp->gas_lel;
	/* a plant's figures are not an engine's sample's (as_assess_plant) */
	v[AS_AV_RUNNING] = 0.0;
	v[AS_AV_RECEIVERS] = 0.0;
}

/* The time of [0, dt] that a line from g0 to g1 spends above 0 (g > 0 is
 * outside the limit). */
static double
av_time_outside(double g0, double g1, double dt)
{
	if (g0 > 0.0 && g1 > 0.0)
		return dt;
	if (g0 <= 0.0 && g1 <= 0.0)
		return 0.0;
	return g0 > 0.0 ? dt * g0 / (g0 - g1) : dt * g1 / (g1 - g0);
}

void
as_assess_sample(as_assess *a, const as_sample *smp)
{
	double v[AS_AV_COUNT], dt, frac = 1.0;

	if (a->timed_out)
		return;
	av_values(smp, v);
	if (a->gas_on && !a->aborted && smp->gas_lel >= a->abort_lel) {
		a->aborted = 1;
		a->t_aborted = smp->t;
		a->abort_start = a->starts;
		snprintf(a->abort_reason, sizeof a->abort_reason,
		         "gas admitted with %.1f %%LEL in the exhaust manifold "
		         "(abort at %.0f %%LEL), start %d at %.3f s",
		         smp->gas_lel * 100.0, a->abort_lel * 100.0, a->starts,
		         smp->t);
	}
	dt = smp->t - a->prev_t;
	if (a->have_prev && dt > 0.0) {
		/* the last interval is cut at the time limit, the values on
		 * the line between the samples */
		if (a->elapsed + dt >= a->time_limit) {
			frac = (a->time_limit - a->elapsed) / dt;
			a->timed_out = 1;
		}
		for (int i = 0; i < a->nlimits; i++) {
			as_assess_limit *l = &a->limit[i];
			double x0 = a->prev_v[l->var], x1 = v[l->var];

			if (l->at_end || as_assess_var_plant(l->var))
				continue;
			double xe = x0 + frac * (x1 - x0);
			double g0 = l->upper ? x0 - l->value : l->value - x0;
			double g1 = l->upper ? xe - l->value : l->value - xe;

			l->t_out += av_time_outside(g0, g1, frac * dt);
		}
		a->elapsed = a->timed_out ? a->time_limit : a->elapsed + dt;
	}
	if (!a->have_prev || dt >= 0.0) {
		a->have_prev = 1;
		a->prev_t = smp->t;
		memcpy(a->prev_v, v, sizeof v);
	}
}

/* The value of var the assessment saw last; NAN: none seen. */
static double
av_last(const as_assess *a, as_assess_var var)
{
	if (as_assess_var_plant(var))
		return a->have_plant ? a->plant_v[var - AS_AV_RUNNING] : NAN;
	return a->have_prev ? a->prev_v[var] : NAN;
}

void
as_assess_plant(as_assess *a, double t, int running, double least_receiver)
{
	double dt = t - a->plant_t;

	if (a->timed_out)
		return;
	if (a->have_plant && dt > 0.0) {
		if (a->elapsed + dt >= a->time_limit) {
			dt = a->time_limit - a->elapsed;
			a->timed_out = 1;
		}
		/* the figures held since the last observation */
		for (int i = 0; i < a->nlimits; i++) {
			as_assess_limit *l = &a->limit[i];
			double x = av_last(a, l->var);

			if (!l->at_end && as_assess_var_plant(l->var) &&
			    (l->upper ? x > l->value : x < l->value))
				l->t_out += dt;
		}
		a->elapsed = a->timed_out ? a->time_limit : a->elapsed + dt;
	}
	if (!isnan(least_receiver) || !a->have_plant)
		a->plant_v[1] = least_receiver;
	a->plant_v[0] = running;
	a->plant_t = t;
	a->have_plant = 1;
}

void
as_assess_event(as_assess *a, const as_event *ev)
{
	switch (ev->kind) {
	case AS_EV_START:
		a->starts++;
		break;
	case AS_EV_GAS_ADMITTED:
	case AS_EV_CHANGEOVER:   /* a dual-fuel engine's gas, after success */
		a->gas_on = 1;
		break;
	case AS_EV_FAILURE:
		a->failed++;
		a->gas_on = 0;
		break;
	case AS_EV_SUCCESS:
	case AS_EV_STOP:
		a->gas_on = 0;
		break;
	default:
		break;
	}
}

void
as_assess_alarm(as_assess *a, const as_alarm_info *al, double now)
{
	unsigned long long bit;
	double waited, raised;

	if (al->id < 1 || al->id > 64)
		return;
	bit = 1ull << (al->id - 1);
	if (a->alarm_done & bit)
		return;
	raised = al->t_raised > a->alarm_from ? al->t_raised : a->alarm_from;
	waited = isnan(al->t_acked) ? now - raised : al->t_acked - raised;
	if (waited > a->ack_within) {
		a->late_alarms++;
		a->alarm_done |= bit;
	} else if (!isnan(al->t_acked)) {
		a->alarm_done |= bit;   /* acknowledged in time */
	}
}

void
as_assess_engine_event(as_assess *a, int i, const as_event *ev)
{
	int keep = a->gas_on;

	if (i < 0 || i >= AS_ASSESS_ENGINES)
		return;
	a->gas_on = a->eng_gas_on[i];
	as_assess_event(a, ev);
	a->eng_gas_on[i] = a->gas_on;
	a->gas_on = keep;
}

void
as_assess_engine_alarm(as_assess *a, int i, const char *name,
                       const as_alarm_info *al, double now)
{
	unsigned long long keep = a->alarm_done;
	int late = a->late_alarms;
	size_t n = strlen(a->late_who);

	if (i < 0 || i >= AS_ASSESS_ENGINES)
		return;
	a->alarm_done = a->eng_alarm_done[i];
	as_assess_alarm(a, al, now);
	a->eng_alarm_done[i] = a->alarm_done;
	a->alarm_done = keep;
	if (a->late_alarms > late && n < sizeof a->late_who)
		snprintf(a->late_who + n, sizeof a->late_who - n, "%s%s %s",
		         n ? ", " : "", name, as_alarm_kind_name(al->kind));
}

void
as_assess_engine_gas(as_assess *a, int i, const char *name, double lel,
                     double t)
{
	if (i < 0 || i >= AS_ASSESS_ENGINES || !a->eng_gas_on[i] ||
	    a->aborted || !(lel >= a->abort_lel))
		return;
	a->aborted = 1;
	a->t_aborted = t;
	a->abort_start = a->starts;
	snprintf(a->abort_reason, sizeof a->abort_reason, "%s: gas admitted "
	         "with %.1f %%LEL in the exhaust manifold (abort at %.0f "
	         "%%LEL), start %d at %.3f s", name,
	         lel * 100.0, a->abort_lel * 100.0, a->starts, t);
}

void
as_assess_engine_new(as_assess *a, int i)
{
	if (i < 0 || i >= AS_ASSESS_ENGINES)
		return;
	a->eng_alarm_done[i] = 0;
	a->eng_gas_on[i] = 0;
}

int
as_assess_start(as_assess *a, const as_interlock *il, int n,
                int repurge_pending)
{
	for (int i = 0; i < n; i++)
		if (il[i].active && il[i].id >= 0 && il[i].id < AS_IL_COUNT) {
			a->refused[il[i].id]++;
			return 1;
		}
	if (repurge_pending)
		a->no_purge++;
	return 0;
}

/* Refusals other than by the re-purge interlock. */
static int
as_refusals(const as_assess *a)
{
	int n = 0;

	for (int i = 0; i < AS_IL_COUNT; i++)
		if (i != AS_IL_REPURGE)
			n += a->refused[i];
	return n;
}

static int
as_purges_missed(const as_assess *a)
{
	return a->refused[AS_IL_REPURGE] + a->no_purge;
}

double
as_assess_penalty(const as_assess *a)
{
	as_assess_item it;
	double p = 0.0;

	/* the sum of the criteria as the breakdown shows them, so that the
	 * record and the total cannot disagree */
	for (int i = 0; as_assess_item_at(a, i, &it) == 0; i++)
		p += it.points;
	return p;
}

double
as_assess_score(const as_assess *a)
{
	double s = 100.0 - as_assess_penalty(a);

	if (a->aborted)
		return 0.0;
	return s > 0.0 ? s : 0.0;
}

int
as_assess_passed(const as_assess *a)
{
	return !a->aborted && as_assess_score(a) >= a->pass;
}

/* "low-air 1, repurge 2" or "none". */
static void
as_refusal_list(const as_assess *a, char *buf, size_t len)
{
	size_t used = 0;

	buf[0] = '\0';
	for (int i = 0; i < AS_IL_COUNT && used < len; i++)
		if (i != AS_IL_REPURGE && a->refused[i] > 0)
			used += (size_t)snprintf(buf + used, len - used, "%s%s %d",
			                         used ? ", " : "",
			                         as_interlock_name((as_interlock_id)i),
			                         a->refused[i]);
	if (buf[0] == '\0')
		snprintf(buf, len, "none");
}

int
as_assess_item_count(const as_assess *a)
{
	int n = a->nlimits;

	return (n >= 0 && n <= AS_ASSESS_LIMITS ? n : 0) + 3 +
	       (a->failed_weight > 0.0);
}

int
as_assess_item_at(const as_assess *a, int i, as_assess_item *it)
{
	int nl = a->nlimits >= 0 && a->nlimits <= AS_ASSESS_LIMITS ?
	         a->nlimits : 0;

	memset(it, 0, sizeof *it);
	if (i < 0 || i >= as_assess_item_count(a))
		return -1;
	if (i < nl && a->limit[i].at_end) {
		const as_assess_limit *l = &a->limit[i];
		double k, x = av_last(a, l->var);
		const char *u = as_assess_var_unit(l->var, &k);

		snprintf(it->what, sizeof it->what, "%s %s %g %s at the end",
		         as_assess_var_name(l->var), l->upper ? "<=" : ">=",
		         l->value * k, u);
		it->amount = !isnan(x) && (l->upper ? x > l->value : x < l->value);
		it->weight = l->weight;
		if (isnan(x))
			snprintf(it->note, sizeof it->note, "not seen yet");
		else
			snprintf(it->note, sizeof it->note, "last seen %g %s", x * k,
			         u);
	} else if (i < nl) {
		const as_assess_limit *l = &a->limit[i];
		double k;
		const char *u = as_assess_var_unit(l->var, &k);

		snprintf(it->what, sizeof it->what, "%s %s %g %s",
		         as_assess_var_name(l->var), l->upper ? "<=" : ">=",
		         l->value * k, u);
		it->timed = 1;
		it->amount = l->t_out;
		it->weight = l->weight;
	} else if (i == nl) {
		snprintf(it->what, sizeof it->what, "alarms not acknowledged "
		         "within %g s", a->ack_within);
		it->amount = a->late_alarms;
		it->weight = a->ack_weight;
		snprintf(it->note, sizeof it->note, "%s", a->late_who);
	} else if (i == nl + 1) {
		snprintf(it->what, sizeof it->what, "starts refused by an "
		         "interlock");
		it->amount = as_refusals(a);
		it->weight = a->interlock_weight;
		as_refusal_list(a, it->note, sizeof it->note);
	} else if (i == nl + 3) {
		snprintf(it->what, sizeof it->what, "starts that failed");
		it->amount = a->failed;
		it->weight = a->failed_weight;
	} else {
		snprintf(it->what, sizeof it->what, "starts without the "
		         "required purge");
		it->amount = as_purges_missed(a);
		it->weight = a->purge_weight;
		snprintf(it->note, sizeof it->note, "%d refused, %d made",
		         a->refused[AS_IL_REPURGE], a->no_purge);
	}
	it->points = it->amount * it->weight;
	return 0;
}

int
as_assess_line(const as_assess *a, int i, char *buf, size_t len)
{
	as_assess_item it;

	if (as_assess_item_at(a, i, &it) == 0) {
		if (it.timed)
			snprintf(buf, len, "%s: %.3f s outside x %g points/s = %.1f "
			         "points", it.what, it.amount, it.weight, it.points);
		else
			snprintf(buf, len, "%s: %d x %g points = %.1f points%s%s%s",
			         it.what, (int)it.amount, it.weight, it.points,
			         it.note[0] ? " (" : "", it.note,
			         it.note[0] ? ")" : "");
		return 0;
	}
	if (i != as_assess_item_count(a))
		return -1;
	if (a->aborted)
		snprintf(buf, len, "abort: %s: the exercise is failed",
		         a->abort_reason);
	else if (isfinite(a->abort_lel))
		snprintf(buf, len, "abort: none (gas admitted at %.0f %%LEL "
		         "or more fails)", a->abort_lel * 100.0);
	else
		snprintf(buf, len, "abort: none (no abort condition)");
	return 0;
}
