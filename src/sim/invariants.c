/*
 * invariants.c - what must hold after every step of every run, so that a
 * simulation gone wrong stops with the broken quantity named instead of
 * printing numbers that look like results.
 *
 * After each accepted step (as_sim_run's loop) the state is checked for:
 *  - every component finite (no NaN, no infinity);
 *  - air mass and temperature of each receiver positive, and the bottle's
 *    absolute pressure positive; the charge of every closed cylinder
 *    (P V^kappa) positive;
 *  - the air books: what the receivers lost equals what the starter drew
 *    (Y_AIR) plus what leaked, less what the compressor put in;
 *  - every CHAIN_EVERY-th step, the pressure chain bottle >= pipe >=
 *    starter (absolute pressures; the starter's is gauge in air.c, so
 *    one atmosphere is added), which costs one solve of the air loop.
 * A broken one gives -1 and a message with the quantity, its value and
 * the simulated time; as_sim_run returns AS_ERR_NUMERIC with it.  Nothing
 * here formats a string unless something is broken: the check runs every
 * step and costs a few comparisons.
 *
 * The books.  The receivers' masses (Y_MASS, and y[yb] for a receiver
 * apart) and the air drawn (Y_AIR) are integrated together; the starter's
 * flow leaves one and enters the other, so their sum changes only by the
 * compressor's inflow less the leak, rate g = f[Y_MASS] + f[Y_AIR] +
 * f[yb].  Two checks keep them:
 *  - the rates: at every check g equals what the air plant says the
 *    compressor delivers less what the faults say leaks (faults_leak,
 *    airplant_share), to rounding (RATE_REL of the flows), so the starter's
 *    flow out of the bottle is the flow counted as drawn;
 *  - the masses: nothing outside the integrator moves air.  A
 *    Runge-Kutta step keeps a linear invariant to rounding, so the sum
 *    changes over a step by the step's own quadrature of g.  While g is
 *    the same at both ends of the steps (the starter alone: g = 0; the
 *    compressor without a leak) that quadrature is h g exactly, and the
 *    account over those steps may be off by no more than the
 *    integrator's allowance for a mass, atol + rtol m.  A step over which
 *    g changes (a leak fading with the pressure, the compressor
 *    switching) opens the account again: no quadrature from outside the
 *    step is exact there (the property test found a kg/s leak fading at
 *    atmosphere in a bottle of a litre swinging within a step beyond both
 *    its ends, a trapezoid 50 % high, a bottle that lost while both ends
 *    said it gained), and the rates above are checked exactly anyway.
 *    Steady ends with a flow that moved between them are the model's
 *    fault, not the check's: a leak whose fade was too stiff for the
 *    steps chattered across atmosphere so (faults.c, faults_leak, now
 *    keeps the fade's time constant at least the longest step).
 *    Air moved outside the integrator (a receiver emptied or filled by a
 *    bug, a poke) breaks the account at the next step.  The end rate is
 *    the one the step left, saved by sim_books_refresh before an event
 *    recomputes the derivative.
 * The account starts again at the first step of every run, since a command
 * between runs (a refill, a start button, a receiver chosen) may change the
 * masses at will.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>

#define BAR 1e5
#define CHAIN_EVERY 16      /* steps between two checks of the chain */
#define CHAIN_REL 1e-9      /* air_solve converges to 1e-10 of P1 */
#define RATE_REL 1e-12     /* the rates' balance, of the flows in it */

/* The net rate into the books (kg/s): compressor in, leaks out. */
static double
books_rate(const as_sim *s, const double *f)
{
	return f[Y_MASS] + f[Y_AIR] + (s->yb != 0 ? f[s->yb] : 0.0);
}

/* Air in the receivers, kg. */
static double
books_receivers(const as_sim *s)
{
	return s->y[Y_MASS] + (s->yb != 0 ? s->y[s->yb] : 0.0);
}

static void
books_open(as_sim *s, double gross)
{
	sim_books *b = &s->books;

	b->t0 = s->t;
	b->recv0 = books_receivers(s);
	b->air0 = s->y[Y_AIR];
	b->flows = 0.0;
	b->slack = 0.0;
	b->gross = gross;
	b->t = s->t;
	b->rate = books_rate(s, s->f);
	b->end_saved = 0;
}

/* What a component of y is, for a message. */
static void
state_name(const as_sim *s, int i, char *buf, size_t len)
{
	static const char *const fixed[Y_E0] = {
		"crank angle (rad)", "shaft speed (rad/s)", "bottle air mass (kg)",
		"bottle temperature (K)", "air used (kg)"
	};

	if (i < Y_E0)
		snprintf(buf, len, "%s", fixed[i]);
	else if (i < Y_E0 + s->model->em.n)
		snprintf(buf, len, "cylinder %d charge P V^kappa", i - Y_E0 + 1);
	else if (i == s->yb)
		snprintf(buf, len, "receiver %d air mass (kg)", 3 - s->recv_use);
	else
		snprintf(buf, len, "receiver %d temperature (K)", 3 - s->recv_use);
}

static int
broken(const as_sim *s, char *err, size_t errlen, const char *what)
{
	snprintf(err, errlen, "invariant broken at t = %.6f s: %s", s->t, what);
	return -1;
}

static int
check_state(const as_sim *s, double *p1, char *err, size_t errlen)
{
	char name[64], what[200];
	int bad = -1;
	double probe = 0.0;

	/* 0 y is NaN exactly when y is NaN or infinite: one sum to test, the
	 * component looked for only when it fails */
	for (int i = 0; i < s->ny; i++)
		probe += 0.0 * s->y[i];
	for (int i = 0; !(probe == 0.0) && i < s->ny; i++)
		if (!isfinite(s->y[i])) {
			state_name(s, i, name, sizeof name);
			snprintf(what, sizeof what, "%s is %g, not a number the "
			         "model can hold", name, s->y[i]);
			return broken(s, err, errlen, what);
		}
	if (!(s->y[Y_MASS] > 0.0))
		bad = Y_MASS;
	else if (!(s->y[Y_TEMP] > 0.0))
		bad = Y_TEMP;
	else if (s->yb != 0 && !(s->y[s->yb] > 0.0))
		bad = s->yb;
	else if (s->yb != 0 && !(s->y[s->yb + 1] > 0.0))
		bad = s->yb + 1;
	if (bad >= 0) {
		state_name(s, bad, name, sizeof name);
		snprintf(what, sizeof what, "%s is %g; it must be positive", name,
		         s->y[bad]);
		return broken(s, err, errlen, what);
	}
	for (int i = 0; i < s->model->em.n; i++)
		if (s->cyl[i].closed && !(s->y[Y_E0 + i] > 0.0)) {
			snprintf(what, sizeof what, "cylinder %d is closed with a "
			         "charge P V^kappa of %g; its pressure must be "
			         "positive", i + 1, s->y[Y_E0 + i]);
			return broken(s, err, errlen, what);
		}
	*p1 = tank_pressure(&s->p, s->y[Y_MASS], s->y[Y_TEMP]);
	if (!(*p1 > 0.0)) {
		snprintf(what, sizeof what, "bottle pressure %g Pa absolute; it "
		         "must be positive", *p1);
		return broken(s, err, errlen, what);
	}
	return 0;
}

/* The rates now: the air plant's and the faults' flows against the
 * derivative the integrator holds for this state. */
static int
check_rates(const as_sim *s, double p1, double *gross, char *err,
            size_t errlen)
{
	double leak, leak_b, q_use, q_apart, q, g = books_rate(s, s->f), scale;
	char what[240];

	(void)p1;
	sim_leaks(s, s->y, &leak, &leak_b);
	leak += leak_b;

	if (s->yb != 0) {
		airplant_share(s, &q_use, &q_apart);
		q = (s->comp_running ? q_use : 0.0) + q_apart;
	} else {
		q = airplant_inflow(s);
	}
	q += s->ext_rate;   /* a plant's others, through the manifold */
	scale = fabs(s->f[Y_AIR]) + leak + fabs(q);
	*gross = leak + fabs(q);
	if (fabs(g - (q - leak)) <= RATE_REL * scale + 1e-300)
		return 0;
	snprintf(what, sizeof what, "the air rates do not balance: the "
	         "receivers change by %.9g kg/s, the starter draws %.9g kg/s, "
	         "the leaks take %.9g kg/s and the compressor (and a plant's "
	         "others) give %.9g kg/s",
	         s->f[Y_MASS] + (s->yb != 0 ? s->f[s->yb] : 0.0), s->f[Y_AIR],
	         leak, q);
	return broken(s, err, errlen, what);
}

static int
check_books(as_sim *s, double gross, char *err, size_t errlen)
{
	sim_books *b = &s->books;
	double end = b->end_saved ? b->rate_end : books_rate(s, s->f);
	double h = s->t - b->t, lost, drawn, off, allow, m;
	char what[240];

	if (end != b->rate) {
		/* the flows changed over the step: no quadrature of them is
		 * exact, so the account opens again here */
		books_open(s, gross);
		return 0;
	}
	m = fmax(b->recv0, books_receivers(s));
	b->flows += h * end;
	b->gross = gross;
	b->t = s->t;
	b->rate = books_rate(s, s->f);
	b->end_saved = 0;
	lost = b->recv0 - books_receivers(s);
	drawn = s->y[Y_AIR] - b->air0;
	off = lost - drawn + b->flows;
	allow = s->atol[Y_MASS] + s->p.rtol * m + b->slack;
	if (fabs(off) <= allow)
		return 0;
	snprintf(what, sizeof what, "the air books do not balance: since t = "
	         "%.6f s the receivers lost %.9g kg, the starter drew %.9g kg, "
	         "leaks less the compressor %.9g kg: %.3g kg unaccounted "
	         "(allowed %.3g kg)", b->t0, lost, drawn, 0.0 - b->flows, off,
	         allow);
	return broken(s, err, errlen, what);
}

static int
check_chain(const as_sim *s, double p1, char *err, size_t errlen)
{
	double tol = CHAIN_REL * p1, p3;
	char what[240];
	air_in in;
	air_out o;

	if (s->steps % CHAIN_EVERY != 0)
		return 0;
	/* the loop solved as sim_observe does, without the pistons */
	in.p_tank = p1;
	in.t_tank = s->y[Y_TEMP];
	in.valve = actuator_value(&s->valve, s->t);
	in.setpoint_g = ctl_setpoint(s, s->t);
	in.omega = s->y[Y_OMEGA];
	in.engaged = s->seq.engaged;
	air_solve(&s->p, &s->model->cat, &s->model->air_k, &in, &o);
	p3 = o.p_starter_g + s->p.p_atm_abs;
	if (!(o.p_pipe > 0.0) || !(o.p_starter_g >= 0.0)) {
		snprintf(what, sizeof what, "pipe pressure %g Pa absolute, "
		         "starter %g Pa gauge; the pipe's must be positive, the "
		         "starter's at least atmospheric", o.p_pipe, o.p_starter_g);
		return broken(s, err, errlen, what);
	}
	/* a starter at atmosphere (0 gauge) is the floor whatever the pipe
	 * holds: a bottle drawn below it by a leak feeds nothing */
	if (o.p_pipe > p1 + tol || (o.p_starter_g > 0.0 && p3 > o.p_pipe + tol)) {
		snprintf(what, sizeof what, "pressures out of order: bottle "
		         "%.9g bar, pipe %.9g bar, starter %.9g bar absolute; "
		         "each must be at least the next (to %.0e of the "
		         "bottle's)", p1 / BAR, o.p_pipe / BAR, p3 / BAR,
		         CHAIN_REL);
		return broken(s, err, errlen, what);
	}
	return 0;
}

void
sim_books_refresh(as_sim *s)
{
	if (!s->books.end_saved) {
		s->books.rate_end = books_rate(s, s->f);
		s->books.end_saved = 1;
	}
}

int
sim_invariants(as_sim *s, long step_in_run, char *err, size_t errlen)
{
	double p1, gross;

	if (check_state(s, &p1, err, errlen) != 0 ||
	    check_rates(s, p1, &gross, err, errlen) != 0 ||
	    check_chain(s, p1, err, errlen) != 0)
		return -1;
	if (step_in_run <= 1) {
		books_open(s, gross);
		return 0;
	}
	return check_books(s, gross, err, errlen);
}
