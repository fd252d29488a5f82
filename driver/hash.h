/* hash.h — files and texts by content: SHA-256 (OpenSSL's libcrypto) as 64 lowercase hex
 * digits. What a step's record (record.h) holds of each file it read and wrote, and what
 * the table sets' and the scene's keys are made of.
 *
 * Each file is hashed at most once per process: a cache keyed by its path, device, inode,
 * size, content time and change time answers again for as long as none of them changes.
 * The hashes of large files can be kept between runs too (hash_store).
 *
 * All functions may be called from several threads (the cache has a lock). */
#ifndef IRIS_HASH_H
#define IRIS_HASH_H

#include <stddef.h>
#include <stdint.h>

#define HASH_HEX 65   /* 64 hex digits and a NUL */

struct stat;

/* The SHA-256 of N bytes at DATA. Returns 0, or -1 (errno EIO). */
int hash_mem(const void *data, size_t n, char hex[HASH_HEX]);

/* The SHA-256 of a file's content. Returns 0, or -1 (errno; EISDIR or EINVAL for what is
 * not a regular file). hash_file goes through the process's hash cache: a file is hashed
 * again only when its path, device, inode, size, content time or change time differ from
 * when it was hashed. A file changed less than a second before it was hashed is not kept
 * (file times can be that coarse: a second edit could leave all of them as they were). */
int hash_file(const char *path, char hex[HASH_HEX]);
/* The same for a file whose stat(2) the caller has already taken, as ST (a cache hit then
 * costs no system call). */
int hash_file_stat(const char *path, const struct stat *st, char hex[HASH_HEX]);

/* How many bytes of files this process has read to hash them: what the cache spared. */
unsigned long long hash_bytes_read(void);
/* Forgets every cached hash (tests; a long-running process giving the memory back). */
void hash_cache_clear(void);

/* Keeps the hashes of large files (64 KB and more) between runs in the file PATH, by
 * their path, device, inode, size, content and change times, under the cache's rule (a
 * file changed within a second of its hashing is not kept): hash_file reads them back,
 * and hash_store_save writes what this run added (atomically; 0 or -1). */
void hash_store(const char *path);
int hash_store_save(void);

/* A string's 64-bit FNV-1a hash, for hash tables (not by content: no file is read). */
uint64_t hash_str(const char *s);
/* The byte that the two hex digits at S spell (either case), or -1 when S does not start
 * with two hex digits (S's second byte is not read when its first is no digit). */
int hash_hex_byte(const char *s);

#endif
