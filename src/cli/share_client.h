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

/* How a trainee's join ended: the one table the terminal's panel and the
 * batch join (src/tui/dash_remote.c) both end by, and `airstart --join'
 * exits with share_join_status of it. */
enum share_join_end {
	SHARE_JOIN_LEFT,       /* q at the panel, a signal, the batch's input
	                          ended: 0 */
	SHARE_JOIN_CLOSED,     /* the instructor closed the session: 0 */
	SHARE_JOIN_REFUSED,    /* refused at the door (the session is another
	                          user's, or full): 2 */
	SHARE_JOIN_BUILD,      /* the instructor's airstart is another build: 2 */
	SHARE_JOIN_BAD_FRAME,  /* a message that does not hold (the protocol,
	                          a frame's size or field): 2 */
	SHARE_JOIN_FAILED      /* not joined or cut off: no such session, the
	                          socket failed, no answer, no terminal: 2 */
};
/* The exit status of a join that ended so: 0, or 2 (an error). */
int share_join_status(enum share_join_end end);

/* Connect to the socket at path, a session of the same user only (the
 * server's uid checked, as the server checks ours).  NULL with the
 * reason (no such socket, not a socket, permission, another user's:
 * "join: refused: ...") in err. */
share_client *share_client_open(const char *path, char *err, size_t errlen);
void share_client_free(share_client *c);
/* The uid of the process at the other end of the connected Unix socket
 * fd (SO_PEERCRED), or -1: the one check both ends make. */
long share_peer_uid(int fd);
/* The trainee's decision on the session at path whose server runs as
 * uid peer (-1: unknown, errno why), for a trainee of uid self: 0 for
 * the same user, else -1 with "join: refused: ..." in err. */
int share_same_user(long peer, long self, const char *path, char *err,
                    size_t errlen);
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

/* Why the session is over, once share_client_next or share_client_send
 * returned -1 (SHARE_JOIN_FAILED before). */
enum share_join_end share_client_end(const share_client *c);

/* Send one command line (no newline in it).  0, or -1 with the reason. */
int share_client_send(share_client *c, const char *line, char *err,
                      size_t errlen);

#endif
