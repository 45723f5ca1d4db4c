/*
 * plant_testutil.h - what the plant tests share: a scratch folder for the
 * plant files a test writes (with the C26's scenario by its full path, as
 * those files name it), and a plant loaded, made and started all at once,
 * each failing the test with the library's message.  Run from the
 * project root.  Include it once, after testutil.h.
 */
#ifndef AS_PLANT_TESTUTIL_H
#define AS_PLANT_TESTUTIL_H

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>

#include "airstart/plant.h"

#define GENSETS "scenarios/plants/gensets-4.ini"

static char tmpdir[64];
static char c26[PATH_MAX];

/* tmpdir made afresh as /tmp/as-TAG-XXXXXX, c26 the C26's full path */
static inline int
plant_tmp_setup(const char *tag)
{
	snprintf(tmpdir, sizeof tmpdir, "/tmp/as-%s-XXXXXX", tag);
	if (mkdtemp(tmpdir) == NULL ||
	    realpath("scenarios/c26-33l9.ini", c26) == NULL)
		return -1;
	return 0;
}

static inline int
plant_tmp_teardown(void)
{
	char cmd[128];

	snprintf(cmd, sizeof cmd, "rm -rf %s", tmpdir);
	return system(cmd) == 0 ? 0 : -1;
}

static inline void
write_file(const char *path, const char *text)
{
	FILE *fp = fopen(path, "w");

	assert_non_null(fp);
	fputs(text, fp);
	fclose(fp);
}

static inline as_plant_desc *
load_ok(const char *path)
{
	char err[800];
	as_plant_desc *d = as_plant_desc_load(path, err, sizeof err);

	if (d == NULL)
		fail_msg("%s", err);
	return d;
}

static inline as_plant *
new_ok(const as_plant_desc *d)
{
	char err[800];
	as_plant *p = as_plant_new(d, err, sizeof err);

	if (p == NULL)
		fail_msg("%s", err);
	return p;
}

/* every engine pressed at once, the plant run to every outcome */
static inline void
start_all(as_plant *p)
{
	char err[800];

	for (int i = 0; i < as_plant_desc_engines(as_plant_desc_of(p)); i++)
		if (as_plant_start(p, i, err, sizeof err) != 0)
			fail_msg("%s", err);
	if (as_plant_run_outcome(p, err, sizeof err) != AS_OK)
		fail_msg("%s", err);
}

#endif
