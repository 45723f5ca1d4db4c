/*
 * histfile.c - finding, and making room for, the history file in the XDG
 * state directory, so that the REPL's history survives across sessions.
 */
#include "cli/histfile.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* mkdir -p for the directory part of path. */
static int
histfile_mkdirs(char *path, char *err, size_t errlen)
{
	char *p;
	struct stat st;

	for (p = path + 1; *p != '\0'; p++) {
		if (*p != '/')
			continue;
		*p = '\0';
		if (mkdir(path, 0700) != 0 && errno != EEXIST) {
			snprintf(err, errlen, "cannot create %s: %s", path,
			         strerror(errno));
			*p = '/';
			return -1;
		}
		if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
			snprintf(err, errlen, "%s is not a directory", path);
			*p = '/';
			return -1;
		}
		*p = '/';
	}
	return 0;
}

int
histfile_path(char *buf, size_t len, char *err, size_t errlen)
{
	const char *state = getenv("XDG_STATE_HOME"), *home = getenv("HOME");
	int n;

	if (state != NULL && state[0] == '/')
		n = snprintf(buf, len, "%s/airstart/history", state);
	else if (home != NULL && home[0] != '\0')
		n = snprintf(buf, len, "%s/.local/state/airstart/history", home);
	else {
		snprintf(err, errlen, "neither XDG_STATE_HOME nor HOME is set");
		return -1;
	}
	if (n < 0 || (size_t)n >= len) {
		snprintf(err, errlen, "history path too long");
		return -1;
	}
	return histfile_mkdirs(buf, err, errlen);
}
