/*
 * testutil.h - what the unit tests share: cmocka, a double-precision
 * near-comparison, and a simulation set up from the built-in scenario.
 */
#ifndef AS_TESTUTIL_H
#define AS_TESTUTIL_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "airstart/scenario.h"
#include "airstart/sim.h"

/* cmocka compares floats in single precision; doubles are compared here.
 * tol is absolute. */
#define assert_near(a, b, tol) \
	testutil_near((a), (b), (tol), #a, __FILE__, __LINE__)

static inline void
testutil_near(double a, double b, double tol, const char *what,
              const char *file, int line)
{
	if (!(fabs(a - b) <= tol))
		fail_msg("%s:%d: %s = %.17g, expected %.17g +- %g", file, line,
		         what, a, b, tol);
}

/* Relative comparison. */
#define assert_rel(a, b, rel) \
	testutil_near((a), (b), fabs(b) * (rel), #a, __FILE__, __LINE__)

/* The built-in nominal scenario, and the same under another control
 * mode; a failure ends the test. */
static inline as_scenario *
tu_nominal(void)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);

	if (!sc)
		fail_msg("built-in scenario: %s", err);
	return sc;
}

static inline as_scenario *
tu_scenario_mode(const char *mode)
{
	char err[256];
	as_scenario *sc = tu_nominal();

	if (as_scenario_set(sc, "control.mode", mode, err, sizeof err) != 0)
		fail_msg("control.mode: %s", err);
	return sc;
}

/* A simulation of the nominal scenario with the NULL-terminated name,
 * value pairs of kv set first (kv may be NULL); a failure ends the test. */
static inline as_sim *
tu_sim_kv(const char *const *kv)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_sim *s;

	for (; kv != NULL && kv[0] != NULL; kv += 2)
		if (as_scenario_set(sc, kv[0], kv[1], err, sizeof err) != 0)
			fail_msg("%s: %s", kv[0], err);
	s = as_sim_new(sc, err, sizeof err);
	if (s == NULL)
		fail_msg("as_sim_new: %s", err);
	as_scenario_free(sc);
	return s;
}

/* The same with one parameter set first when name is not NULL. */
static inline as_sim *
tu_sim_with(const char *name, const char *value)
{
	const char *kv[] = { name, value, NULL };

	return tu_sim_kv(name != NULL ? kv : NULL);
}

/* A simulation for a study of the gas detector: the failed-ignition rule
 * (sequence.ignition_timeout) acts before a manifold fed by misfiring
 * cylinders reaches the alarm levels, so it is put out of the way; name,
 * value (when name is not NULL) is set too. */
static inline as_sim *
tu_gas_study(const char *name, const char *value)
{
	const char *kv[] = { "sequence.ignition_timeout", "600 s",
	                     name, value, NULL };

	return tu_sim_kv(kv);
}

/* A start of base from bar (gauge) to its outcome: 1 when it succeeds. */
static inline int
tu_succeeds_from(const as_scenario *base, double bar)
{
	char err[256], v[64];
	as_scenario *sc = as_scenario_dup(base);
	as_sim *s;
	int ok;

	snprintf(v, sizeof v, "%.6f bar", bar);
	if (sc == NULL || as_scenario_set(sc, "tank.pressure", v, err,
	                                  sizeof err) != 0)
		fail_msg("tank.pressure %s: %s", v, sc ? err : "out of memory");
	s = as_sim_new(sc, err, sizeof err);
	if (s == NULL || as_sim_start(s, err, sizeof err) != 0)
		fail_msg("start from %s: %s", v, err);
	as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
	ok = as_sim_metrics(s)->success;
	as_sim_free(s);
	as_scenario_free(sc);
	return ok;
}

#endif
