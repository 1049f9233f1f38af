/*
 * options.h: fdcrun's command-line parser. Each command describes its
 * options in a table; the same table drives getopt_long and prints the
 * command's option list. `--name=VALUE` and `--name VALUE` are the same;
 * an unknown option is answered with the nearest name.
 */
#ifndef FDC_OPTIONS_H
#define FDC_OPTIONS_H

#include <stdio.h>

/* Applies one option: opt is its spelling ("--stop", or "-I" when it has
   no long name), arg its value (NULL for a flag). Returns a negative
   number after printing an error, anything else when it was taken. */
typedef int (*fdc_option_set)(void *ctx, const char *opt, const char *arg);

typedef struct fdc_option {
  const char *name;  /* long name without the dashes, or NULL */
  char letter;       /* short letter, or 0 */
  const char *value; /* the value's name in the help ("T"), NULL for a flag */
  const char *help;  /* one line */
  fdc_option_set set;
} fdc_option;
/* A table ends with an entry whose name and letter are both 0. */

/* One table and the context its handlers get. */
typedef struct fdc_option_group {
  const fdc_option *table;
  void *ctx;
} fdc_option_group;

/* Called with each positional argument, in order; negative: stop (after
   printing an error). */
typedef int (*fdc_option_positional)(void *ctx, const char *arg);

/*
 * Parses argv[1..argc-1] (argv[0] is the command's or program's name)
 * against the groups' tables; -h and --help are always known. command
 * names the command in messages ("trim"), NULL for the plain run.
 * Positional arguments keep their place among the options. Returns 0,
 * 1 when help was asked for, or -1 after printing an error (a bad
 * command line: exit 2).
 */
int fdc_options_parse(const char *command, const fdc_option_group *groups, int ngroups,
                      int argc, char **argv, fdc_option_positional positional,
                      void *positional_ctx);

/* The number of options in a table. */
int fdc_options_count(const fdc_option *table);

/* Prints one line per option of the table ("  --stop T   stop time [s]"). */
void fdc_options_help(FILE *out, const fdc_option *table);

#endif
