/*
 * scenario_save.c - writing a scenario back as a complete INI file: every
 * parameter, grouped by section, each under a comment with its help and
 * unit, each value in text that loads back to the same double.
 * Written safely by as_file_write (safe_file.c).
 */
#include "airstart/scenario.h"
#include "airstart/files.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "sim/param_table.h"
#include "sim/scenario_files.h"
#include "sim/scenario_impl.h"

static size_t section_len(const char *name)
{
	const char *dot = strchr(name, '.');
	return dot ? (size_t)(dot - name) : 0;
}

/* The catalogue as it should be named in a saved file: an absolute path,
 * or the bare name of a compiled-in file (found again by its name). */
static const char *catalogue_text(const as_scenario *sc)
{
	size_t n = strlen(SC_BUILTIN_PREFIX);

	if (strncmp(sc->catalogue_path, SC_BUILTIN_PREFIX, n) == 0)
		return sc->catalogue_path + n;
	return sc->catalogue_path[0] ? sc->catalogue_path : sc->p.catalogue;
}

static void write_value(FILE *fp, const as_scenario *sc,
                        const as_param_info *pi)
{
	char v[80];
	const char *key = pi->name + section_len(pi->name) + 1;

	if (pi->qty == AS_QTY_FILE) {
		fprintf(fp, "%s = %s\n", key, catalogue_text(sc));
		return;
	}
	if (pi->qty == AS_QTY_CHOICE)
		param_format_si(pi, param_get(&sc->p, pi), v, sizeof v);
	else
		param_format_exact(pi, param_get(&sc->p, pi), v, sizeof v);
	fprintf(fp, "%s = %s\n", key, v);
}

/* The prepared faults in the words `inject' takes, under their ids. */
static void write_faults(FILE *fp, const as_scenario *sc)
{
	char text[512];

	fprintf(fp, "\n[faults]\n# prepared faults, ID = the words 'inject' "
	        "takes; each is re-armed at\n# its trigger in every start "
	        "(none when empty)\n");
	for (int i = 0; i < sc->nfaults; i++) {
		as_fault_format(&sc->faults[i], text, sizeof text);
		fprintf(fp, "%d = %s\n", sc->fault_id[i], text);
	}
}

static void write_all(FILE *fp, const as_scenario *sc)
{
	const char *prev = "";
	size_t prev_len = 0;

	fprintf(fp, "# airstart scenario '%s': every parameter, values in the "
	        "unit named\n# in the comment above them unless the value "
	        "names its own.\n", sc->name);
	for (int i = 0; i < as_param_count(); i++) {
		const as_param_info *pi = as_param_at(i);
		size_t n = section_len(pi->name);
		if (n != prev_len || strncmp(pi->name, prev, n) != 0) {
			fprintf(fp, "\n[%.*s]\n", (int)n, pi->name);
			prev = pi->name;
			prev_len = n;
		}
		if (pi->unit[0] && strcmp(pi->unit, "-") != 0)
			fprintf(fp, "# %s [%s]\n", pi->help, pi->unit);
		else
			fprintf(fp, "# %s\n", pi->help);
		write_value(fp, sc, pi);
	}
	write_faults(fp, sc);
}

static int write_scenario(FILE *fp, const void *ud)
{
	write_all(fp, ud);
	return 0;
}

int as_scenario_save(const as_scenario *sc, const char *path,
                     char *err, size_t errlen)
{
	return as_file_write(path, write_scenario, sc, err, errlen);
}
