/* options.c: the command-line parser of fdcrun (see options.h). */
#define _GNU_SOURCE /* getopt_long */
#include "options.h"

#include "suggest.h"

#include <getopt.h>
#include <stdlib.h>
#include <string.h>

/* Long options get codes above every short letter, so that the code
   says which entry was met. */
#define LONG_BASE 256

typedef struct entry {
  const fdc_option *opt;
  void *ctx;
} entry;

typedef struct parser {
  const char *command;
  entry *entries;
  int n;
} parser;

int fdc_options_count(const fdc_option *table) {
  int n = 0;
  while (table && (table[n].name || table[n].letter))
    n++;
  return n;
}

/* Every message of fdcrun starts "fdcrun: " (scripts and the tests rely on
   it); the command is named in the hint to its help. */
static void prefix(const parser *p) {
  (void)p;
  fprintf(stderr, "fdcrun: ");
}

static const char *long_name(int i, const void *ctx) {
  const parser *p = ctx;
  return p->entries[i].opt->name ? p->entries[i].opt->name : "";
}

/* The error for an option nobody knows; text is what the user wrote. */
static int unknown(const parser *p, const char *text) {
  char name[80];
  size_t len = strcspn(text, "=");
  snprintf(name, sizeof name, "%.*s", (int)(len < 70 ? len : 70), text);
  const char *near = NULL;
  if (strncmp(name, "--", 2) == 0 && name[2])
    near = fdc_nearest_name(name + 2, p->n, long_name, p);
  prefix(p);
  if (near && *near)
    fprintf(stderr, "unknown option '%s' (did you mean '--%s'?)\n", name, near);
  else
    fprintf(stderr, "unknown option '%s' (see fdcrun%s%s --help)\n", name,
            p->command ? " " : "", p->command ? p->command : "");
  return -1;
}

static const entry *by_letter(const parser *p, int c) {
  for (int i = 0; i < p->n; i++)
    if (p->entries[i].opt->letter == c) return &p->entries[i];
  return NULL;
}

static const entry *by_code(const parser *p, int c) {
  if (c >= LONG_BASE && c < LONG_BASE + p->n) return &p->entries[c - LONG_BASE];
  return c > 0 && c < LONG_BASE ? by_letter(p, c) : NULL;
}

static void spelling(const fdc_option *o, char *buf, size_t size) {
  if (o->name)
    snprintf(buf, size, "--%s", o->name);
  else
    snprintf(buf, size, "-%c", o->letter);
}

/* getopt_long also takes an unambiguous prefix (--sto for --stop); fdcrun
   asks for the whole name, as it always has. */
static int spelled_out(const char *text, const char *name) {
  size_t len = strlen(name);
  return strncmp(text, "--", 2) == 0 && strncmp(text + 2, name, len) == 0 &&
         (text[2 + len] == '\0' || text[2 + len] == '=');
}

static int run(parser *p, struct option *longs, const char *shorts, int argc, char **argv,
               fdc_option_positional positional, void *pctx) {
  optind = 0; /* glibc: start afresh, whatever ran before */
  opterr = 0;
  for (;;) {
    int before = optind > 0 ? optind : 1;
    int index = -1;
    int c = getopt_long(argc, argv, shorts, longs, &index);
    if (c == -1) break;
    if (c == 1) {
      if (positional(pctx, optarg) < 0) return -1;
      continue;
    }
    if (c == 'h' && !by_letter(p, 'h')) return 1;
    if (c == '?') {
      const entry *e = optopt ? by_code(p, optopt) : NULL;
      if (e && optopt >= LONG_BASE) {
        prefix(p);
        fprintf(stderr, "--%s takes no value\n", e->opt->name);
        return -1;
      }
      if (optopt && optopt < LONG_BASE) {
        char text[3] = {'-', (char)optopt, '\0'};
        return unknown(p, text);
      }
      return unknown(p, argv[optind > 1 ? optind - 1 : 1]);
    }
    if (c == ':') {
      /* As the user wrote it: -o or --output. */
      const char *text = argv[optind > 1 ? optind - 1 : 1];
      prefix(p);
      fprintf(stderr, "%.*s needs a value\n", (int)strcspn(text, "="), text);
      return -1;
    }
    if (c >= LONG_BASE + p->n) return 1; /* --help */
    const entry *e = by_code(p, c);
    if (!e) return unknown(p, argv[before]);
    if (c >= LONG_BASE && !spelled_out(argv[before], e->opt->name))
      return unknown(p, argv[before]);
    char name[80];
    spelling(e->opt, name, sizeof name);
    if (e->opt->set(e->ctx, name, e->opt->value ? optarg : NULL) < 0) return -1;
  }
  /* After "--", everything is positional. */
  for (int i = optind; i < argc; i++)
    if (positional(pctx, argv[i]) < 0) return -1;
  return 0;
}

int fdc_options_parse(const char *command, const fdc_option_group *groups, int ngroups,
                      int argc, char **argv, fdc_option_positional positional,
                      void *positional_ctx) {
  parser p = {command, NULL, 0};
  int total = 0;
  for (int g = 0; g < ngroups; g++)
    total += fdc_options_count(groups[g].table);
  p.entries = malloc((size_t)(total + 1) * sizeof *p.entries);
  struct option *longs = malloc((size_t)(total + 2) * sizeof *longs);
  char *shorts = malloc((size_t)(2 * total + 6));
  if (!p.entries || !longs || !shorts) {
    free(p.entries);
    free(longs);
    free(shorts);
    fprintf(stderr, "fdcrun: out of memory\n");
    return -1;
  }
  /* "-": positional arguments come back in place; ":": a missing value
     is told apart from an unknown option. */
  size_t ns = 0;
  shorts[ns++] = '-';
  shorts[ns++] = ':';
  int nl = 0;
  for (int g = 0; g < ngroups; g++) {
    const fdc_option *t = groups[g].table;
    for (int i = 0; i < fdc_options_count(t); i++) {
      const fdc_option *o = &t[i];
      int code = LONG_BASE + p.n;
      p.entries[p.n].opt = o;
      p.entries[p.n].ctx = groups[g].ctx;
      p.n++;
      if (o->name) {
        longs[nl].name = o->name;
        longs[nl].has_arg = o->value ? required_argument : no_argument;
        longs[nl].flag = NULL;
        longs[nl].val = code;
        nl++;
      }
      if (o->letter) {
        shorts[ns++] = o->letter;
        if (o->value) shorts[ns++] = ':';
      }
    }
  }
  longs[nl] = (struct option){"help", no_argument, NULL, LONG_BASE + p.n};
  longs[nl + 1] = (struct option){NULL, 0, NULL, 0};
  shorts[ns++] = 'h';
  shorts[ns] = '\0';
  int rc = run(&p, longs, shorts, argc, argv, positional, positional_ctx);
  free(p.entries);
  free(longs);
  free(shorts);
  return rc;
}

void fdc_options_help(FILE *out, const fdc_option *table) {
  for (int i = 0; i < fdc_options_count(table); i++) {
    const fdc_option *o = &table[i];
    char head[80];
    int len;
    if (o->name && o->letter)
      len = snprintf(head, sizeof head, "-%c, --%s", o->letter, o->name);
    else if (o->name)
      len = snprintf(head, sizeof head, "--%s", o->name);
    else
      len = snprintf(head, sizeof head, "-%c", o->letter);
    if (o->value && len >= 0 && (size_t)len < sizeof head)
      snprintf(head + len, sizeof head - (size_t)len, " %s", o->value);
    fprintf(out, "  %-24s %s\n", head, o->help);
  }
}
