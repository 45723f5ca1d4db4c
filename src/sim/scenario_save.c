/*
 * scenario_save.c - writing a scenario back as a complete INI file: every
 * parameter, grouped by section, each under a comment with its help and
 * unit, each value in text that loads back to the same double.
 *
 * The file is written beside the target under a temporary name and renamed
 * over it, so a reader never sees half a scenario and a failed save leaves
 * the old file as it was.
 */
#include "airstart/scenario.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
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

int as_scenario_save(const as_scenario *sc, const char *path,
                     char *err, size_t errlen)
{
	char tmp[AS_PATH_MAX + 16];
	int n = snprintf(tmp, sizeof tmp, "%s.tmp.XXXXXX", path ? path : "");

	if (!path || !path[0] || n < 0 || (size_t)n >= sizeof tmp) {
		snprintf(err, errlen, "cannot save: no or too long a file name");
		return -1;
	}
	int fd = mkstemp(tmp);
	if (fd < 0) {
		snprintf(err, errlen, "%s: cannot create a temporary file beside "
		         "it: %s", path, strerror(errno));
		return -1;
	}
	fchmod(fd, 0644);
	FILE *fp = fdopen(fd, "w");
	if (!fp) {
		int e = errno;
		close(fd);
		unlink(tmp);
		snprintf(err, errlen, "%s: %s", path, strerror(e));
		return -1;
	}
	write_all(fp, sc);
	int bad = fflush(fp) != 0 || ferror(fp) || fsync(fd) != 0;
	int e = errno;
	if (fclose(fp) != 0 && !bad) {
		bad = 1;
		e = errno;
	}
	if (!bad && rename(tmp, path) != 0) {
		bad = 1;
		e = errno;
	}
	if (bad) {
		unlink(tmp);
		snprintf(err, errlen, "%s: cannot write: %s", path, strerror(e));
		return -1;
	}
	return 0;
}
