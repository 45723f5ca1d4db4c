/*
 * test_property.c - a randomized property test: scenarios drawn across the
 * accepted ranges of the parameter table (cylinders, inertia, friction,
 * receivers, pipe, valve timing, control mode, fuel logic, compressor,
 * faults with triggers), each started and run.  Every one must end in a
 * success or a stated failure (a refusal with its message, or a start's
 * outcome with its reason) within a bounded simulated time and step
 * count, with no invariant broken (invariants.c: AS_ERR_NUMERIC) and no
 * NaN or infinity among the metrics a start always has.
 *
 *   test_property [COUNT [SEED]]     default 1000 scenarios, seed 11
 *
 * `make test' runs the default, `make check-long' 100000.  Scenario i is
 * drawn from stream i of the seed (the library's one generator, rng.c),
 * so a failure prints the seed and index that repeat it alone:
 *   test_property 1 SEED --from I
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/sim.h"
#include "airstart/metrics.h"
#include "sim/rng.h"

#define CHUNK_S 1.0           /* s: the run goes in pieces this long */
#define MAX_STEPS 2000000L    /* per scenario: far above any start */
#define MAX_FAULTS 3

typedef struct draw {
	rng_state r;
	int wide;                /* the regime (draw_params) */
	as_scenario *sc;
	char log[1600];          /* what was drawn, for a failure's message */
	size_t len;
} draw;

typedef struct tally {
	long success, failure, refused_set, refused_new, refused_start, faults;
} tally;

static long opt_count = 1000, opt_from = 0;
static unsigned long long opt_seed = 11;
static int opt_verbose;   /* PROPERTY_VERBOSE set: say why each refusal */

/* A broken property: the failure, then what was drawn; -1.  The run goes
 * on to the other scenarios and fails at the end with the count. */
static int
scenario_fail(const draw *d, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

static int
scenario_fail(const draw *d, const char *fmt, ...)
{
	char msg[512];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	/* the message first and alone: cmocka's printing cuts a long text */
	print_message("BROKEN: %s\n", msg);
	for (const char *l = d->log; *l != '\0';) {
		const char *e = strchr(l, '\n');
		int n = e != NULL ? (int)(e - l) : (int)strlen(l);

		print_message("  %.*s\n", n, l);
		l += n + (e != NULL);
	}
	return -1;
}

static double
uni(draw *d, double lo, double hi)
{
	return lo + (hi - lo) * rng_uniform(&d->r);
}

/* Log-uniform over [lo, hi], lo > 0: wide ranges drawn evenly by decade. */
static double
logu(draw *d, double lo, double hi)
{
	return exp(uni(d, log(lo), log(hi)));
}

static double
sim_time(const as_sim *s)
{
	as_sample smp;

	as_sim_sample(s, &smp);
	return smp.t;
}

static int
pick(draw *d, int n)
{
	return (int)(rng_uniform(&d->r) * n);
}

static void note(draw *d, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
static int put(draw *d, const char *name, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static void
note(draw *d, const char *fmt, ...)
{
	va_list ap;

	if (d->len >= sizeof d->log)
		return;
	va_start(ap, fmt);
	d->len += (size_t)vsnprintf(d->log + d->len, sizeof d->log - d->len, fmt,
	                            ap);
	va_end(ap);
	if (d->len > sizeof d->log)
		d->len = sizeof d->log;
}

/* Set name to text; a refusal is a stated failure of the scenario (its
 * message non-empty), counted, and ends the draw. */
static int
put(draw *d, const char *name, const char *fmt, ...)
{
	char text[64], err[256] = "";
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(text, sizeof text, fmt, ap);
	va_end(ap);
	note(d, "set %s %s\n", name, text);
	if (as_scenario_set(d->sc, name, text, err, sizeof err) == 0)
		return 0;
	if (err[0] == '\0')
		fail_msg("set %s %s refused without a message", name, text);
	if (opt_verbose)
		print_message("refused: set %s %s: %s\n", name, text, err);
	return -1;
}

/* A value that is zero a tenth of the time, else log-uniform. */
static double
zlog(draw *d, double lo, double hi)
{
	return rng_uniform(&d->r) < 0.1 ? 0.0 : logu(d, lo, hi);
}

/* The parameters, in one of two regimes, half the scenarios each: wide,
 * across the whole accepted range of each (log-uniform where it spans
 * decades), where most starts fail and the odd corners live; or near, in
 * the bands a real engine room has, where most succeed and the sequence,
 * the controllers and the faults get exercised to the end.  W(wide, near)
 * draws from the regime's range only. */
#define W(w_, n_) (d->wide ? (w_) : (n_))

static int
draw_params(draw *d, int *cyl)
{
	static const char *const modes[] = { "onoff", "fixed", "dual", "pid",
	                                     "pid-aw", "smc" };
	static const char *const filters[] = { "none", "notch", "kalman" };
	static const char *const comp[] = { "off", "on", "auto" };
	static const int near_cyl[] = { 6, 8, 9, 10, 12, 16, 18, 20 };
	double p1, cut_out, fa, fb;

	d->wide = pick(d, 2);
	note(d, "# %s\n", d->wide ? "wide" : "near");
	p1 = W(uni(d, 0.0, 400.0), uni(d, 12.0, 35.0));
	cut_out = W(uni(d, 1.0, 400.0), uni(d, 20.0, 35.0));
	fa = W(zlog(d, 1.0, 1e6), logu(d, 800.0, 2000.0));
	fb = W(zlog(d, 1.0, 1e6), uni(d, 80.0, 250.0));
	*cyl = W(1 + pick(d, 20), near_cyl[pick(d, 8)]);
	return put(d, "engine.cylinders", "%d", *cyl) ||
	       put(d, "engine.inertia", "%.6g kgm2",
	           W(logu(d, 1.0, 1e6), logu(d, 200.0, 800.0))) ||
	       put(d, "engine.crank_angle", "%.6g deg", uni(d, 0.0, 720.0)) ||
	       /* the break-away at least the Coulomb level (param_check.c):
	        * two draws, the larger the static term */
	       put(d, "friction.coulomb", "0") ||
	       put(d, "friction.static", "%.6g Nm", fmax(fa, fb)) ||
	       put(d, "friction.coulomb", "%.6g Nm", fmin(fa, fb)) ||
	       put(d, "friction.viscous", "%.6g Nms/rad",
	           W(zlog(d, 0.1, 1e6), uni(d, 60.0, 200.0))) ||
	       put(d, "friction.stribeck", "%.6g rad/s",
	           W(logu(d, 1e-3, 100.0), logu(d, 0.3, 3.0))) ||
	       put(d, "friction.scale", "%.6g",
	           W(uni(d, 0.0, 10.0), uni(d, 0.7, 1.3))) ||
	       put(d, "load.torque", "%.6g Nm",
	           W(zlog(d, 1.0, 1e5), pick(d, 4) ? 0.0 : uni(d, 0.0, 500.0))) ||
	       put(d, "tank.volume", "%.6g m3",
	           W(logu(d, 1e-3, 100.0), logu(d, 0.2, 3.0))) ||
	       put(d, "tank.pressure", "%.6g bar", p1) ||
	       put(d, "tank.temperature", "%.6g K",
	           W(uni(d, 150.0, 500.0), uni(d, 280.0, 330.0))) ||
	       put(d, "tank.count", "%d", 1 + pick(d, 2)) ||
	       put(d, "tank2.volume", "%.6g m3",
	           W(logu(d, 1e-3, 100.0), logu(d, 0.2, 3.0))) ||
	       put(d, "tank2.pressure", "%.6g bar",
	           W(uni(d, 0.0, 400.0), uni(d, 5.0, 35.0))) ||
	       put(d, "tank.switch_over", "%.6g bar", uni(d, 0.0, p1)) ||
	       put(d, "pipe.diameter", "%.6g mm",
	           W(logu(d, 1.0, 1000.0), uni(d, 25.0, 60.0))) ||
	       put(d, "pipe.length", "%.6g m",
	           W(zlog(d, 0.1, 1e4), uni(d, 5.0, 80.0))) ||
	       put(d, "pipe.roughness", "%.6g mm", uni(d, 0.0, 0.01)) ||
	       put(d, "valve.delay", "%.6g s", W(uni(d, 0.0, 2.0),
	                                         uni(d, 0.0, 0.5))) ||
	       put(d, "valve.open_time", "%.6g s",
	           W(logu(d, 1e-3, 60.0), logu(d, 0.1, 2.0))) ||
	       put(d, "valve.close_time", "%.6g s",
	           W(logu(d, 1e-3, 60.0), logu(d, 0.1, 2.0))) ||
	       put(d, "control.mode", "%s", modes[pick(d, 6)]) ||
	       put(d, "control.filter", "%s", filters[pick(d, 3)]) ||
	       put(d, "control.setpoint", "%.6g bar",
	           W(uni(d, 0.0, 40.0), uni(d, 12.0, 18.0))) ||
	       put(d, "fuel.logic", "%s", pick(d, 2) ? "crank" : "time") ||
	       put(d, "fuel.on_speed", "%.6g rpm",
	           W(uni(d, 0.0, 500.0), uni(d, 60.0, 95.0))) ||
	       put(d, "fuel.purge_time", "%.6g s",
	           W(logu(d, 1e-2, 60.0), uni(d, 1.0, 6.0))) ||
	       put(d, "compressor.mode", "%s", comp[pick(d, 3)]) ||
	       put(d, "compressor.rate", "%.6g m3/h",
	           W(logu(d, 0.0036, 3600.0), logu(d, 10.0, 200.0))) ||
	       put(d, "compressor.cut_out", "%.6g bar", cut_out) ||
	       put(d, "compressor.cut_in", "%.6g bar",
	           W(uni(d, 0.0, cut_out), uni(d, 10.0, cut_out)));
}

/* A fault of a kind drawn at random with a trigger drawn at random, in
 * the words `inject' takes; its cylinders exist. */
static void
fault_text(draw *d, int cyl, char *buf, size_t len)
{
	static const char *const terms[] = { "static", "coulomb", "viscous",
	                                     "stribeck", "all" };
	static const char *const events[] = { "breakaway", "fuel-on-speed",
	                                      "fuel-on", "ignition",
	                                      "valve-open", "disengage" };
	static const char *const ops[] = { "<", ">", "<=", ">=" };
	char kind[64], trig[96] = "";
	int n;

	switch (pick(d, 8)) {
	case 0:
		snprintf(kind, sizeof kind, "misfire %d", 1 + pick(d, cyl));
		break;
	case 1:
		snprintf(kind, sizeof kind, "misfire all");
		break;
	case 2:
		snprintf(kind, sizeof kind, "friction %s %.4g", terms[pick(d, 5)],
		         uni(d, 0.0, 10.0));
		break;
	case 3:
		snprintf(kind, sizeof kind, "starter-wear %.4g", uni(d, 0.0, 1.0));
		break;
	case 4:
		snprintf(kind, sizeof kind, "valve stuck %s", pick(d, 2) ?
		         "open" : "closed");
		break;
	case 5:
		snprintf(kind, sizeof kind, "leak %.4g kg/s", logu(d, 1e-4, 10.0));
		break;
	case 6:
		snprintf(kind, sizeof kind, "ignition-delay %.4g s",
		         uni(d, 0.0, 10.0));
		break;
	default:
		snprintf(kind, sizeof kind, "sensor noise %.4g rpm",
		         uni(d, 0.0, 100.0));
		break;
	}
	switch (pick(d, 5)) {
	case 0:
		break;
	case 1:
		snprintf(trig, sizeof trig, " at %.4g s", uni(d, 0.0, 20.0));
		break;
	case 2:
		snprintf(trig, sizeof trig, " on %s + %.3g s", events[pick(d, 6)],
		         uni(d, 0.0, 3.0));
		break;
	case 3:
		snprintf(trig, sizeof trig, " when speed %s %.4g rpm%s",
		         ops[pick(d, 4)], uni(d, 0.0, 300.0),
		         pick(d, 2) ? " every" : "");
		break;
	default:
		snprintf(trig, sizeof trig, " when bottle < %.4g bar or revs > "
		         "%.4g", uni(d, 0.0, 30.0), uni(d, 0.0, 50.0));
		break;
	}
	n = snprintf(buf, len, "%s%s", kind, trig);
	if (pick(d, 3) == 0)
		snprintf(buf + n, len - (size_t)n, " for %.3g s", uni(d, 0.1, 10.0));
}

/* The metrics a start always has must be numbers; the others a number or
 * NaN (not reached), never infinite; the CSV row never says nan or inf. */
static int
check_metrics(const as_metrics *m, const draw *d, const char *where)
{
	static const char *const always[] = { "air_used_kg", "air_used_m3",
	                                      "bottle_start_bar",
	                                      "bottle_end_bar",
	                                      "bottle_drop_bar", "gas_peak_lel",
	                                      "t_end_s", NULL };
	char row[2048];

	for (int i = 0; always[i] != NULL; i++) {
		double v;
		const char *t;

		if (as_metric_get(m, always[i], &v, &t) != 1 || !isfinite(v))
			return scenario_fail(d, "%s: %s = %g", where, always[i], v);
	}
	for (int i = 0; i < as_metric_count(); i++) {
		double v;
		const char *t;

		if (as_metric_get(m, as_metric_name(i), &v, &t) == 1 && isinf(v))
			return scenario_fail(d, "%s: %s = %g", where, as_metric_name(i), v);
	}
	as_metrics_csv_row(m, row, sizeof row);
	for (char *c = row; *c; c++)
		if ((c[0] == 'n' && c[1] == 'a' && c[2] == 'n') ||
		    (c[0] == 'i' && c[1] == 'n' && c[2] == 'f'))
			if (strstr(m->reason, "nan") == NULL &&
			    strstr(m->reason, "inf") == NULL)
				return scenario_fail(d, "%s: the CSV row says %s", where, row);
	if (!(m->air_used_kg >= 0.0))
		return scenario_fail(d, "%s: air used %g kg", where, m->air_used_kg);
	return 0;
}

/* Run a started simulation in pieces to its outcome: 0, or -1 when a
 * property broke (said). */
static int
run_to_end(as_sim *s, const draw *d, const char *where)
{
	/* the sequence ends a start by its time limit (30 s, 20 s to
	 * fuel-on); then the release valve shuts within its delay (2 s at
	 * most) and closing time (60 s at most) */
	const double cap = 30.0 + 2.0 + 60.0 + 10.0;
	char err[256];
	as_status st = AS_OK;
	const as_metrics *m;

	while (st == AS_OK) {
		err[0] = '\0';
		st = as_sim_run(s, AS_RUN_TIME, CHUNK_S, 0, err, sizeof err);
		if (sim_time(s) > cap || as_sim_steps(s) > MAX_STEPS)
			return scenario_fail(d, "%s: no outcome by t = %g s, %ld "
			                     "steps", where, sim_time(s),
			                     as_sim_steps(s));
	}
	if (st != AS_STOPPED)
		return scenario_fail(d, "%s: run: status %d: %s", where, (int)st,
		                     err);
	m = as_sim_metrics(s);
	if (!m->ended || m->reason[0] == '\0')
		return scenario_fail(d, "%s: stopped without an outcome", where);
	return check_metrics(m, d, where);
}

/* One scenario: drawn, started, run to its end; 0, or -1 when a property
 * broke. */
static int
one(long i, tally *tl)
{
	char err[256], where[96], text[200];
	draw d;
	as_sim *s;
	const as_metrics *m;
	int cyl, nf, rc = 0;

	memset(&d, 0, sizeof d);
	rng_seed(&d.r, opt_seed, (uint64_t)i);
	snprintf(where, sizeof where, "seed %llu scenario %ld", opt_seed, i);
	d.sc = tu_nominal();
	if (draw_params(&d, &cyl) != 0) {
		tl->refused_set++;
		as_scenario_free(d.sc);
		return 0;
	}
	err[0] = '\0';
	s = as_sim_new(d.sc, err, sizeof err);
	if (s == NULL) {
		tl->refused_new++;
		as_scenario_free(d.sc);
		return err[0] == '\0' ?
		       scenario_fail(&d, "%s: refused without a message", where) : 0;
	}
	nf = pick(&d, MAX_FAULTS + 1);
	for (int k = 0; k < nf && rc == 0; k++) {
		as_fault f;

		fault_text(&d, cyl, text, sizeof text);
		note(&d, "inject %s\n", text);
		err[0] = '\0';
		if (as_fault_parse(text, cyl, 0.0, &f, err, sizeof err) != 0)
			rc = scenario_fail(&d, "%s: inject %s: %s", where, text, err);
		else if (as_sim_fault_add(s, &f, err, sizeof err) >= 0)
			tl->faults++;
		else if (err[0] == '\0')
			rc = scenario_fail(&d, "%s: fault refused without a message",
			                   where);
	}
	err[0] = '\0';
	if (rc == 0 && as_sim_start(s, err, sizeof err) != 0) {
		tl->refused_start++;
		if (err[0] == '\0')
			rc = scenario_fail(&d, "%s: start refused without a message",
			                   where);
	} else if (rc == 0 && (rc = run_to_end(s, &d, where)) == 0) {
		m = as_sim_metrics(s);
		if (opt_verbose)
			print_message("outcome %s %d faults: %s: %s\n",
			              d.wide ? "wide" : "near", nf,
			              m->success ? "success" : "failure", m->reason);
		if (m->success)
			tl->success++;
		else
			tl->failure++;
	}
	as_sim_free(s);
	as_scenario_free(d.sc);
	return rc;
}

static void
test_property(void **state)
{
	tally tl;
	long broken = 0;

	(void)state;
	memset(&tl, 0, sizeof tl);
	for (long i = opt_from; i < opt_from + opt_count; i++)
		broken -= one(i, &tl);
	print_message("%ld scenarios (seed %llu): %ld success, %ld failure; "
	              "refused: %ld by set, %ld by the engine, %ld starts; %ld "
	              "faults armed; %ld broken\n", opt_count, opt_seed,
	              tl.success, tl.failure, tl.refused_set, tl.refused_new,
	              tl.refused_start, tl.faults, broken);
	assert_int_equal(broken, 0);
	/* the draw must mostly make starts, or it tests little */
	assert_true(tl.success + tl.failure >= opt_count / 2);
}

int
main(int argc, char **argv)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_property),
	};

	opt_verbose = getenv("PROPERTY_VERBOSE") != NULL;
	if (argc > 1)
		opt_count = strtol(argv[1], NULL, 10);
	if (argc > 2)
		opt_seed = strtoull(argv[2], NULL, 10);
	if (argc > 4 && strcmp(argv[3], "--from") == 0)
		opt_from = strtol(argv[4], NULL, 10);
	return cmocka_run_group_tests(tests, NULL, NULL);
}
