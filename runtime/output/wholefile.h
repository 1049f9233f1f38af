/*
 * wholefile.h: files that are whole or absent. Written to a temporary file
 * in the same directory and renamed over the target only once every byte
 * reached it, so a full disk, a size limit or an interruption leaves the
 * old file (or none), never an empty or cut one. A target that exists and
 * is not a regular file (/dev/stdout, a FIFO) is written directly.
 */
#ifndef FDC_WHOLEFILE_H
#define FDC_WHOLEFILE_H

#include <stdio.h>

typedef struct fdc_wholefile {
  FILE *f;         /* write here */
  char *path;      /* the target */
  char *temporary; /* NULL when writing the target directly */
} fdc_wholefile;

/* Opens w for path; 0, or -1 with errno set. */
int fdc_wholefile_open(fdc_wholefile *w, const char *path);

/* Closes w; with ok and no write error, moves it into place. 0, or -1
   with errno set (the temporary file removed, the target untouched). */
int fdc_wholefile_close(fdc_wholefile *w, int ok);

#endif
