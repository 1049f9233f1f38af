/*
 * settings_check.h: checks of the run settings (an <experiment> with the
 * command line applied), each a function of its own so that whatever reads
 * the settings (runconfig.c) calls them once, before anything is run or
 * written, and locates each at where its values came from.
 *
 * Each returns 0, or -1 with a message in err that names the setting as the
 * user wrote it ("order=9: ..."); the caller adds the location.
 */
#ifndef FDC_SETTINGS_CHECK_H
#define FDC_SETTINGS_CHECK_H

#include <stddef.h>

#include "model.h"
#include "runconfig.h"

/* Tolerances ARKODE can honour: 1e-14 <= rtol <= 1, atol >= 1e-300. */
#define FDC_MIN_RTOL 1e-14
#define FDC_MAX_RTOL 1.0
#define FDC_MIN_ATOL 1e-300
int fdc_settings_check_tolerances(const fdc_run_config *x, char *err, size_t len);

/* An order the method has (ARKODE would otherwise pick another without a
   word), and no order next to a named table (the table fixes it). */
int fdc_settings_check_order(const fdc_run_config *x, char *err, size_t len);

/* Output interval and steps that a double can tell apart at the run's
   times: each at least FDC_TIME_RESOLUTION times the spacing of doubles
   near the largest time (a start of 1e16 resolves only steps of 2). */
#define FDC_TIME_RESOLUTION 1000.0
int fdc_settings_check_resolution(const fdc_run_config *x, char *err, size_t len);

/* A fixed step ARKODE would not take as given: one longer than dt-out
   (every output time ends a step, so ARKODE would shorten it) and a
   max-step beside it (a fixed step ignores the bound). */
int fdc_settings_check_steps(const fdc_run_config *x, char *err, size_t len);

/* Settings against the built model: the implicit method's dense Newton
   matrix for at most FDC_MAX_DENSE_STATES states. */
int fdc_settings_check_model(const fdc_model *m, char *err, size_t len);

/* A stop condition's exit= code: 0 or 10..125, codes that no shell and no
   user can mistake for fdcrun's own (1..8) or for a signal (126 and up). */
#define FDC_STOP_EXIT_MIN 10
#define FDC_STOP_EXIT_MAX 125
int fdc_settings_check_stop_exit(double code, char *err, size_t len);

#endif
