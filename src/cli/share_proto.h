/*
 * share_proto.h - what goes over a shared session's socket.  From the
 * instructor to a trainee: messages, each a share_hdr and its payload (a
 * hello with the layout, frames of what the panel draws, the answers to
 * its commands, news it did not ask for, and a last word before the
 * socket closes).  From a trainee: command lines of text,
 * each ended by a newline (a panel's first says it is one).
 *
 * Both ends are the same build on the same machine, so a frame is the
 * dashboard's own structs as bytes; the hello's sizes and the version
 * refuse another build rather than misread it.
 */
#ifndef AS_CLI_SHARE_PROTO_H
#define AS_CLI_SHARE_PROTO_H

#include <stddef.h>
#include <stdint.h>

#include "view/plant_snap.h"
#include "view/trend.h"
#include "view/view.h"

#define SHARE_MAGIC 0x52485341u      /* "ASHR" read as little-endian */
#define SHARE_VERSION 2
#define SHARE_TEXT_MAX 4096          /* bytes of one text message */
#define SHARE_LINE_MAX 512           /* bytes of a trainee's command line */
/* A trainee's panel sends this line first: it lists the start's events
 * from the frames, so the answers to its commands leave them out (a
 * batch `--join' sends none and gets them in the answers' text). */
#define SHARE_PANEL_LINE "#panel"

enum share_msg {
	SHARE_HELLO = 1,   /* share_hello */
	SHARE_FRAME,       /* share_frame */
	SHARE_TEXT,        /* text for the trainee's message area */
	SHARE_BYE,         /* the reason the socket closes, as text */
	SHARE_NEWS         /* text the trainee did not ask for: the
	                      exercise's briefing, its final score */
};

typedef struct share_hdr {
	uint32_t magic;
	uint16_t version;
	uint16_t type;     /* enum share_msg */
	uint32_t len;      /* payload bytes after the header */
} share_hdr;

typedef struct share_hello {
	uint32_t frame_size, snap_size, marks_size, trend_size;
	char program[32];  /* the instructor's airstart version */
} share_hello;

/* One frame of the trainee's panel, already filtered: what a control
 * room shows and nothing of the instructor's prepared faults. */
typedef struct share_frame {
	char scenario[64]; /* the session's scenario name */
	int frozen;        /* the instructor's freeze */
	int trainees;      /* terminals joined */
	int plant;         /* a plant is loaded: pl is the plant view's, snap
	                      and mk the chosen engine's, scenario its title */
	view_snap snap;
	view_marks mk;
	view_trend trend;
	view_plant_snap pl;
} share_frame;

/* share_decode.c: the trainee's one check of what it receives, before
 * anything reads it.  share_check_message: a message's type and its
 * payload's length for that type; share_check_hello: its strings;
 * share_check_frame: every count, index, enum, string and number of a
 * frame against its bounds (the entries past a count are cleared).
 * Each 0, or -1 with the first field that is wrong in why ("event count
 * 65 (at most 64)"). */
#define SHARE_NUM_MAX 1e9            /* largest size of a frame's number */
int share_check_message(int type, size_t len, char *why, size_t whylen);
int share_check_hello(const share_hello *h, char *why, size_t whylen);
/* share_check_text: a text message's bytes (no control byte but a
 * newline or a tab; a last word not empty). */
int share_check_text(int type, const char *p, size_t len, char *why,
                     size_t whylen);
int share_check_frame(share_frame *f, char *why, size_t whylen);

#endif
