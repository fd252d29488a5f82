/* status.h — the compositor's exit statuses, each with its one line on stderr: 2 for bad
 * input (nothing written), 1 for a write that failed (disk full, unwritable folder); 0
 * done. Every step returns 0 or one of these, and main returns it. */
#ifndef IRIS_STATUS_H
#define IRIS_STATUS_H

#define STATUS_IO 1
#define STATUS_BAD 2

/* Bad input: "compositor: " and the message on stderr; returns STATUS_BAD. */
int status_bad(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* A write that failed: "compositor: " and fmt, given path and errno's reason (its two %s),
 * on stderr; returns STATUS_IO. */
int status_io(const char *fmt, const char *path);

#endif
