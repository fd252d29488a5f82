/* cache.h — the cache kept under its cap (CACHE_MAX), least recently used first out, and
 * never what a running render holds.
 *
 * What the cap counts and evicts, the entries: each band folder (CACHE/bands/SCENE/SETTINGS)
 * and each table set (CACHE/tables-*; installed, CACHE/tables too: a checkout's build/tables
 * is make tables' own). An entry's last use is its lock file's time: a band folder's .lock,
 * which its render holds alone; a table set's CACHE/locks/SET.lock, which every render that
 * reads the set holds shared. Eviction takes an entry's lock without waiting and skips it
 * when it cannot.
 *
 * The cache's own lock (CACHE/locks/cache.lock) closes the gap between a render's start and
 * its locks: a render holds it shared from before it makes or finds its table sets until it
 * holds them and its band folder; eviction holds it alone, and a render that ends while
 * another is starting evicts nothing (the next one will). */
#ifndef IRIS_CACHE_H
#define IRIS_CACHE_H

#include <stdio.h>

/* The cache's lock, shared (waits while an eviction runs); its descriptor (-1: none). */
int cache_start(const char *cache);
/* Releases it (the render now holds its entries' locks). */
void cache_started(int fd);
/* Holds table set SET_DIR shared until iris exits, and marks it used now; a set outside
 * CACHE (a TABLES folder of the user's, the shipped set) is left alone. */
void cache_hold_set(const char *cache, const char *set_dir);
/* Marks the entry whose lock descriptor is FD used now. */
void cache_touch(int fd);
/* Evicts entries, least recently used first, until the rest fit in CAP_MIB (0: no cap;
 * CLEAN: every entry it can). Prints one line per entry evicted to REPORT (or nothing: NULL).
 * Returns the number evicted, or -1 when another render is starting (nothing evicted). */
int cache_trim(const char *cache, int installed, double cap_mib, int clean, FILE *report);
/* iris --cache: the folder, each entry (size, last use, whether a render holds it), the
 * total and the cap. */
void cache_show(const char *cache, int installed, double cap_mib, FILE *f);

#endif
