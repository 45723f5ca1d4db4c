/*
 * param_check.c - checks between parameters (see param_check.h).
 *
 * The rotating parts' inertia positive (check_inertia), the viscous
 * friction's time constant (check_damping), the friction's
 * static term at least its Coulomb term (check_friction),
 * the compressor's switch differential (check_compressor), and the
 * valve queue (check_valve_queue): the pressure-control valve's set point
 * is a delayed actuator, and every controller sample puts a command on its way; the
 * actuator holds ACT_MAX_PENDING commands, so valve.delay must be fewer
 * control samples than that (a full queue would drop commands and the
 * valve would act on stale ones).  The check is made in every mode, since
 * compare, campaign and sweep run controlled modes from any scenario.
 */
#include "sim/param_check.h"

#include <math.h>
#include <stdio.h>

#include "model/actuator.h"
#include "model/cylinder.h"
#include "model/kinematics.h"
#include "sim/param_table.h"
#include "sim/units.h"

/* "0.255 s": si in pi's display unit to 4 significant digits, rounded
 * towards the allowed side (dir -1 down for an upper bound, +1 up for a
 * lower one), so any value beyond the shown one is allowed. */
static void shown(const as_param_info *pi, double si, int dir, char *buf,
                  size_t len)
{
	double x = si, scale;

	as_unit_from_si(pi->qty, pi->unit, si, &x);
	if (dir != 0 && x > 0.0) {
		scale = pow(10.0, 3.0 - floor(log10(x)));
		x = (dir < 0 ? floor(x * scale * (1 + 1e-12)) :
		     ceil(x * scale * (1 - 1e-12))) / scale;
	}
	unit_locale l;
	unit_locale_push(&l);
	snprintf(buf, len, "%.4g%s%s", x, pi->unit[0] && pi->unit[0] != '-' ?
	         " " : "", pi->unit[0] != '-' ? pi->unit : "");
	unit_locale_pop(&l);
}

static int check_valve_queue(const as_params *p,
                             const as_param_info *names[], char *err,
                             size_t errlen)
{
	const as_param_info *pd = as_param_find("valve.delay");
	const as_param_info *pt = as_param_find("control.sample_time");
	const double most = ACT_MAX_PENDING - 1;   /* samples, exclusive */
	char d[40], t[40], dmax[40], tmin[40];

	if (p->valve_delay / p->sample_time < most)
		return 0;
	shown(pd, p->valve_delay, 0, d, sizeof d);
	shown(pt, p->sample_time, 0, t, sizeof t);
	shown(pd, most * p->sample_time, -1, dmax, sizeof dmax);
	shown(pt, p->valve_delay / most, 1, tmin, sizeof tmin);
	snprintf(err, errlen, "valve.delay %s is %.0f samples of "
	         "control.sample_time %s; the control valve's command queue "
	         "allows fewer than %.0f: allowed valve.delay below %s at this "
	         "sample time, or control.sample_time above %s at this delay",
	         d, p->valve_delay / p->sample_time, t, most, dmax, tmin);
	names[0] = pd;
	names[1] = pt;
	names[2] = NULL;
	return -1;
}

/* The compressor's pressure switch needs a differential: with the cut-in
 * at or above the cut-out, auto would start and stop it at once. */
static int check_compressor(const as_params *p,
                            const as_param_info *names[], char *err,
                            size_t errlen)
{
	const as_param_info *pi = as_param_find("compressor.cut_in");
	const as_param_info *po = as_param_find("compressor.cut_out");
	char in[40], out[40];

	if (p->comp_cut_in < p->comp_cut_out)
		return 0;
	shown(pi, p->comp_cut_in, 0, in, sizeof in);
	shown(po, p->comp_cut_out, 0, out, sizeof out);
	snprintf(err, errlen, "compressor.cut_in %s is not below "
	         "compressor.cut_out %s: allowed a cut-in below the cut-out "
	         "(the switch's differential)", in, out);
	names[0] = pi;
	names[1] = po;
	names[2] = NULL;
	return -1;
}

/* A diesel's manifold holds no gas for the detector to read (no gas
 * reaches it: crank.c), so an initial unburned gas is a gas engine's or a
 * dual-fuel one's. */
static int check_diesel_gas(const as_params *p,
                            const as_param_info *names[], char *err,
                            size_t errlen)
{
	const as_param_info *pf = as_param_find("engine.fuel");
	const as_param_info *pg = as_param_find("exhaust.gas");

	if (p->engine_fuel != AS_ENGINE_DIESEL || !(p->exhaust_gas > 0.0))
		return 0;
	snprintf(err, errlen, "exhaust.gas %.3g %%LEL with engine.fuel diesel: "
	         "a diesel engine has no gas in its exhaust manifold; set "
	         "exhaust.gas 0 (or engine.fuel gas or dual-fuel)",
	         p->exhaust_gas * 100.0);
	names[0] = pf;
	names[1] = pg;
	names[2] = NULL;
	return -1;
}

/* Eq. 3.42's Stribeck curve falls from the break-away torque at rest to
 * the Coulomb level in motion: the static term is the larger.  The other
 * way round the friction would rise with speed from the break-away, and
 * with a small inertia or a narrow Stribeck speed the shaft would creep
 * on a branch so stiff that the integrator needs millions of steps a
 * second (the property test found 1e6 N m of Coulomb friction over
 * 120 N m of break-away, on 2.4 kg m^2: two million steps in 4 s). */
static int check_friction(const as_params *p,
                          const as_param_info *names[], char *err,
                          size_t errlen)
{
	const as_param_info *ps = as_param_find("friction.static");
	const as_param_info *pc = as_param_find("friction.coulomb");
	double ts = p->f_static * p->f_static_scale;
	double tc = p->f_coulomb * p->f_coulomb_scale;
	char st[40], co[40];

	if (ts >= tc)
		return 0;
	shown(ps, ts, 0, st, sizeof st);
	shown(pc, tc, 0, co, sizeof co);
	snprintf(err, errlen, "friction.static %s (times its scale) is below "
	         "friction.coulomb %s: allowed a break-away torque at least the "
	         "Coulomb friction (Eq. 3.42 falls from one to the other; set "
	         "friction.coulomb first to lower both)", st, co);
	names[0] = ps;
	names[1] = pc;
	names[2] = NULL;
	return -1;
}

/* engine.inertia is the whole shaft's mean inertia, the pistons' and
 * rods' reciprocating share (m_p f2^2 per cylinder, Eq. 3.41) included;
 * with few cylinders that share swings with the crank angle (four: from
 * 0 to twice its mean), and a light shaft's inertia would pass through
 * zero within a revolution and its acceleration through infinity (the
 * property test: 1.16 kg m^2 on four 70 kg pistons, the step size
 * collapsed at 0.3 s).  The least inertia over a cycle, sampled every
 * quarter degree, must be at least INERTIA_LEAST of the mean, so the
 * acceleration stays within a hundredfold of its mean; worked out only
 * when the bound f2 <= r (1 + lambda / sqrt(1 - lambda^2)) with the whole
 * share taken off does not settle it (nine or more cylinders in line
 * hardly swing: there any engine.inertia passes). */
#define INERTIA_LEAST 0.01

static double
least_inertia(const as_params *p)
{
	engine_model em;
	double least = INFINITY;

	engine_model_init(&em, p);
	for (int k = 0; k < 2880; k++) {
		double phi = k * (4.0 * M_PI / 2880.0), rec = 0.0;

		for (int i = 0; i < em.n; i++) {
			crank_point pt;

			crank_eval_angle(&em.g, phi + em.offset[i], &pt);
			rec += pt.f2 * pt.f2;
		}
		least = fmin(least, em.i_base + em.mp * rec);
	}
	return least;
}

static int check_inertia(const as_params *p,
                         const as_param_info *names[], char *err,
                         size_t errlen)
{
	const as_param_info *pi = as_param_find("engine.inertia");
	const as_param_info *pm = as_param_find("engine.piston_mass");
	double lam = p->rod_ratio, r = p->stroke / 2.0;
	double lever = r * (1.0 + lam / sqrt(1.0 - lam * lam));
	double share = p->cylinders * p->piston_mass * lever * lever, least;
	char in[40], le[40];

	if (p->inertia - share >= INERTIA_LEAST * p->inertia)
		return 0;
	least = least_inertia(p);
	if (least >= INERTIA_LEAST * p->inertia)
		return 0;
	shown(pi, p->inertia, 0, in, sizeof in);
	shown(pi, least, 0, le, sizeof le);
	snprintf(err, errlen, "engine.inertia %s falls to %s within a cycle "
	         "(the %d pistons' reciprocating share swings with the crank "
	         "angle): allowed an inertia whose least is at least %g %% of "
	         "it; raise engine.inertia or lower engine.piston_mass", in, le,
	         p->cylinders, INERTIA_LEAST * 100.0);
	names[0] = pi;
	names[1] = pm;
	names[2] = NULL;
	return -1;
}

/* The viscous friction damps the shaft with the time constant I / c_v:
 * the integrator is explicit, so it must take steps shorter than that,
 * and below some tens of microseconds a start needs millions of them (the
 * property test: 3.8e6 N m s/rad on 4.5 kg m^2, a microsecond, two
 * million steps in 11 s of a start; at 50 us a 30 s start takes some
 * 200000).  No engine is that damped: the C26:33L9's is 3.4 s, and the
 * top of friction.viscous's range on its inertia 0.39 ms. */
#define MIN_DAMPING_S 50e-6

static int check_damping(const as_params *p,
                         const as_param_info *names[], char *err,
                         size_t errlen)
{
	const as_param_info *pv = as_param_find("friction.viscous");
	const as_param_info *pi = as_param_find("engine.inertia");
	double c = p->f_viscous * p->f_viscous_scale * p->f_scale;
	char cv[40], in[40];

	if (!(c * MIN_DAMPING_S > p->inertia))
		return 0;
	shown(pv, c, 0, cv, sizeof cv);
	shown(pi, p->inertia, 0, in, sizeof in);
	snprintf(err, errlen, "friction.viscous %s (times its scales) damps "
	         "engine.inertia %s within %.3g us: allowed a time constant "
	         "inertia / viscous friction of at least %g us", cv, in,
	         p->inertia / c * 1e6, MIN_DAMPING_S * 1e6);
	names[0] = pv;
	names[1] = pi;
	names[2] = NULL;
	return -1;
}

int params_check(const as_params *p,
                 const as_param_info *names[PARAM_CHECK_NAMES + 1],
                 char *err, size_t errlen)
{
	names[0] = NULL;
	if (check_valve_queue(p, names, err, errlen) < 0)
		return -1;
	if (check_compressor(p, names, err, errlen) < 0)
		return -1;
	if (check_friction(p, names, err, errlen) < 0)
		return -1;
	if (check_inertia(p, names, err, errlen) < 0)
		return -1;
	if (check_damping(p, names, err, errlen) < 0)
		return -1;
	if (check_diesel_gas(p, names, err, errlen) < 0)
		return -1;
	return 0;
}
