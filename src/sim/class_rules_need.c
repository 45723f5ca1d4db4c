/*
 * class_rules_need.c - what the rules ask of a plant, as arithmetic on
 * plain data: the starts per engine and in all, the free air that fills
 * the receivers, the receivers' spread of sizes, the compressors' charge
 * time; and the count of consecutive starts in a simulated sequence.
 *
 * How the starts add up (README, "The class rules"): one propulsion
 * engine asks its role's count (12 reversible, 6 non-reversible); two or
 * more ask 3 each, at least 12 and not more than 18 in all; generator
 * sets on the same receivers are the rules' "other users" whose air is
 * taken in besides, 3 starts each, added after the clip (the clip is the
 * multi-engine propulsion rule's).  The emergency generator has its own
 * air and its own count.
 */
#include "airstart/rules.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#include "sim/class_rules_impl.h"

#define P_ATM_STD 101325.0   /* Pa, when the plant gives none */
#define T_FREE_STD 293.15    /* K, 20 degC */

size_t rules_put(char *buf, size_t len, size_t at, const char *fmt, ...)
{
	va_list ap;
	int n;

	va_start(ap, fmt);
	n = vsnprintf(buf && at < len ? buf + at : NULL,
	              buf && at < len ? len - at : 0, fmt, ap);
	va_end(ap);
	return n > 0 ? (size_t)n : 0;
}

static int count_of(const as_rules *r, as_rule_id id)
{
	return (int)r->value[id];
}

/* The propulsion engines' starts in all. */
static int prop_total(const as_rules *r, int n_prop, int n_rev)
{
	if (n_prop == 0)
		return 0;
	if (n_prop == 1)
		return count_of(r, n_rev ? AS_RULE_REVERSIBLE : AS_RULE_CLUTCHED);
	int t = n_prop * count_of(r, AS_RULE_MULTI_PER_ENGINE);
	int lo = count_of(r, AS_RULE_MULTI_MIN);
	int hi = count_of(r, AS_RULE_MULTI_MAX);
	return t < lo ? lo : t > hi ? hi : t;
}

int as_rules_starts_needed(const as_rules *r, const as_plant_role *roles,
                           int n, int *per_engine, as_rules_need *need)
{
	as_rules_need nd = { 0 };
	int n_rev = 0;

	if (n < 0 || n > AS_RULES_ENGINES_MAX || (n > 0 && !roles))
		return -1;
	for (int i = 0; i < n; i++) {
		switch (roles[i]) {
		case AS_ROLE_GENSET: nd.n_genset++; break;
		case AS_ROLE_PROP_REVERSIBLE: n_rev++; nd.n_prop++; break;
		case AS_ROLE_PROP_CLUTCHED: nd.n_prop++; break;
		case AS_ROLE_EMERGENCY: nd.n_emergency++; break;
		default: return -1;
		}
	}
	nd.multi = nd.n_prop >= 2;
	nd.prop_total = prop_total(r, nd.n_prop, n_rev);
	nd.genset_total = nd.n_genset * count_of(r, AS_RULE_GENSET);
	nd.main_total = nd.prop_total + nd.genset_total;
	for (int i = 0; per_engine && i < n; i++) {
		if (roles[i] == AS_ROLE_GENSET)
			per_engine[i] = count_of(r, AS_RULE_GENSET);
		else if (roles[i] == AS_ROLE_EMERGENCY)
			per_engine[i] = count_of(r, AS_RULE_EMERGENCY);
		else  /* one engine: its total; more: its share, rounded up */
			per_engine[i] = (nd.prop_total + nd.n_prop - 1) / nd.n_prop;
	}
	if (need)
		*need = nd;
	return 0;
}

/* The mass that fills V from p_atm to p_atm + p_full at t_recv is
 * m = V p_full / (R t_recv) (the gauge pressure is the absolute rise);
 * as free air at p_atm and t_free it takes m R t_free / p_atm. */
double as_rules_free_air(double volume_m3, double p_full_gauge,
                         double p_atm_abs, double t_recv_k, double t_free_k)
{
	return volume_m3 * p_full_gauge / p_atm_abs * (t_free_k / t_recv_k);
}

double as_rules_size_spread(const double *v, int n)
{
	double lo, hi;

	if (n < 2)
		return 0.0;
	lo = hi = v[0];
	for (int i = 0; i < n; i++) {
		if (!(v[i] > 0.0))
			return -1.0;
		lo = v[i] < lo ? v[i] : lo;
		hi = v[i] > hi ? v[i] : hi;
	}
	return (hi - lo) / hi;
}

double as_rules_charge_time(const as_rules_plant *p)
{
	double p_atm = p->p_atm > 0 ? p->p_atm : P_ATM_STD;
	double t_free = p->t_free > 0 ? p->t_free : T_FREE_STD;
	double air = 0.0, rate = 0.0;

	for (int i = 0; i < p->n_receivers; i++) {
		const as_rules_receiver *rc = &p->receivers[i];
		if (rc->emergency)
			continue;
		air += as_rules_free_air(rc->volume, rc->p_full, p_atm,
		                         rc->temp > 0 ? rc->temp : t_free, t_free);
	}
	for (int i = 0; i < p->n_compressors; i++)
		if (!p->compressors[i].emergency && p->compressors[i].rate > 0)
			rate += p->compressors[i].rate;
	return rate > 0.0 ? air / rate : -1.0;
}

int as_rules_consecutive(const as_rules_start *seq, int n, double p0,
                         double p_least, int n_engines, int *per_engine)
{
	double before = p0;
	int k;

	for (int e = 0; per_engine && e < n_engines; e++)
		per_engine[e] = 0;
	for (k = 0; k < n; k++)
		if (seq[k].engine < 0 || seq[k].engine >= n_engines)
			return -1;
	for (k = 0; k < n; k++) {
		if (!seq[k].ok || before < p_least)
			break;
		if (per_engine)
			per_engine[seq[k].engine]++;
		before = seq[k].p_after;
	}
	return k;
}
