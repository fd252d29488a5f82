/* readlog.h — the files the compositor read (readlog.c): noted as fopen and open run. */
#ifndef IRIS_READLOG_H
#define IRIS_READLOG_H


/* A file it wrote itself and read back (an output checked): no input. */
void readlog_forget(const char *path);

/* Writes every file noted to out, one absolute path a line (atomically). 0, or -1. */
int readlog_write(const char *out);

#endif
