/*
 * gen-man-params.c - writes the airstart(1) page: copies the template and
 * puts the metric and parameter lists in from the library's own tables, so
 * the manual can never disagree with what `set' and `report' accept.
 *
 *   gen-man-params man/airstart.1.in > airstart.1
 *
 * A line `.\" @METRICS@' becomes the metric list, `.\" @PARAMS@' the
 * parameter list, one subsection per parameter section.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/metrics.h"
#include "airstart/params.h"
#include "sim/param_table.h"

/* What each metric means; a metric missing here is still listed. */
static const struct {
	const char *name, *text;
} metric_help[] = {
	{ "outcome", "success or failure, or none before the outcome" },
	{ "reason", "why the start ended, in words" },
	{ "t_fuel_on_s", "time from the start button to gas admission" },
	{ "t_ignition_s", "time to the first combustion" },
	{ "t_disengage_s", "time at which the starter disengaged" },
	{ "t_end_s", "time of the outcome" },
	{ "air_used_kg", "starting air taken from the bottle" },
	{ "air_used_m3", "the same as a volume at atmospheric density" },
	{ "bottle_start_bar", "bottle pressure at the start button" },
	{ "bottle_end_bar", "bottle pressure at the outcome" },
	{ "bottle_drop_bar", "bottle pressure drop over the start" },
	{ "purge_volumes", "exhaust-manifold volumes pumped before fuel-on" },
	{ "revs_to_fuel_on", "crankshaft revolutions before fuel-on" },
	{ "max_purge_rpm", "highest speed between the fuel-on speed and fuel-on" },
	{ "overshoot_rpm", "how far the purge speed rose above its reference" },
	{ "gas_peak_lel", "peak unburned gas in the exhaust manifold, per cent "
	  "of the lower explosive limit" },
	{ "t_fuel_on_speed_s", "time at which the fuel-on speed was first "
	  "reached" },
	{ "max_rpm", "highest speed of the start" },
	{ "effort_bar_s", "controller effort: the set point command integrated "
	  "over the start, bar s (not reached for onoff and fixed)" },
	{ "setpoint_travel_bar", "total change of the set point command: how "
	  "much the controller chatters" },
	{ "decel_rpm", "largest fall of the speed from one intake-valve closing "
	  "to the next (every 4 pi / n of crank angle, so the same phase of the "
	  "piston-torque ripple) between the first combustion and the outcome; "
	  "0 when the engine never decelerates, not reached without ignition" },
};

/* A text line for mdoc: backslashes escaped, and a leading dot or quote
 * kept from being read as a macro.  With full_stop, a sentence: the
 * table's help lines have no stop of their own. */
static void
put_text(const char *s, int full_stop)
{
	size_t n = strlen(s);

	if (*s == '.' || *s == '\'')
		fputs("\\&", stdout);
	for (; *s != '\0'; s++) {
		if (*s == '\\')
			fputs("\\e", stdout);
		else
			putchar(*s);
	}
	if (full_stop && n > 0 && strchr(".!?", s[-1]) == NULL)
		putchar('.');
	putchar('\n');
}

/* `.It Cm NAME Pq UNIT': the unit after \& so that mandoc never reads it
 * as a macro (Nm, the unit of torque, is the page's own name macro and
 * printed "(airstart)"). */
static void
put_item(const char *name, const char *unit)
{
	if (unit != NULL && *unit != '\0')
		printf(".It Cm %s Pq \\&%s\n", name, unit);
	else
		printf(".It Cm %s\n", name);
}

static const char *
metric_text(const char *name)
{
	size_t i;

	for (i = 0; i < sizeof metric_help / sizeof metric_help[0]; i++)
		if (strcmp(metric_help[i].name, name) == 0)
			return metric_help[i].text;
	return NULL;
}

static void
put_metrics(void)
{
	int i;

	puts(".Bl -tag -width Ds");
	for (i = 0; i < as_metric_count(); i++) {
		const char *unit = as_metric_unit(i), *text;

		put_item(as_metric_name(i), unit);
		text = metric_text(as_metric_name(i));
		put_text(text != NULL ? text : "(no description yet)", 1);
	}
	puts(".El");
}

static int
has_unit(const as_param_info *pi)
{
	return pi->unit != NULL && *pi->unit != '\0' && strcmp(pi->unit, "-");
}

/* Default and range, in the display unit. */
static void
put_values(const as_param_info *pi)
{
	char def[64], lo[64], hi[64];
	const char *u = has_unit(pi) ? pi->unit : "";
	int i;

	if (pi->qty == AS_QTY_CHOICE) {
		fputs("One of", stdout);
		for (i = 0; pi->choices != NULL && pi->choices[i] != NULL; i++)
			printf("%s %s", i ? "," : "", pi->choices[i]);
		printf("; default %s.\n", pi->def_text ? pi->def_text : "-");
		return;
	}
	if (pi->qty == AS_QTY_FILE) {
		printf("A file; default %s.\n", pi->def_text ? pi->def_text :
		       "none");
		return;
	}
	param_show_si(pi, pi->def, def, sizeof def);
	param_show_si(pi, pi->min, lo, sizeof lo);
	param_show_si(pi, pi->max, hi, sizeof hi);
	printf("Default %s%s%s, range %s to %s%s%s.\n", def, *u ? " " : "", u,
	       lo, hi, *u ? " " : "", u);
	if (strchr(as_unit_list(pi->qty), ' ') != NULL) {
		fputs("Units: ", stdout);
		put_text(as_unit_list(pi->qty), 0);
	}
}

static void
put_params(void)
{
	char section[64] = "";
	int i;

	for (i = 0; i < as_param_count(); i++) {
		const as_param_info *pi = as_param_at(i);
		size_t sl = strcspn(pi->name, ".");

		if (strlen(section) != sl || strncmp(section, pi->name, sl)) {
			if (section[0] != '\0')
				puts(".El");
			snprintf(section, sizeof section, "%.*s", (int)sl,
			         pi->name);
			printf(".Ss %s\n.Bl -tag -width Ds\n", section);
		}
		put_item(pi->name, has_unit(pi) ? pi->unit : NULL);
		put_text(pi->help, 1);
		put_values(pi);
	}
	if (section[0] != '\0')
		puts(".El");
}

int
main(int argc, char **argv)
{
	char line[4096];
	FILE *in;
	int lineno = 0;

	if (argc != 2) {
		fputs("usage: gen-man-params airstart.1.in\n", stderr);
		return 2;
	}
	in = fopen(argv[1], "r");
	if (in == NULL) {
		perror(argv[1]);
		return 1;
	}
	while (fgets(line, sizeof line, in) != NULL) {
		lineno++;
		if (strchr(line, '\n') == NULL && !feof(in)) {
			fprintf(stderr, "%s:%d: line too long\n", argv[1], lineno);
			fclose(in);
			return 1;
		}
		if (strcmp(line, ".\\\" @PARAMS@\n") == 0)
			put_params();
		else if (strcmp(line, ".\\\" @METRICS@\n") == 0)
			put_metrics();
		else
			fputs(line, stdout);
	}
	if (ferror(in) || fclose(in) != 0 || fflush(stdout) != 0) {
		fprintf(stderr, "gen-man-params: %s: read or write error\n",
		        argv[1]);
		return 1;
	}
	return 0;
}
