/* shard: one part of a sweep, for a batch system's job array (`cutdrive sweep STUDY --shard i/N`,
 * then `cutdrive merge`).
 *
 * Shard i of N takes the cases k (the sweep's point order, from 0) with k mod N = i - 1. Round
 * robin rather than contiguous blocks: neighbouring points of a grid cost alike (the same rock, a
 * near frequency), so every shard gets a like share of the cheap and the dear ones, and each
 * shard's share is N's alone, not the case count's (a shard knows its cases without knowing how
 * the others were cut). It is also how the MPI runner deals cases out to ranks (runner.h).
 *
 * A shard's journal says which shard of which study it holds, in the tag after its header
 * (journal.h):  shard=I/N <tab> inputs=HASH <tab> study=PATH <tab> case=PATH
 * with the study's and base case's paths as the sweep was given them (relative to the folder it
 * ran in) and the base case's cd_case_inputs_hash. `cutdrive merge` reads the tags back, checks
 * that the shards are of one study and cover it, and loads that study to write its table.
 */
#ifndef CUTDRIVE_SHARD_H
#define CUTDRIVE_SHARD_H

#include <stddef.h>

/* index 1..count; count 0: no shard (the whole study) */
typedef struct cd_shard {
    int index, count;
} cd_shard;

#define CD_SHARD_MAX 100000 /* no more shards than a sweep may have cases */

/* "i/N" (decimal digits only, 1 <= i <= N <= CD_SHARD_MAX). 0, or -1 with why ("the shard
 * number 4 is above the count 3") in why. */
int cd_shard_parse(const char *text, cd_shard *sh, char *why, size_t whylen);
/* Does the shard run case k? (every case without a shard) */
int cd_shard_has(const cd_shard *sh, int k);
/* How many of n cases the shard runs; the study index of its j-th case. */
int cd_shard_size(const cd_shard *sh, int n);
int cd_shard_case(const cd_shard *sh, int j);

/* What a shard's journal tag says. */
typedef struct cd_shard_info {
    cd_shard shard;
    unsigned long long inputs;
    char study[1024], case_path[1024];
} cd_shard_info;

/* The tag into buf. 0, or -1 when it does not fit or a path holds a tab or a line break (a tag
 * is one line of tab-separated fields). */
int cd_shard_tag_write(const cd_shard_info *info, char *buf, size_t len);
/* The tag read back. 0, or -1 when it is not a shard's tag (an unsharded journal's is ""). */
int cd_shard_tag_read(const char *tag, cd_shard_info *info);

#endif
