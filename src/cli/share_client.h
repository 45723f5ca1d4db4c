/*
 * share_client.h - the trainee's end of a shared session: connect to the
 * instructor's socket, take the messages as they arrive (never waiting
 * for one), send command lines.  No terminal here: the trainee's
 * dashboard (src/tui/dash_remote.c) draws what this receives.
 */
#ifndef AS_CLI_SHARE_CLIENT_H
#define AS_CLI_SHARE_CLIENT_H

#include <stddef.h>

typedef struct share_client share_client;

/* Connect to the socket at path.  NULL with the reason (no such socket,
 * not a socket, permission) in err. */
share_client *share_client_open(const char *path, char *err, size_t errlen);
void share_client_free(share_client *c);
/* The descriptor to poll for input. */
int share_client_fd(const share_client *c);

/* The next whole message, checked field by field (share_decode.c): its
 * enum share_msg type, with *payload and *len valid until the next call
 * (a frame's payload an aligned share_frame); 0 when none is complete
 * yet (read what has arrived, without waiting); -1 when the session is
 * over, with why in err (the instructor's last word, or the socket
 * closed); SHARE_CLIENT_BAD when what arrived breaks the protocol (a bad
 * frame, another build), what was wrong in err. */
#define SHARE_CLIENT_BAD (-2)
int share_client_next(share_client *c, const void **payload, size_t *len,
                      char *err, size_t errlen);

/* A client on bytes in memory rather than a socket: they are all that
 * arrives, then the end (the fuzz target, the decoder's tests).  NULL:
 * out of memory.  share_client_send fails on it. */
share_client *share_client_from_bytes(const void *p, size_t n);

/* Send one command line (no newline in it).  0, or -1 with the reason. */
int share_client_send(share_client *c, const char *line, char *err,
                      size_t errlen);

#endif
