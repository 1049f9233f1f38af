/*
 * fdc/status.h: status codes returned by the fdc library and the exit
 * codes of fdcrun (which are the same numbers).
 */
#ifndef FDC_STATUS_H
#define FDC_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum fdc_status {
  FDC_OK = 0,
  FDC_ERR_USAGE = 2,     /* bad command line */
  FDC_ERR_DIAGRAM = 3,   /* the diagram (or a file it uses) is invalid */
  FDC_ERR_SOLVER = 4,    /* the simulation failed part way; output kept */
  FDC_ERR_IO = 5,        /* a file could not be read or written */
  FDC_ERR_NO_TRIM = 6,   /* no steady state found */
  FDC_ERR_INTERRUPT = 7, /* stopped by a signal (Ctrl-C); output kept */
  FDC_ERR_MEMORY = 8
} fdc_status;

/* A short English phrase for a status ("invalid diagram", ...). */
const char *fdc_status_text(int status);

#ifdef __cplusplus
}
#endif
#endif
