/*
 * fault_words.c - the vocabulary of faults, declared once: the words a
 * fault begins with (in `inject' and a scenario's [faults] section), what
 * each takes and does, the friction terms, the speed-sensor faults and
 * the words of a `when' condition.
 * The parser, `help inject', completion, "did you mean" and the manual's
 * check all read these tables.
 */
#include "airstart/sim.h"

#include <string.h>

/* In the order `help inject' lists them (a kind's word is found by its
 * kind, so the order is free); the dashboard's fault menu and `help
 * inject' read the same entries. */
static const as_fault_word words[] = {
	{ "misfire", AS_FAULT_MISFIRE, "CYL[,CYL..]|all",
	  "gas admitted, never ignited (training)", "CYL" },
	/* the thesis's misfire (Test 2): no gas, so none reaches the
	 * manifold; misfire above is the gas detector's lesson */
	{ "fuel-delay", AS_FAULT_FUEL_DELAY, "CYL[,CYL..]|all D",
	  "gas D s after the others' (Test 2, 7.2.2)", "CYL 6 s" },
	{ "friction", AS_FAULT_FRICTION, "[TERM] SCALE",
	  "static, coulomb, viscous, stribeck or all", "all 1.5" },
	{ "starter-wear", AS_FAULT_STARTER_WEAR, "SCALE",
	  "starter torque times 0..1", "0.7" },
	{ "valve", AS_FAULT_VALVE_STUCK, "stuck open|closed|OPENING",
	  "release valve ignores commands", "stuck closed" },
	{ "leak", AS_FAULT_LEAK, "RATE [receiver 1|2]",
	  "kg/s out of the bottle or that receiver", "0.05 kg/s" },
	{ "ignition-delay", AS_FAULT_IGNITION_DELAY, "S",
	  "ignition live S after fuel-on", "2 s" },
	{ "sensor", AS_FAULT_SENSOR, "noise SD|dropout|bias B",
	  "speed sensor: SD and B in rpm; dropout holds the last reading",
	  "noise 5 rpm" },
	{ "allocation", AS_FAULT_ALLOCATION, "Q",
	  "allocation error q of Eq. 7.1", "0.7" },
	/* a setting of the next start, not a fault the engine keeps */
	{ "crank-angle", -1, "DEG", "initial angle of the next start", NULL },
};

#define N_WORDS ((int)(sizeof words / sizeof words[0]))

static const char *const term_names[] = {
	"all", "static", "coulomb", "viscous", "stribeck",
};

static const char *const sensor_names[] = { "noise", "dropout", "bias" };

/* The words of a `when' condition. */
static const char *const cond_var_names[AS_CV_COUNT] = {
	"time", "revs", "speed", "bottle", "event"
};
static const char *const cond_op_names[AS_OP_COUNT] = { "<", ">", "<=", ">=" };

int
as_fault_word_count(void)
{
	return N_WORDS;
}

const as_fault_word *
as_fault_word_at(int i)
{
	return i >= 0 && i < N_WORDS ? &words[i] : NULL;
}

const char *
as_fault_kind_name(as_fault_kind k)
{
	for (int i = 0; i < N_WORDS; i++)
		if (words[i].kind >= 0 && words[i].kind == (int)k)
			return words[i].name;
	return "?";
}

int
as_fault_kind_parse(const char *name)
{
	for (int i = 0; i < N_WORDS; i++)
		if (words[i].kind >= 0 && strcmp(name, words[i].name) == 0)
			return words[i].kind;
	return -1;
}

const char *
as_friction_term_name(int term)
{
	if (term < AS_FT_ALL || term > AS_FT_STRIBECK)
		return "?";
	return term_names[term];
}

const char *
as_sensor_fault_name(int what)
{
	if (what < AS_SENSOR_NOISE || what > AS_SENSOR_BIAS)
		return "?";
	return sensor_names[what];
}

const char *
as_cond_var_name(int v)
{
	return v >= 0 && v < AS_CV_COUNT ? cond_var_names[v] : "?";
}

const char *
as_cond_op_name(int op)
{
	return op >= 0 && op < AS_OP_COUNT ? cond_op_names[op] : "?";
}
