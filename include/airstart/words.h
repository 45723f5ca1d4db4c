/*
 * words.h - how near two words are, for every "did you mean" of the
 * library and the front end (commands, parameters, sections, metrics,
 * fault kinds), so that a typo is judged alike wherever it is made.
 */
#ifndef AIRSTART_WORDS_H
#define AIRSTART_WORDS_H

/* Edit distance with adjacent transpositions (optimal string alignment):
 * insertions, deletions, substitutions and swaps of two neighbours each
 * cost 1, so "tnak" is 1 from "tank".  Bytes are compared as they are.
 * Words longer than AS_WORD_MAX are not compared: the distance is then
 * the longer length. */
#define AS_WORD_MAX 256
int as_edit_distance(const char *a, const char *b);

#endif
