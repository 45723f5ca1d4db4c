/*
 * calibrate.c - measure the nominal scenario against the Chapter 5 targets
 * for a candidate starter model (tools/starter_model.h), so the shipped
 * catalogue's constants can be chosen and their fit reported.
 *
 *   calibrate [model-key=value ...] [param.name=value ...]
 * Prints each target with the model's value.  Not part of the build.
 */
#define GEN_CATALOGUE_NO_MAIN
#include "gen-catalogue.c"

#include <math.h>

#include "airstart/sim.h"
#include "sim/scenario_impl.h"
#include "model/friction.h"
#include "sim/engine_impl.h"

#define RPM (60.0 / (2.0 * M_PI))

static void
fill_catalogue(as_catalogue *c, const starter_model *m)
{
	c->n_speed = N(speeds_rpm);
	c->n_pressure = N(pressures_bar);
	for (int is = 0; is < c->n_speed; is++)
		c->speed[is] = speeds_rpm[is] / RPM;
	for (int ip = 0; ip < c->n_pressure; ip++) {
		c->pressure[ip] = pressures_bar[ip] * 1e5;
		for (int is = 0; is < c->n_speed; is++) {
			double t, f;
			starter_eval(m, speeds_rpm[is], pressures_bar[ip], &t, &f);
			c->torque[ip * c->n_speed + is] = t;
			c->flow[ip * c->n_speed + is] = f;
		}
	}
}

typedef struct ripple { double t0, t1, lo, hi; } ripple;

static void
on_sample(void *ud, const as_sample *smp)
{
	ripple *r = ud;

	if (smp->t < r->t0 || smp->t > r->t1)
		return;
	if (smp->speed < r->lo)
		r->lo = smp->speed;
	if (smp->speed > r->hi)
		r->hi = smp->speed;
}

static as_sim *
run_start(const as_scenario *sc, ripple *rp)
{
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);

	if (!s || as_sim_start(s, err, sizeof err)) {
		fprintf(stderr, "calibrate: %s\n", err);
		exit(1);
	}
	if (rp)
		as_sim_set_trace(s, on_sample, rp, 0.001);
	if (as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) >= AS_ERR_STATE) {
		fprintf(stderr, "calibrate: %s\n", err);
		exit(1);
	}
	return s;
}

static int
reaches_fuel_on_speed(as_scenario *sc, double setpoint_bar)
{
	as_scenario t = *sc;
	as_sim *s;
	int ok;

	t.p.control_mode = AS_MODE_FIXED;
	t.p.setpoint = setpoint_bar * 1e5;
	t.p.tank_volume = 10.0;
	t.p.tank_pressure = 30e5;
	s = run_start(&t, NULL);
	ok = isfinite(as_sim_metrics(s)->t_fuel_on_speed_s);
	as_sim_free(s);
	return ok;
}

static void
report_start(const char *label, as_sim *s, const ripple *rp)
{
	const as_metrics *m = as_sim_metrics(s);

	printf("%s: %s (%s)\n", label, m->success ? "success" : "FAILURE", m->reason);
	printf("  80 rpm at %.2f s, fuel-on %.2f s, first fire %.2f s, "
	       "disengage %.2f s, end %.2f s\n", m->t_fuel_on_speed_s,
	       m->t_fuel_on_s, m->t_ignition_s, m->t_disengage_s, m->t_end_s);
	printf("  bottle %.2f -> %.2f bar, air %.3f kg, max purge %.1f rpm, "
	       "gas peak %.1f %%LEL\n", m->bottle_start_bar, m->bottle_end_bar,
	       m->air_used_kg, m->max_purge_rpm, m->gas_peak_lel);
	if (rp)
		printf("  purge speed %.1f .. %.1f rpm over %.1f .. %.1f s\n",
		       rp->lo * RPM, rp->hi * RPM, rp->t0, rp->t1);
}

int
main(int argc, char **argv)
{
	starter_model mdl = STARTER_MODEL_DEFAULT;
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	double lo = 5.0, hi = 30.0;

	if (!sc) {
		fprintf(stderr, "calibrate: %s\n", err);
		return 1;
	}
	for (int i = 1; i < argc; i++) {
		char name[128];
		const char *eq = strchr(argv[i], '=');
		if (!eq || starter_model_set(&mdl, argv[i]) == 0)
			continue;
		snprintf(name, sizeof name, "%.*s", (int)(eq - argv[i]), argv[i]);
		if (as_scenario_set(sc, name, eq + 1, err, sizeof err)) {
			fprintf(stderr, "calibrate: %s\n", err);
			return 2;
		}
	}
	fill_catalogue(&sc->cat, &mdl);

	{
		char e2[256];
		as_sim *s = as_sim_new(sc, e2, sizeof e2);
		printf("target 4: piston speed ripple +-%.2f rpm at 80 rpm, "
		       "+-%.2f rpm at 110 rpm\n",
		       piston_ripple(&s->em, 80 / RPM) * RPM,
		       piston_ripple(&s->em, 110 / RPM) * RPM);
		as_sim_free(s);
	}
	printf("target 5: torque at 85 rpm, 4.5 bar = %.0f Nm; 1.2 x friction "
	       "= %.0f Nm\n", cat_torque(&sc->cat, 85 / RPM, 4.5e5),
	       1.2 * friction_torque(&sc->p, 85 / RPM));
	if (!reaches_fuel_on_speed(sc, hi))
		printf("target 1: not even %.1f bar reaches 80 rpm\n", hi);
	else {
		while (hi - lo > 0.02) {
			double mid = 0.5 * (lo + hi);
			if (reaches_fuel_on_speed(sc, mid))
				hi = mid;
			else
				lo = mid;
		}
		printf("target 1: least starter pressure to accelerate from rest "
		       "%.2f bar (thesis 14.2)\n", hi);
	}

	{
		as_sim *s = run_start(sc, NULL);
		const as_metrics *m = as_sim_metrics(s);
		ripple rp = { m->t_fuel_on_speed_s + 1.0, m->t_fuel_on_s, 1e9, -1e9 };
		as_sim_free(s);
		s = run_start(sc, &rp);
		report_start("target 2: 24.9 bar", s, &rp);
		as_sim_free(s);
	}
	{
		as_scenario t = *sc;
		t.p.tank_pressure = 14.9e5;
		as_sim *s = run_start(&t, NULL);
		report_start("target 3: 14.9 bar", s, NULL);
		as_sim_free(s);
	}
	{
		as_scenario t = *sc;
		int n = 0;
		printf("target 3: consecutive starts, 0.5 m3 from 24.9 bar:");
		for (;;) {
			as_sim *s = run_start(&t, NULL);
			const as_metrics *m = as_sim_metrics(s);
			printf(" %.1f%s", m->bottle_start_bar, m->success ? "ok" : "x");
			t.p.tank_pressure = m->bottle_end_bar * 1e5;
			n += m->success;
			int fail = !m->success;
			as_sim_free(s);
			if (fail || n > 10)
				break;
		}
		printf(" -> %d starts\n", n);
	}
	as_scenario_free(sc);
	return 0;
}
