/*
 * fuzz_util.c - the temporary folder, text copies and the sandboxed
 * command context the fuzz targets share.  The state here (the folder's
 * name, the loaded built-in scenario, /dev/null) belongs to the target
 * process, never to the engine library.
 */
#include "fuzz.h"

#include "airstart/campaign.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char fz_dir[512];
static as_scenario *fz_nominal;   /* loaded once: every input starts here */
static int fz_nominal_searched;
static FILE *fz_null;

char *fz_cstring(const uint8_t *data, size_t size)
{
	char *s = malloc(size + 1);

	if (s != NULL) {
		if (size > 0)
			memcpy(s, data, size);
		s[size] = '\0';
	}
	return s;
}

static void fz_rmdir(void)
{
	DIR *d = opendir(fz_dir);
	struct dirent *e;
	char path[1024];

	if (d == NULL)
		return;
	while ((e = readdir(d)) != NULL) {
		if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
			continue;
		snprintf(path, sizeof path, "%s/%s", fz_dir, e->d_name);
		unlink(path);
	}
	closedir(d);
	rmdir(fz_dir);
}

const char *fz_tmpdir(void)
{
	const char *t = getenv("TMPDIR");

	if (fz_dir[0] != '\0')
		return fz_dir;
	snprintf(fz_dir, sizeof fz_dir, "%s/airstart-fuzz.XXXXXX",
	         t != NULL && t[0] != '\0' ? t : "/tmp");
	if (mkdtemp(fz_dir) == NULL) {
		fz_dir[0] = '\0';
		return NULL;
	}
	atexit(fz_rmdir);
	return fz_dir;
}

int fz_write(const char *dir, const char *name, const void *p, size_t len)
{
	char path[1024];
	FILE *fp;
	int bad;

	snprintf(path, sizeof path, "%s/%s", dir, name);
	if ((fp = fopen(path, "wb")) == NULL)
		return -1;
	bad = len > 0 && fwrite(p, 1, len, fp) != len;
	return fclose(fp) != 0 || bad ? -1 : 0;
}

int fz_ctx_open(cmd_ctx *ctx, long samples, int sims)
{
	char err[512];
	as_scenario *sc;

	if (fz_nominal == NULL &&
	    (fz_nominal = as_scenario_new_default(err, sizeof err)) == NULL) {
		fprintf(stderr, "fuzz: the built-in scenario: %s\n", err);
		abort();
	}
	/* searched once here, the search's answer goes with every copy:
	 * without it each input's first `start' would search again */
	if (fz_nominal_searched == 0) {
		double least;

		/* each probe of the search, and each start, ends within this
		 * (the sandbox refuses to raise it): a whole nominal start */
		if (as_scenario_set(fz_nominal, "sequence.time_limit", "10 s",
		                    err, sizeof err) != 0) {
			fprintf(stderr, "fuzz: sequence.time_limit: %s\n", err);
			abort();
		}
		(void)as_scenario_least_start(fz_nominal, &least, err, sizeof err);
		fz_nominal_searched = 1;
	}
	if (fz_null == NULL && (fz_null = fopen("/dev/null", "w")) == NULL)
		return -1;
	if ((sc = as_scenario_dup(fz_nominal)) == NULL)
		return -1;
	/* FUZZ_SHOW=1: what the commands say, on stdout (for a person, and
	 * for tests/repl/fuzz-sandbox.sh) */
	if (getenv("FUZZ_SHOW") != NULL)
		ctx_init(ctx, sc, stdout, stdout);
	else
		ctx_init(ctx, sc, fz_null, fz_null);
	ctx->sandbox.on = 1;
	ctx->sandbox.samples_left = samples;
	ctx->sandbox.sims_left = sims;
	/* every line runs, as with -k: more of the language per input */
	ctx->onerror = CTX_ONERROR_CONTINUE;
	return 0;
}

void fz_ctx_close(cmd_ctx *ctx)
{
	ctx_free(ctx);
}
