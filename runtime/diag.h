/*
 * diag.h: located diagnostics, one line each:
 *   lib/beaver_level2.xml:23: error: block 'eqm': input 'Ftot' has no driver
 * A diagnostics sink counts errors and prints them to a stream (stderr by
 * default) or keeps the most recent one for callers and tests.
 */
#ifndef FDC_DIAG_H
#define FDC_DIAG_H

#include <stdio.h>

enum { FDC_DIAG_SHOWN = 20, FDC_DIAG_REMEMBERED = 64 };

typedef struct fdc_diag {
  FILE *stream;              /* where lines go; NULL keeps them silent */
  int errors;                /* the first FDC_DIAG_SHOWN are printed */
  char last[1024];           /* the most recent message, as printed */
  char first[1024];          /* the first message */
  int first_is_command_line; /* the first error is the command line's */
  int out_of_memory;         /* an error said "out of memory" */
  int first_is_file;         /* the first error is a file that cannot be opened */
  /* An error identical to one already reported (the same file, line and
     words: one wrong value read by ten blocks) is counted in errors but
     not shown again, nor are the notes that follow it. */
  int distinct;                                  /* errors shown or showable */
  unsigned long remembered[FDC_DIAG_REMEMBERED]; /* hashes of the first ones */
  int repeating;                                 /* the last error was a repeat */
} fdc_diag;

void fdc_diag_init(fdc_diag *d, FILE *stream);

/* Makes text safe to print on one terminal line, in place: newline, CR and
   tab become a space; every other control character (C0, DEL, C1 U+0080 to
   U+009F) and every byte outside a well-formed UTF-8 sequence becomes '?'. */
void fdc_diag_sanitize(char *text);

/* Reports an error at file:line (line <= 0 leaves the line out, file NULL
   leaves the location out). */
void fdc_error_at(fdc_diag *d, const char *file, long line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Marks the error just reported as the command line's mistake (a --set
   value refused at the block it reached); errors reported without a file
   are the command line's already. */
void fdc_diag_blame_command_line(fdc_diag *d);

/* Marks the error just reported, if it is the first, as a file that cannot
   be opened (a missing diagram or --init file): the status is FDC_ERR_IO. */
void fdc_diag_blame_file(fdc_diag *d);

/* The exit status for a load that was refused: FDC_ERR_MEMORY if memory
   ran out, FDC_ERR_USAGE if the first error is the command line's,
   FDC_ERR_IO if it is a file that cannot be opened, FDC_ERR_DIAGRAM
   otherwise. */
int fdc_diag_status(const fdc_diag *d);

/* A note that follows an error (not counted). */
void fdc_note_at(fdc_diag *d, const char *file, long line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

#endif
