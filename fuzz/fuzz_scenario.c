/*
 * fuzz_scenario.c - the scenario INI loader with its `base =' chains and
 * the catalogue it names.  The input is up to five files separated by
 * lines "%%": a.ini (the one loaded), b.ini, c.ini, d.ini and e.csv, so a
 * chain a -> b -> c and a catalogue of its own can be built; `base =
 * c26-33l9.ini' reaches the compiled-in scenario.  A scenario that loads
 * must also save, load again from what was saved, and survive its image
 * (the snapshot's copy): a failure there is a finding (abort).
 */
#include "fuzz.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/scenario.h"

static const char *const fz_names[] = {
	"a.ini", "b.ini", "c.ini", "d.ini", "e.csv"
};
#define FZ_PARTS (sizeof fz_names / sizeof fz_names[0])

/* The separator line, with its newline (and the one before it). */
static const char fz_sep[] = "\n%%\n";

static void fz_reload(const char *dir, const as_scenario *sc)
{
	char path[1024], err[1024];
	as_scenario *again, *copy;
	size_t len;
	void *img;

	snprintf(path, sizeof path, "%s/saved.ini", dir);
	if (as_scenario_save(sc, path, err, sizeof err) != 0) {
		fprintf(stderr, "fuzz: a loaded scenario does not save: %s\n",
		        err);
		abort();
	}
	if ((again = as_scenario_load(path, err, sizeof err)) == NULL) {
		fprintf(stderr, "fuzz: a saved scenario does not load: %s\n",
		        err);
		abort();
	}
	as_scenario_free(again);
	if ((img = as_scenario_image(sc, &len)) == NULL)
		return;   /* out of memory */
	if ((copy = as_scenario_from_image(img, len, err, sizeof err)) == NULL) {
		fprintf(stderr, "fuzz: a scenario's image does not read back: "
		        "%s\n", err);
		abort();
	}
	as_scenario_free(copy);
	free(img);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *dir = fz_tmpdir();
	const char *p = (const char *)data, *end = p + size;
	char path[1024], err[1024];
	as_scenario *sc;
	size_t k;

	if (dir == NULL)
		abort();
	for (k = 0; k < FZ_PARTS; k++) {
		const char *q = p;

		/* the parts are found in the bytes, so an inner NUL is data */
		while (q < end && !(end - q >= 4 && memcmp(q, fz_sep, 4) == 0))
			q++;
		snprintf(path, sizeof path, "%s/%s", dir, fz_names[k]);
		if (p < end || k == 0) {
			if (fz_write(dir, fz_names[k], p, (size_t)(q - p)) != 0)
				abort();
		} else {
			unlink(path);   /* no such part: no such file */
		}
		p = q < end ? q + 4 : end;
	}
	snprintf(path, sizeof path, "%s/a.ini", dir);
	sc = as_scenario_load(path, err, sizeof err);
	if (sc != NULL) {
		fz_reload(dir, sc);
		as_scenario_free(sc);
	}
	return 0;
}
