/*
 * histfile.h - where the REPL keeps its history: the XDG state directory.
 */
#ifndef AS_CLI_HISTFILE_H
#define AS_CLI_HISTFILE_H

#include <stddef.h>

/* $XDG_STATE_HOME/airstart/history, or ~/.local/state/airstart/history
 * when XDG_STATE_HOME is unset, empty or not absolute (as the XDG spec
 * says); the directories are created (mode 0700) when missing.  Returns 0
 * and the path in buf, or -1 with a message in err. */
int histfile_path(char *buf, size_t len, char *err, size_t errlen);

#endif
