/*
 * share_client.c - the trainee's end of the socket: a growing buffer of
 * what has arrived, cut into messages by their headers; a hello that
 * names another build ends the session at once rather than misreading
 * its frames.  Only the same user's session is joined: the kernel says
 * who listens (SO_PEERCRED), as it tells the server who connected.
 */
#define _GNU_SOURCE              /* struct ucred */
#include "cli/share_client.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include "cli/share_proto.h"

struct share_client {
	int fd;
	unsigned char *buf;
	size_t len, cap;        /* bytes held, bytes room */
	size_t head;            /* bytes of buf taken already */
	size_t used;            /* bytes of buf the last message took */
	int hello;              /* the hello was read and matched */
	int closed;             /* end of file seen */
	enum share_join_end end; /* why the session is over */
	/* the last frame, copied out of buf: a payload there follows the
	 * header and is not aligned for the frame's doubles */
	share_frame frame;
};

int
share_join_status(enum share_join_end end)
{
	return end == SHARE_JOIN_LEFT || end == SHARE_JOIN_CLOSED ? 0 : 2;
}

enum share_join_end
share_client_end(const share_client *c)
{
	return c->end;
}

/* -1 with the session over for why (the message already in err). */
static int
sc_end(share_client *c, enum share_join_end why)
{
	c->end = why;
	return -1;
}

long
share_peer_uid(int fd)
{
	struct ucred cr;
	socklen_t cl = sizeof cr;

	if (getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &cr, &cl) != 0 ||
	    cl != sizeof cr)
		return -1;
	return (long)cr.uid;
}

int
share_same_user(long peer, long self, const char *path, char *err,
                size_t errlen)
{
	if (peer >= 0 && peer == self)
		return 0;
	if (peer < 0)
		snprintf(err, errlen, "join: refused: cannot tell whose session "
		         "'%s' is: %s", path, strerror(errno));
	else
		snprintf(err, errlen, "join: refused: the session at '%s' "
		         "belongs to uid %ld, not to you (uid %ld); a trainee "
		         "joins only a session of the same user", path, peer, self);
	return -1;
}

share_client *
share_client_open(const char *path, char *err, size_t errlen)
{
	struct sockaddr_un sa;
	share_client *c;

	if (strlen(path) >= sizeof sa.sun_path) {
		snprintf(err, errlen, "join: socket path too long (at most %zu "
		         "bytes)", sizeof sa.sun_path - 1);
		return NULL;
	}
	if ((c = calloc(1, sizeof *c)) == NULL) {
		snprintf(err, errlen, "join: out of memory");
		return NULL;
	}
	memset(&sa, 0, sizeof sa);
	sa.sun_family = AF_UNIX;
	memcpy(sa.sun_path, path, strlen(path) + 1);
	c->end = SHARE_JOIN_FAILED;
	c->fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
	if (c->fd < 0 || connect(c->fd, (struct sockaddr *)&sa, sizeof sa) != 0) {
		snprintf(err, errlen, "join: cannot connect to '%s': %s%s", path,
		         strerror(errno), errno == ENOENT || errno == ECONNREFUSED ?
		         " (is 'share' open in the instructor's session?)" : "");
		share_client_free(c);
		return NULL;
	}
	/* a socket of another user's, wherever it was put (a directory
	 * swapped in the path), could show any panel and take the
	 * trainee's commands */
	if (share_same_user(share_peer_uid(c->fd), (long)geteuid(), path, err,
	                    errlen) != 0) {
		share_client_free(c);
		return NULL;
	}
	(void)fcntl(c->fd, F_SETFL, fcntl(c->fd, F_GETFL) | O_NONBLOCK);
	return c;
}

share_client *
share_client_from_bytes(const void *p, size_t n)
{
	share_client *c = calloc(1, sizeof *c);

	if (c == NULL || (c->buf = malloc(n > 0 ? n : 1)) == NULL) {
		free(c);
		return NULL;
	}
	if (n > 0)
		memcpy(c->buf, p, n);
	c->fd = -1;
	c->len = c->cap = n;
	c->closed = 1;
	return c;
}

void
share_client_free(share_client *c)
{
	if (c == NULL)
		return;
	if (c->fd >= 0)
		close(c->fd);
	free(c->buf);
	free(c);
}

int
share_client_fd(const share_client *c)
{
	return c->fd;
}

/* Everything the socket holds now, appended to the buffer. */
static int
sc_fill(share_client *c, char *err, size_t errlen)
{
	for (;;) {
		ssize_t n;

		if (c->cap - c->len < 65536) {
			size_t cap = c->cap * 2 + 65536;
			unsigned char *nb = realloc(c->buf, cap);

			if (nb == NULL) {
				snprintf(err, errlen, "out of memory");
				return sc_end(c, SHARE_JOIN_FAILED);
			}
			c->buf = nb;
			c->cap = cap;
		}
		n = recv(c->fd, c->buf + c->len, c->cap - c->len, 0);
		if (n > 0) {
			c->len += (size_t)n;
			continue;
		}
		/* a server that closes with our line unread resets the
		 * connection: what it sent before (its last word) still counts */
		if (n == 0 || (n < 0 && errno == ECONNRESET)) {
			c->closed = 1;
			return 0;
		}
		if (errno == EINTR)
			continue;
		if (errno == EAGAIN || errno == EWOULDBLOCK)
			return 0;
		snprintf(err, errlen, "the socket failed: %s", strerror(errno));
		return sc_end(c, SHARE_JOIN_FAILED);
	}
}

/* A message that breaks the protocol: the session ends with what was
 * wrong (kind: "frame", "message"). */
static int
sc_bad(share_client *c, const char *kind, const char *why, char *err,
       size_t errlen)
{
	snprintf(err, errlen, "the instructor's session sent a bad %s: %s",
	         kind, why);
	c->end = SHARE_JOIN_BAD_FRAME;
	return SHARE_CLIENT_BAD;
}

static int
sc_hello(share_client *c, const void *payload, size_t len, char *err,
         size_t errlen)
{
	share_hello hello, *h = &hello;
	char why[96];
	int named;

	memset(h, 0, sizeof *h);
	memcpy(h, payload, len < sizeof *h ? len : sizeof *h);
	/* its version is shown only when it is text for a terminal */
	named = len == sizeof *h && share_check_hello(h, why, sizeof why) == 0;
	if (len != sizeof *h || h->frame_size != sizeof(share_frame) ||
	    h->snap_size != sizeof(view_snap) || h->marks_size !=
	    sizeof(view_marks) || h->trend_size != sizeof(view_trend)) {
		snprintf(err, errlen, "the instructor's airstart (%s) is "
		         "another build; join with the same airstart binary",
		         named ? h->program : "?");
		c->end = SHARE_JOIN_BUILD;
		return SHARE_CLIENT_BAD;
	}
	if (!named)
		return sc_bad(c, "hello", why, err, errlen);
	c->hello = 1;
	return SHARE_HELLO;
}

/* The whole message at the buffer's head, checked (share_decode.c)
 * before anyone reads it; the frame copied out aligned. */
static int
sc_take(share_client *c, const share_hdr *h, const void **payload,
        size_t *len, char *err, size_t errlen)
{
	char why[192];

	c->used = sizeof *h + h->len;
	*payload = c->buf + c->head + sizeof *h;
	*len = h->len;
	if (share_check_message(h->type, h->len, why, sizeof why) != 0)
		return sc_bad(c, h->type == SHARE_FRAME ? "frame" : "message", why,
		              err, errlen);
	if ((h->type == SHARE_TEXT || h->type == SHARE_NEWS ||
	     h->type == SHARE_BYE) &&
	    share_check_text(h->type, *payload, h->len, why, sizeof why) != 0)
		return sc_bad(c, "message", why, err, errlen);
	if (h->type == SHARE_BYE) {
		snprintf(err, errlen, "%.*s", (int)h->len, (const char *)*payload);
		/* a last word at the door refuses; any other closes */
		return sc_end(c, h->len >= 7 &&
		              memcmp(*payload, "refused", 7) == 0 ?
		              SHARE_JOIN_REFUSED : SHARE_JOIN_CLOSED);
	}
	if (h->type == SHARE_HELLO)
		return sc_hello(c, *payload, h->len, err, errlen);
	if (h->type == SHARE_FRAME && !c->hello)
		return sc_bad(c, "frame", "a frame before the hello", err, errlen);
	if (h->type == SHARE_FRAME) {
		memcpy(&c->frame, *payload, sizeof c->frame);
		if (share_check_frame(&c->frame, why, sizeof why) != 0)
			return sc_bad(c, "frame", why, err, errlen);
		*payload = &c->frame;
	}
	return (int)h->type;
}

int
share_client_next(share_client *c, const void **payload, size_t *len,
                  char *err, size_t errlen)
{
	share_hdr h;
	size_t have;

	c->head += c->used;          /* the message handed out last time */
	c->used = 0;
	if (c->fd >= 0) {
		/* what is taken makes room before the socket is read (bytes in
		 * memory are only walked: no copy per message) */
		if (c->head > 0)
			memmove(c->buf, c->buf + c->head, c->len - c->head);
		c->len -= c->head;
		c->head = 0;
		if (sc_fill(c, err, errlen) != 0)
			return -1;
	}
	have = c->len - c->head;
	if (have < sizeof h) {
		if (have > 0 && c->closed)
			return sc_bad(c, "message", "cut short in its header", err,
			              errlen);
		if (c->closed)
			return snprintf(err, errlen, "session closed by the "
			                "instructor"), sc_end(c, SHARE_JOIN_CLOSED);
		return 0;
	}
	memcpy(&h, c->buf + c->head, sizeof h);
	if (h.magic != SHARE_MAGIC || h.version != SHARE_VERSION) {
		snprintf(err, errlen, "the socket does not speak airstart's "
		         "protocol version %d", SHARE_VERSION);
		c->end = SHARE_JOIN_BAD_FRAME;
		return SHARE_CLIENT_BAD;
	}
	if (h.len > sizeof(share_frame) + SHARE_TEXT_MAX) {
		char why[96];

		snprintf(why, sizeof why, "payload of %lu bytes (at most %zu)",
		         (unsigned long)h.len, sizeof(share_frame) + SHARE_TEXT_MAX);
		return sc_bad(c, "message", why, err, errlen);
	}
	if (have < sizeof h + h.len) {
		if (c->closed)
			return sc_bad(c, h.type == SHARE_FRAME ? "frame" : "message",
			              "cut short before its end", err, errlen);
		return 0;
	}
	return sc_take(c, &h, payload, len, err, errlen);
}

int
share_client_send(share_client *c, const char *line, char *err,
                  size_t errlen)
{
	char buf[SHARE_LINE_MAX + 1];
	size_t n = strlen(line), off = 0;

	if (c->fd < 0) {
		snprintf(err, errlen, "session closed by the instructor");
		return -1;
	}
	if (n >= SHARE_LINE_MAX) {
		snprintf(err, errlen, "a command line of at most %d bytes",
		         SHARE_LINE_MAX - 1);
		return -1;
	}
	memcpy(buf, line, n);
	buf[n++] = '\n';
	/* a line is small and the instructor reads it within a frame: wait
	 * for room (a few seconds at most) rather than lose half of it */
	while (off < n) {
		ssize_t k = send(c->fd, buf + off, n - off, MSG_NOSIGNAL);
		struct pollfd pf = { c->fd, POLLOUT, 0 };

		if (k > 0) {
			off += (size_t)k;
		} else if (k < 0 && errno == EINTR) {
			continue;
		} else if (k < 0 && errno == EAGAIN) {
			if (poll(&pf, 1, 3000) == 0) {
				snprintf(err, errlen, "the instructor's session takes "
				         "no commands now (busy)");
				return sc_end(c, SHARE_JOIN_FAILED);
			}
		} else {
			snprintf(err, errlen, "session closed by the instructor");
			return sc_end(c, SHARE_JOIN_CLOSED);
		}
	}
	return 0;
}
