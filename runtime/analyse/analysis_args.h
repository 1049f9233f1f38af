/*
 * analysis_args.h: what the command lines of fdcrun trim (trim_command.c)
 * and fdcrun lin (lin_command.c) share: NAME=VALUE assignments, word lists,
 * setting inputs, and loading the diagram with the common options.
 */
#ifndef FDC_ANALYSIS_ARGS_H
#define FDC_ANALYSIS_ARGS_H

#include <stddef.h>

#include "cli.h"
#include "oppoint.h"

typedef struct assignment {
  const char *name; /* points into argv */
  size_t name_len;
  double value;
} assignment;

/* 0 when the option opt has its value arg; -1 after a message if not. */
int analysis_need(const char *opt, const char *arg);
/* Appends the words of text (split at commas and spaces) to *list. 0, or
   -1 out of memory. */
int analysis_add_words(char ***list, int *n, const char *text);
/* NAME=VALUE with a number, for option opt. 0, or -1 after a message. */
int analysis_parse_assignment(const char *opt, const char *arg, assignment *a);
/* Sets the inputs named in a[0..n-1] (adding each element set to touched,
   if given); 0, or -1 after a message. */
int analysis_apply_inputs(fdc_model *m, const assignment *a, int n,
                          fdc_input_list *touched);
/* Loads the diagram with the shared options (-I, --set, --init, ...),
   errors on stderr; NULL with *status set to the exit status when the
   load is refused. */
fdc_model *analysis_load(fdc_cli *cli, int *status);

#endif
