/*
 * gen-man-params.c - writes the airstart(1) page: copies the template and
 * puts the metric and parameter lists in from the library's own tables
 * (names, units and help), so the manual can never disagree with what
 * `set' and `report' accept.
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

static void
put_metrics(void)
{
	int i;

	puts(".Bl -tag -width Ds");
	for (i = 0; i < as_metric_count_all(); i++) {
		put_item(as_metric_name(i), as_metric_unit(i));
		put_text(as_metric_help(i), 1);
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
