/*
 * test_ensemble.c - the ensemble against numbers made another way: each
 * member's factors are the generator's own uniforms mapped into the
 * bounds, the same whatever the member count; a member's campaign equals,
 * bit for bit, that of a copy made by hand with `set' and the catalogue's
 * tables multiplied here; with zero-width bounds every member gives the
 * nominal answer (campaign, size, sweep); the thread count changes
 * nothing; the histogram adds up to N and the quantiles are ranks.
 */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "airstart/campaign.h"
#include "airstart/ensemble.h"
#include "model/catalogue.h"
#include "sim/rng.h"
#include "sim/scenario_impl.h"

/* The default table's names with no width: the nominal everywhere. */
static as_ens_bound zero_bounds[AS_ENS_MAX_BOUNDS];

static void
zero_opts(as_ens_opts *o, int members)
{
	int n = as_ens_bound_count();

	for (int k = 0; k < n; k++) {
		zero_bounds[k] = as_ens_bounds[k];
		zero_bounds[k].half = 0.0;
	}
	as_ens_opts_default(o, members);
	o->bounds = zero_bounds;
	o->nbounds = n;
}

static void
test_draws_in_bounds_and_reproducible(void **state)
{
	as_ens_opts o, big;
	int n = as_ens_bound_count();

	(void)state;
	as_ens_opts_default(&o, 10);
	as_ens_opts_default(&big, 5000);
	o.seed = big.seed = 7;
	for (int i = 0; i < 200; i++) {
		double f[AS_ENS_MAX_BOUNDS], g[AS_ENS_MAX_BOUNDS];
		rng_state r;

		as_ens_draw(&o, i, f);
		as_ens_draw(&big, i, g);
		rng_seed(&r, 7, (uint64_t)i);
		for (int k = 0; k < n; k++) {
			double h = as_ens_bounds[k].half;
			double want = 1.0 + h * (2.0 * rng_uniform(&r) - 1.0);

			assert_true(f[k] >= 1.0 - h && f[k] < 1.0 + h);
			assert_true(f[k] == want);       /* seed and member alone */
			assert_true(f[k] == g[k]);       /* not the member count */
		}
	}
	/* a stated bound for each kind of input, the catalogue widest but
	 * for friction (the thesis's 20 %) */
	assert_true(n >= 8);
	assert_string_equal(as_ens_bounds[0].name, "starter.torque_scale");
	assert_near(as_ens_bounds[0].half, 0.10, 0);
}

static void
test_refuses_bad_options(void **state)
{
	as_ens_opts o;
	as_ens_bound bad = { "control.mode", 0.1, "" };
	as_ens_bound wide = { "engine.inertia", 1.0, "" };
	char err[256];

	(void)state;
	as_ens_opts_default(&o, 1);
	assert_int_equal(as_ens_check(&o, err, sizeof err), -1);
	assert_non_null(strstr(err, "2 to 10000"));
	o.members = 10001;
	assert_int_equal(as_ens_check(&o, err, sizeof err), -1);
	o.members = 2;
	assert_int_equal(as_ens_check(&o, err, sizeof err), 0);
	o.bounds = &bad;
	o.nbounds = 1;
	assert_int_equal(as_ens_check(&o, err, sizeof err), -1);
	o.bounds = &wide;
	assert_int_equal(as_ens_check(&o, err, sizeof err), -1);
}

/* The member made by hand: every parameter set through `set' as SI text
 * of its value times the factor, the catalogue multiplied cell by cell. */
static as_scenario *
hand_member(const as_scenario *base, const double *f)
{
	static const struct { const char *name, *unit; } si[] = {
		{ "friction.static", "Nm" }, { "friction.coulomb", "Nm" },
		{ "friction.viscous", "Nms/rad" }, { "friction.stribeck", "rad/s" },
		{ "engine.inertia", "kgm2" }, { "pipe.diameter", "m" },
	};
	const double v0[] = { base->p.f_static, base->p.f_coulomb,
	                      base->p.f_viscous, base->p.f_stribeck,
	                      base->p.inertia, base->p.pipe_diameter };
	as_scenario *m = as_scenario_dup(base);
	char text[64], err[256];
	int cells = m->cat.n_speed * m->cat.n_pressure;

	for (int k = 0; k < 6; k++) {
		assert_string_equal(as_ens_bounds[2 + k].name, si[k].name);
		snprintf(text, sizeof text, "%.17g %s", v0[k] * f[2 + k],
		         si[k].unit);
		if (as_scenario_set(m, si[k].name, text, err, sizeof err) != 0)
			fail_msg("%s %s: %s", si[k].name, text, err);
	}
	for (int c = 0; c < cells; c++) {
		m->cat.torque[c] *= f[0];
		m->cat.flow[c] *= f[1];
	}
	cat_prepare(&m->cat);
	m->least_known = 0;
	return m;
}

static void
same_campaign(const as_campaign *a, const as_campaign *b)
{
	assert_int_equal(a->n, b->n);
	assert_int_equal(a->starts_ok, b->starts_ok);
	assert_true(a->air_used_kg == b->air_used_kg);
	for (int k = 0; k < a->n; k++) {
		assert_true(a->starts[k].m.air_used_kg == b->starts[k].m.air_used_kg);
		assert_true(a->starts[k].p_end == b->starts[k].p_end);
	}
}

static void
test_member_is_a_hand_made_copy(void **state)
{
	as_scenario *sc = tu_scenario_mode("pid");
	as_campaign_opts co;
	as_ens_opts o;
	as_ens_campaign ec;
	char err[256];

	(void)state;
	as_campaign_opts_default(&co);
	as_ens_opts_default(&o, 3);
	o.seed = 11;
	assert_int_equal(as_ens_campaign_run(sc, &co, &o, &ec, err, sizeof err),
	                 0);
	assert_int_equal(ec.n, 3);
	for (int i = 0; i < 3; i++) {
		double f[AS_ENS_MAX_BOUNDS], ok_air = 0.0;
		as_scenario *lib = as_ens_member(sc, &o, i, f, err, sizeof err);
		as_scenario *hand = hand_member(sc, f);
		as_campaign a, b;

		assert_non_null(lib);
		for (int k = 0; k < ec.nbounds; k++)
			assert_true(ec.factor[i * ec.nbounds + k] == f[k]);
		assert_int_equal(as_campaign_run(lib, &co, &a, err, sizeof err), 0);
		assert_int_equal(as_campaign_run(hand, &co, &b, err, sizeof err), 0);
		same_campaign(&a, &b);
		assert_int_equal(ec.starts_ok[i], b.starts_ok);
		assert_true(ec.air_kg[i] == b.air_used_kg);
		for (int k = 0; k < b.n; k++)
			ok_air += b.starts[k].m.success ? b.starts[k].m.air_used_kg : 0;
		assert_near(ec.air_per_start_kg[i], ok_air / b.starts_ok, 1e-12);
		as_campaign_free(&a);
		as_campaign_free(&b);
		as_scenario_free(lib);
		as_scenario_free(hand);
	}
	as_ens_campaign_free(&ec);
	as_scenario_free(sc);
}

static void
test_zero_width_is_nominal(void **state)
{
	as_scenario *sc = tu_nominal();
	as_campaign_opts co;
	as_size_opts so;
	as_size_result sr;
	as_campaign nom;
	as_ens_campaign ec;
	as_ens_size es;
	as_ens_opts o;
	char err[256];

	(void)state;
	as_campaign_opts_default(&co);
	zero_opts(&o, 4);
	assert_int_equal(as_campaign_run(sc, &co, &nom, err, sizeof err), 0);
	assert_int_equal(as_ens_campaign_run(sc, &co, &o, &ec, err, sizeof err),
	                 0);
	for (int i = 0; i < 4; i++) {
		assert_int_equal(ec.starts_ok[i], nom.starts_ok);
		assert_true(ec.air_kg[i] == nom.air_used_kg);
	}
	as_ens_campaign_free(&ec);
	as_campaign_free(&nom);

	as_size_opts_default(&so, 2);
	so.tol = 0.01;
	assert_int_equal(as_size_run(sc, &so, &sr, err, sizeof err), 0);
	assert_true(sr.found);
	zero_opts(&o, 2);
	assert_int_equal(as_ens_size_run(sc, &so, &o, &es, err, sizeof err), 0);
	assert_int_equal(es.found, 2);
	assert_true(es.volume[0] == sr.volume && es.volume[1] == sr.volume);
	assert_true(as_ens_quantile(es.volume, es.n, 0.9) == sr.volume);
	as_ens_size_free(&es);
	as_scenario_free(sc);
}

static void
test_sweep_members(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sweep *nom = as_sweep_new(sc), *sw = as_sweep_new(sc);
	as_ens_sweep es;
	as_ens_opts o;
	char err[256];

	(void)state;
	assert_int_equal(as_sweep_add(nom, "tank.pressure=20,28", err,
	                              sizeof err), 0);
	assert_int_equal(as_sweep_add(sw, "tank.pressure=20,28", err,
	                              sizeof err), 0);
	assert_int_equal(as_sweep_run(nom, NULL, NULL, err, sizeof err), 0);
	zero_opts(&o, 2);
	assert_int_equal(as_ens_sweep_run(sw, &o, NULL, NULL, &es, err,
	                                  sizeof err), 0);
	assert_int_equal(es.n, 2);
	assert_int_equal(es.points, 2);
	for (int g = 0; g < 2; g++) {
		as_sweep_summary s;

		as_sweep_summarize_point(nom, g, &s);
		for (int i = 0; i < 2; i++) {
			assert_true(as_ens_sweep_fig(&es, i, g, AS_ENS_SW_AIR) ==
			            s.air_kg[1]);
			assert_true(as_ens_sweep_fig(&es, i, g, AS_ENS_SW_SUCCESS) ==
			            s.success_rate);
		}
	}
	as_ens_sweep_free(&es);
	/* a drawn member's sweep is the sweep of its copy, and the base is
	 * given back */
	as_ens_opts_default(&o, 2);
	assert_int_equal(as_ens_sweep_run(sw, &o, NULL, NULL, &es, err,
	                                  sizeof err), 0);
	{
		as_scenario *m = as_ens_member(sc, &o, 1, NULL, err, sizeof err);
		as_sweep *own = as_sweep_new(m);
		as_sweep_summary s;

		assert_int_equal(as_sweep_add(own, "tank.pressure=20,28", err,
		                              sizeof err), 0);
		assert_int_equal(as_sweep_run(own, NULL, NULL, err, sizeof err), 0);
		as_sweep_summarize_point(own, 1, &s);
		assert_true(as_ens_sweep_fig(&es, 1, 1, AS_ENS_SW_AIR) ==
		            s.air_kg[1]);
		assert_true(as_ens_sweep_fig(&es, 0, 1, AS_ENS_SW_AIR) !=
		            s.air_kg[1]);
		as_sweep_free(own);
		as_scenario_free(m);
	}
	assert_int_equal(as_sweep_run(sw, NULL, NULL, err, sizeof err), 0);
	assert_true(as_sweep_metrics(sw, 0)->air_used_kg ==
	            as_sweep_metrics(nom, 0)->air_used_kg);
	as_ens_sweep_free(&es);
	as_sweep_free(nom);
	as_sweep_free(sw);
	as_scenario_free(sc);
}

static void
test_threads_change_nothing(void **state)
{
	as_scenario *sc = tu_nominal();
	as_campaign_opts co;
	as_ens_campaign a, b;
	as_ens_opts o;
	char err[256];

	(void)state;
	as_campaign_opts_default(&co);
	as_ens_opts_default(&o, 6);
	o.threads = 1;
	assert_int_equal(as_ens_campaign_run(sc, &co, &o, &a, err, sizeof err),
	                 0);
	o.threads = 4;
	assert_int_equal(as_ens_campaign_run(sc, &co, &o, &b, err, sizeof err),
	                 0);
	for (int i = 0; i < 6; i++) {
		assert_int_equal(a.starts_ok[i], b.starts_ok[i]);
		assert_true(a.air_kg[i] == b.air_kg[i]);
	}
	/* the members differ: the draws reach the answer */
	assert_true(a.air_kg[0] != a.air_kg[1]);
	as_ens_campaign_free(&a);
	as_ens_campaign_free(&b);
	as_scenario_free(sc);
}

static void
test_histogram_and_quantiles(void **state)
{
	const int v[] = { 5, 4, 5, 5, 3, 5, 4, 5, 5, 5 };
	const double x[] = { 7, 3, NAN, 1, 9, 5, 2, 10, 4, 8, 6 };
	const double y[] = { 1.5, INFINITY, 1.2, 1.3 };
	as_ens_bin bins[10];
	int n = as_ens_histogram(v, 10, bins, 10), total = 0;

	(void)state;
	assert_int_equal(n, 3);
	assert_int_equal(bins[0].value, 5);
	assert_int_equal(bins[0].count, 7);
	assert_int_equal(bins[1].value, 4);
	assert_int_equal(bins[1].count, 2);
	assert_int_equal(bins[2].value, 3);
	for (int b = 0; b < n; b++)
		total += bins[b].count;
	assert_int_equal(total, 10);
	/* ten numbers 1..10 with a NAN left out: rank ceil(p * 10) */
	assert_near(as_ens_quantile(x, 11, 0.9), 9, 0);
	assert_near(as_ens_quantile(x, 11, 0.5), 5, 0);
	assert_near(as_ens_quantile(x, 11, 0.1), 1, 0);
	assert_near(as_ens_quantile(x, 11, 1.0), 10, 0);
	assert_near(as_ens_quantile(x, 11, 0.91), 10, 0);
	/* a member without an answer counts as more than any */
	assert_near(as_ens_quantile(y, 4, 0.75), 1.5, 0);
	assert_true(isinf(as_ens_quantile(y, 4, 0.9)));
	assert_true(isnan(as_ens_quantile(x + 2, 1, 0.5)));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_draws_in_bounds_and_reproducible),
		cmocka_unit_test(test_refuses_bad_options),
		cmocka_unit_test(test_member_is_a_hand_made_copy),
		cmocka_unit_test(test_zero_width_is_nominal),
		cmocka_unit_test(test_sweep_members),
		cmocka_unit_test(test_threads_change_nothing),
		cmocka_unit_test(test_histogram_and_quantiles),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
