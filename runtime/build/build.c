/*
 * build.c: a netlist into an ordered, allocated model (see build.h).
 *
 * Signals (one per primitive output), widths, the subsystem ports' names
 * and declared widths, the state vector, init, and the run configuration;
 * the evaluation order is order.c's, the log and stop conditions
 * log_stops.c's (builder.h is what they share).
 */
#define _POSIX_C_SOURCE 200809L
#include "build.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "builder.h"
#include "instance.h"
#include "names.h"
#include "origin.h"
#include "settings_check.h"
#include "solver.h"
#include "value.h"

static char *join_path(const char *a, const char *b) {
  size_t n = strlen(a) + strlen(b) + 2;
  char *p = malloc(n);
  if (p) snprintf(p, n, "%s.%s", a, b);
  return p;
}

int builder_stop(const builder *bd) { return bd->diag->errors > MAX_ERRORS; }

/* Memory ran out: said once. -1. */
int builder_out_of_memory(builder *bd) {
  if (!bd->oom) fdc_error_at(bd->diag, bd->m->diagram_path, 0, "out of memory");
  bd->oom = 1;
  return -1;
}

static void note_block_instances(builder *bd, int b) {
  fdc_netlist_note_scope(bd->nl, bd->diag, bd->nl->blocks[b].scope);
}

/* "block.input" for messages, cut to fit buf. */
static void describe_input(const fdc_model_block *mb, int i, char *buf, size_t len) {
  char pb[64];
  snprintf(buf, len, "%s.%s", mb->path, fdc_input_name(&mb->b, i, pb, sizeof pb));
}

/* The netlist's instances become the model's blocks (moved, not copied),
   with one signal per output and each input's driving signal. */
static int take_blocks(builder *bd) {
  fdc_netlist *nl = bd->nl;
  fdc_model *m = bd->m;
  m->blocks = calloc((size_t)nl->nblocks + 1, sizeof *m->blocks);
  if (!m->blocks) return builder_out_of_memory(bd);
  int nsig = 0;
  for (int b = 0; b < nl->nblocks; b++) {
    fdc_net_block *nb = &nl->blocks[b];
    fdc_model_block *mb = &m->blocks[b];
    mb->b = nb->b;
    mb->path = nb->path;
    mb->file = nb->file;
    mb->line = nb->line;
    mb->values = nb->values;
    mb->b.t_segment = &m->t_segment;
    mb->b.seed = &m->run.seed;
    mb->signal0 = nsig;
    nsig += mb->b.nout;
    nb->path = nb->file = NULL;
    nb->values = NULL;
    nb->b.type = NULL; /* the model releases it now */
  }
  m->nblocks = nl->nblocks;
  m->signals = calloc((size_t)nsig + 1, sizeof *m->signals);
  if (!m->signals) return builder_out_of_memory(bd);
  m->nsignals = nsig;
  int rc = 0;
  for (int b = 0; b < m->nblocks; b++) {
    fdc_model_block *mb = &m->blocks[b];
    for (int o = 0; o < mb->b.nout; o++) {
      fdc_signal *sg = &m->signals[mb->signal0 + o];
      char pb[64];
      sg->name = join_path(mb->path, fdc_output_name(&mb->b, o, pb, sizeof pb));
      if (!sg->name) return builder_out_of_memory(bd);
      sg->block = b;
      sg->port = o;
    }
    for (int i = 0; i < mb->b.nin; i++) {
      const fdc_net_input *in = &nl->blocks[b].in[i];
      if (in->block < 0) {
        /* Only a netlist made by calls can get here: the diagram reader
           reports an undriven input as it follows the connections. */
        char name[300];
        describe_input(mb, i, name, sizeof name);
        fdc_error_at(bd->diag, mb->file, mb->line, "input '%s' has no driver", name);
        mb->driver[i] = -1;
        rc = -1;
        continue;
      }
      mb->driver[i] = m->blocks[in->block].signal0 + in->port;
    }
  }
  return rc;
}

static int resolve_widths(builder *bd) {
  fdc_model *m = bd->m;
  int rc = 0;
  /* An output "as wide as input k" follows that input to its driver, which
     may follow its own input, and so on. Each chain is walked once, from
     its start to a known width, and every width on it set on the way back:
     sweeping the blocks until nothing changes would take as many sweeps as
     the longest chain. state: 0 not seen, 1 on this walk, 2 done. */
  int *state = calloc((size_t)m->nsignals + 1, sizeof *state);
  int *path = malloc(((size_t)m->nsignals + 1) * sizeof *path);
  if (!state || !path) {
    free(state);
    free(path);
    return builder_out_of_memory(bd);
  }
  for (int s0 = 0; s0 < m->nsignals; s0++) {
    int n = 0, s = s0, w = 0;
    for (;;) {
      if (state[s] == 1) break; /* a loop of "same as": no width */
      const fdc_signal *sg = &m->signals[s];
      fdc_block *blk = &m->blocks[sg->block].b;
      int ow = blk->out_width[sg->port];
      if (state[s] == 2 || !FDC_IS_SAME_AS_INPUT(ow)) {
        w = FDC_IS_SAME_AS_INPUT(ow) ? 0 : ow;
        break;
      }
      state[s] = 1;
      path[n++] = s;
      int in = FDC_SAME_AS_INPUT_INDEX(ow);
      if (blk->in_width[in] != FDC_WIDTH_ANY) {
        w = blk->in_width[in];
        break;
      }
      s = m->blocks[sg->block].driver[in];
      if (s < 0) break;
    }
    for (int k = n - 1; k >= 0; k--) {
      const fdc_signal *sg = &m->signals[path[k]];
      fdc_block *blk = &m->blocks[sg->block].b;
      state[path[k]] = 2;
      if (w <= 0) continue;
      int in = FDC_SAME_AS_INPUT_INDEX(blk->out_width[sg->port]);
      if (blk->in_width[in] == FDC_WIDTH_ANY) blk->in_width[in] = w;
      w = blk->out_width[sg->port] = blk->in_width[in];
    }
  }
  free(state);
  free(path);
  for (int b = 0; b < m->nblocks; b++) {
    fdc_block *blk = &m->blocks[b].b;
    for (int i = 0; i < blk->nin; i++) {
      int s = m->blocks[b].driver[i];
      if (blk->in_width[i] != FDC_WIDTH_ANY || s < 0) continue;
      int w = m->blocks[m->signals[s].block].b.out_width[m->signals[s].port];
      if (w > 0) blk->in_width[i] = w;
    }
  }
  for (int b = 0; b < m->nblocks; b++) {
    fdc_model_block *mb = &m->blocks[b];
    fdc_block *blk = &mb->b;
    char pb[64];
    for (int o = 0; o < blk->nout; o++) {
      if (blk->out_width[o] <= 0) {
        fdc_error_at(
            bd->diag, mb->file, mb->line,
            "block '%s': the width of output '%s' cannot be determined (it follows an "
            "input whose width follows it in a loop)",
            mb->path, fdc_output_name(blk, o, pb, sizeof pb));
        note_block_instances(bd, b);
        rc = -1;
      }
      m->signals[mb->signal0 + o].width = blk->out_width[o];
    }
  }
  return rc;
}

/*
 * After a width mismatch at an input whose width the block set from its
 * parameters (a Gain's K, a StateSpace's B): the shapes of those
 * parameters, where the block is, so the user sees what to change.
 */
static void note_width_from_params(builder *bd, const fdc_model_block *mb, int input) {
  const fdc_block_type *type = mb->b.type;
  if (input >= type->ninputs && !(type->flags & FDC_VARIADIC_INPUTS)) return;
  const fdc_port_spec *spec = &type->inputs[input < type->ninputs ? input : 0];
  if (spec->width > 0) return; /* fixed by the type, not by the parameters */
  char shapes[400] = "";
  size_t n = 0;
  for (int k = 0; k < type->nparams && n < sizeof shapes; k++) {
    const fdc_value *v = &mb->values[k];
    if (type->params[k].kind != FDC_NUMBER || v->count <= 1) continue;
    n += (size_t)snprintf(shapes + n, sizeof shapes - n, "%s%s is %dx%d", n ? ", " : "",
                          type->params[k].name, v->rows, v->cols);
  }
  if (n == 0) return;
  fdc_note_at(bd->diag, mb->file, mb->line,
              "'%s' (%s) takes its widths from its parameters: %s", mb->path, type->name,
              shapes);
}

/* After a width mismatch: the written value that gave the driver its
   width, if one did (origin.h). */
static void note_width_from_value(builder *bd, const fdc_signal *sg) {
  fdc_width_source src;
  if (!fdc_width_source_find(bd->m, bd->nl, sg->block, sg->port, sg->width, &src)) return;
  fdc_note_at(bd->diag, src.origin->at.file, src.origin->at.line,
              "the width %d of '%s' is that of '%s', written here", sg->width, sg->name,
              src.origin->name);
  fdc_net_origin_note_comma(src.origin, bd->diag);
}

/*
 * Every primitive input against the width of its driver. This runs after
 * the declared subsystem port widths are checked (make_aliases), so that a
 * wrong signal fed to a subsystem is reported where the user connected it,
 * not at a connection inside a library it passes through.
 */
static int check_input_widths(builder *bd) {
  fdc_model *m = bd->m;
  int rc = 0;
  for (int b = 0; b < m->nblocks; b++) {
    fdc_model_block *mb = &m->blocks[b];
    fdc_block *blk = &mb->b;
    for (int i = 0; i < blk->nin; i++) {
      int s = mb->driver[i];
      if (s < 0) continue;
      int have = m->signals[s].width;
      /* Every driven input has its width: resolve_widths gave each
         FDC_WIDTH_ANY input its driver's, and refused any output without
         one. */
      if (blk->in_width[i] != have) {
        char name[300];
        describe_input(mb, i, name, sizeof name);
        const fdc_net_place *at = &bd->nl->blocks[b].in[i].via;
        fdc_error_at(bd->diag, at->file ? at->file : mb->file,
                     at->file ? at->line : mb->line,
                     "width mismatch: '%s' has width %d but '%s' takes width %d",
                     m->signals[s].name, have, name, blk->in_width[i]);
        note_width_from_params(bd, mb, i);
        note_width_from_value(bd, &m->signals[s]);
        rc = -1;
      }
    }
  }
  return rc;
}

static int count_dots(const char *s) {
  int n = 0;
  for (; *s; s++)
    n += *s == '.';
  return n;
}

static void free_list(char **list, int n) {
  for (int i = 0; i < n; i++)
    free(list[i]);
  free(list);
}

/* The words of text in *out (caller frees); their number, or -1 when out
   of memory. */
static int split_elements(const char *text, char ***out) {
  int n = 0, cap = 8;
  char **list = malloc((size_t)cap * sizeof *list);
  const char *c = text;
  *out = NULL;
  if (!list) return -1;
  while (*c) {
    while (*c == ' ' || *c == '\t' || *c == '\n' || *c == '\r')
      c++;
    if (!*c) break;
    const char *start = c;
    while (*c && *c != ' ' && *c != '\t' && *c != '\n' && *c != '\r')
      c++;
    if (n == cap) {
      char **grown = realloc(list, (size_t)(2 * cap) * sizeof *list);
      if (!grown) {
        free_list(list, n);
        return -1;
      }
      list = grown;
      cap *= 2;
    }
    list[n] = malloc((size_t)(c - start) + 1);
    if (!list[n]) {
      free_list(list, n);
      return -1;
    }
    memcpy(list[n], start, (size_t)(c - start));
    list[n][c - start] = '\0';
    n++;
  }
  *out = list;
  return n;
}

static int same_file(const char *a, const char *b) { return a && b && strcmp(a, b) == 0; }

/* A width error whose cause is a written value (origin.h), reported where
   the value was written, naming it and what it reaches. */
static void report_width_at_value(builder *bd, const fdc_width_source *src,
                                  const fdc_signal *sg, const char *taker, int wanted) {
  const fdc_net_origin *o = src->origin;
  fdc_error_at(bd->diag, o->at.file, o->at.line,
               "'%s' has %d values, but '%s' takes width %d (the value sets the width of "
               "'%s' as parameter '%s' of block '%s')",
               o->name, sg->width, taker, wanted, sg->name, src->param,
               bd->m->blocks[src->block].path);
  fdc_net_origin_note_comma(o, bd->diag);
}

/* A copy of from's n element names into *to; 0, or -1 out of memory. */
static int copy_elements(char **from, int n, char ***to) {
  char **list = calloc((size_t)n + 1, sizeof *list);
  if (!list) return -1;
  for (int k = 0; k < n; k++)
    if (from[k] && !(list[k] = strdup(from[k]))) {
      free_list(list, k);
      return -1;
    }
  *to = list;
  return 0;
}

/*
 * Element names carry through blocks whose output keeps an input's width
 * (Sum, Gain, Saturation, Product, ZeroOrderHold, UnitDelay, ...: types
 * whose output is FDC_SAME_AS_INPUT, at equal widths), both ways: the
 * trim value and the step summed into beaver.uaero are named de da dr df
 * as beaver.uaero is, so `--free de` and uaero.y.de mean the same on
 * every diagram of the aircraft. Repeated until nothing changes.
 */
static int carry_elements(builder *bd) {
  fdc_model *m = bd->m;
  for (int changed = 1, pass = 0; changed && pass <= m->nsignals; pass++) {
    changed = 0;
    for (int b = 0; b < m->nblocks; b++) {
      const fdc_model_block *mb = &m->blocks[b];
      const fdc_block_type *t = mb->b.type;
      for (int o = 0; o < mb->b.nout && o < t->noutputs; o++) {
        if (!FDC_IS_SAME_AS_INPUT(t->outputs[o].width)) continue;
        int first = FDC_SAME_AS_INPUT_INDEX(t->outputs[o].width), last = first;
        if (t->flags & FDC_VARIADIC_INPUTS) first = 0, last = mb->b.nin - 1;
        fdc_signal *out = &m->signals[mb->signal0 + o];
        for (int i = first; i <= last && i < mb->b.nin; i++) {
          if (mb->driver[i] < 0) continue;
          fdc_signal *in = &m->signals[mb->driver[i]];
          if (in->width != out->width || !in->elements == !out->elements) continue;
          fdc_signal *from = in->elements ? in : out, *to = in->elements ? out : in;
          if (copy_elements(from->elements, from->width, &to->elements) != 0)
            return builder_out_of_memory(bd);
          changed = 1;
        }
      }
    }
  }
  return 0;
}

/* Subsystem ports become aliases of the signals they carry. */
static int make_aliases(builder *bd) {
  fdc_model *m = bd->m;
  int rc = 0;
  /* Element names from the block types first. */
  for (int s = 0; s < m->nsignals; s++) {
    fdc_signal *sg = &m->signals[s];
    const char *el = fdc_output_elements(&m->blocks[sg->block].b, sg->port);
    if (!el) continue;
    char **names;
    int n = split_elements(el, &names);
    if (n < 0) return builder_out_of_memory(bd);
    if (n == sg->width) {
      sg->elements = names;
    } else {
      free_list(names, n);
    }
  }
  const fdc_netlist *nl = bd->nl;
  m->aliases = calloc((size_t)nl->naliases + 1, sizeof *m->aliases);
  /* Per signal: a width error already said at the value behind it. */
  unsigned char *said = calloc((size_t)m->nsignals + 1, 1);
  if (!m->aliases || !said) {
    free(said);
    return builder_out_of_memory(bd);
  }
  for (int k = 0; k < nl->naliases; k++) {
    const fdc_net_alias *na = &nl->aliases[k];
    int s = m->blocks[na->block].signal0 + na->port;
    fdc_signal *sg = &m->signals[s];
    if (na->width > 0 && na->width != sg->width) {
      rc = -1;
      /* One error for one wrong signal, however many ports it passes. */
      if (said[s]) continue;
      said[s] = 1;
      /* An inport is given the wrong width by the connection that feeds it
         (where the subsystem is used); an outport by its definition. */
      int at_via = na->inport && na->via.file;
      const fdc_net_place *at = at_via ? &na->via : &na->decl;
      /* A written value behind the width, in another file than that place
         (an x0 in the user's diagram, a port in a library): the user's
         mistake is the value, so that is where it is said. */
      fdc_width_source src;
      int valued =
          fdc_width_source_find(bd->m, bd->nl, na->block, na->port, sg->width, &src);
      if (valued && !same_file(at->file, src.origin->at.file)) {
        report_width_at_value(bd, &src, sg, na->name, na->width);
        fdc_note_at(bd->diag, na->decl.file, na->decl.line, "'%s' is declared here",
                    na->name);
        continue;
      }
      ERR(at,
          "width mismatch: port '%s' is declared with width %d but carries '%s' of "
          "width %d",
          na->name, na->width, sg->name, sg->width);
      if (at_via)
        fdc_note_at(bd->diag, na->decl.file, na->decl.line, "'%s' is declared here",
                    na->name);
      if (valued) note_width_from_value(bd, sg);
      continue;
    }
    if (na->elements) {
      char **names;
      int n = split_elements(na->elements, &names);
      if (n < 0) {
        free(said);
        return builder_out_of_memory(bd);
      }
      if (n != sg->width) {
        ERR(&na->decl, "port '%s' names %d elements but carries width %d", na->name, n,
            sg->width);
        free_list(names, n);
        rc = -1;
      } else if (!sg->elements) {
        sg->elements = names;
      } else {
        free_list(names, n);
      }
    }
    m->aliases[m->naliases].name = strdup(na->name);
    if (!m->aliases[m->naliases].name) {
      free(said);
      return builder_out_of_memory(bd);
    }
    m->aliases[m->naliases].signal = s;
    m->naliases++;
  }
  free(said);
  if (rc == 0 && carry_elements(bd) != 0) return -1;
  /* Display name: the top-most alias (fewest dots, then shortest). */
  for (int a = 0; a < m->naliases; a++) {
    fdc_signal *sg = &m->signals[m->aliases[a].signal];
    const char *cand = m->aliases[a].name;
    int dc = count_dots(cand), ds = count_dots(sg->name);
    if (dc < ds || (dc == ds && strlen(cand) < strlen(sg->name))) {
      /* Keep the block-port name reachable as an alias. */
      char *old = sg->name, *copy = strdup(cand);
      if (!copy) return builder_out_of_memory(bd);
      sg->name = copy;
      free(m->aliases[a].name);
      m->aliases[a].name = old;
    }
  }
  return rc;
}
/* ---- allocation and init ------------------------------------------------ */

/* The sampled blocks in evaluation order, and their states moved from z0
   (where init wrote them) to z. */
static int list_sampled(fdc_model *m) {
  m->sampled = calloc((size_t)m->nblocks + 1, sizeof *m->sampled);
  if (!m->sampled) return -1;
  if (m->nz > 0) memcpy(m->z, m->z0, (size_t)m->nz * sizeof(double));
  for (int k = 0; k < m->nblocks; k++) {
    fdc_model_block *mb = &m->blocks[m->order[k]];
    mb->b.z = m->z + (mb->b.z - m->z0);
    if (fdc_is_sampled(&mb->b)) m->sampled[m->nsampled++] = (fdc_sampled){&mb->b, 0, 0.0};
  }
  return 0;
}

/* The most signal values (doubles, 400 MB) and states one model holds. */
#define FDC_MAX_SIGNAL_VALUES 50000000L
#define FDC_MAX_STATES        10000000L

static int allocate(builder *bd) {
  fdc_model *m = bd->m;
  long nsig = 0, nx = 0, nz = 0;
  for (int s = 0; s < m->nsignals; s++)
    nsig += m->signals[s].width;
  for (int b = 0; b < m->nblocks; b++) {
    m->blocks[b].x_offset = (int)nx;
    nx += m->blocks[b].b.nx;
    fdc_block *blk = &m->blocks[b].b;
    if (FDC_IS_SAME_AS_INPUT(blk->nz)) /* as wide as an input, now resolved */
      blk->nz = blk->in_width[FDC_SAME_AS_INPUT_INDEX(blk->nz)];
    nz += blk->nz;
  }
  if (nsig > FDC_MAX_SIGNAL_VALUES || nx > FDC_MAX_STATES || nz > FDC_MAX_STATES) {
    /* Located at the block that holds the most of what is over its limit. */
    int what = nsig > FDC_MAX_SIGNAL_VALUES ? 0 : nx > FDC_MAX_STATES ? 1 : 2;
    static const char *const names[] = {"signal values", "states", "discrete states"};
    const long total[] = {nsig, nx, nz};
    int widest = 0;
    long most = -1;
    for (int b = 0; b < m->nblocks; b++) {
      long held = what == 1 ? m->blocks[b].b.nx : what == 2 ? m->blocks[b].b.nz : 0;
      for (int o = 0; what == 0 && o < m->blocks[b].b.nout; o++)
        held += m->signals[m->blocks[b].signal0 + o].width;
      if (held > most) most = held, widest = b;
    }
    const fdc_model_block *w = &m->blocks[widest];
    fdc_error_at(bd->diag, w->file, w->line,
                 "the diagram is too large: %ld %s, more than the %ld fdcrun allows "
                 "(block '%s' alone has %ld)",
                 total[what], names[what],
                 what == 0 ? FDC_MAX_SIGNAL_VALUES : FDC_MAX_STATES, w->path, most);
    return -1;
  }
  m->nsig = (int)nsig;
  m->nx = (int)nx;
  m->sig = calloc((size_t)nsig + 1, sizeof(double));
  m->x0 = calloc((size_t)nx + 1, sizeof(double));
  m->work_x = calloc((size_t)nx + 1, sizeof(double));
  m->work_dx = calloc((size_t)nx + 1, sizeof(double));
  m->state_names = calloc((size_t)nx + 1, sizeof(char *));
  m->nz = (int)nz;
  m->z0 = calloc((size_t)nz + 1, sizeof(double));
  m->z = calloc((size_t)nz + 1, sizeof(double));
  if (!m->sig || !m->x0 || !m->work_x || !m->work_dx || !m->state_names || !m->z0 ||
      !m->z)
    return builder_out_of_memory(bd);
  /* Every signal in a buffer of its own (the plan may move some). */
  long off = 0;
  for (int s = 0; s < m->nsignals; s++) {
    m->signals[s].data = m->sig + off;
    off += m->signals[s].width;
  }
  fdc_model_bind_ports(m);
  long z_offset = 0;
  for (int b = 0; b < m->nblocks; b++) {
    fdc_model_block *mb = &m->blocks[b];
    mb->b.x = m->x0 + mb->x_offset;
    mb->b.dx = m->work_dx + mb->x_offset;
    mb->b.z = m->z0 + z_offset; /* init writes the initial values here */
    z_offset += mb->b.nz;
  }
  int rc = 0;
  int nstateful = 0, nevented = 0;
  m->stateful = malloc(((size_t)m->nblocks + 1) * sizeof(int));
  m->evented = malloc(((size_t)m->nblocks + 1) * sizeof(int));
  if (!m->stateful || !m->evented) return builder_out_of_memory(bd);
  for (int k = 0; k < m->nblocks; k++) {
    int b = m->order[k];
    fdc_model_block *mb = &m->blocks[b];
    if (mb->b.type->init && mb->b.type->init(&mb->b, m->x0 + mb->x_offset) != 0) {
      fdc_error_at(bd->diag, mb->file, mb->line, "block '%s' (%s): %s", mb->path,
                   mb->b.type->name,
                   mb->b.message[0] ? mb->b.message : "refused to start");
      note_block_instances(bd, b);
      rc = -1;
    }
    if (mb->b.nx > 0) m->stateful[nstateful++] = b;
    if (mb->b.type->next_event) m->evented[nevented++] = b;
    for (int i = 0; i < mb->b.nx; i++) {
      char *name;
      if (fdc_states_are_output(mb)) {
        name = fdc_element_name_dup(&m->signals[mb->signal0], i);
      } else {
        size_t len = strlen(mb->path) + 16; /* ".x[k]" */
        name = malloc(len);
        if (name) snprintf(name, len, "%s.x[%d]", mb->path, i + 1);
      }
      if (!name) return builder_out_of_memory(bd);
      m->state_names[mb->x_offset + i] = name;
    }
  }
  m->nstateful = nstateful;
  m->nevented = nevented;
  if (list_sampled(m) != 0) return builder_out_of_memory(bd);
  return rc;
}
/* ---- entry ----------------------------------------------------------------- */

/* The run's settings against the built model (settings_check.h). */
static int settings_fit_model(builder *bd) {
  char err[400];
  if (fdc_settings_check_model(bd->m, err, sizeof err) == 0) return 0;
  fdc_error_at(bd->diag, bd->m->diagram_path, 0, "%s", err);
  return -1;
}

/* The sampled blocks' first outputs at the start, so that what reads the
   built model (trim, lin) sees them held; a run starts them again. */
static int first_samples(builder *bd) {
  fdc_model *m = bd->m;
  if (m->nsampled == 0 || fdc_model_start_samples(m, m->run.start, m->x0) == FDC_BLOCK_OK)
    return 0;
  const fdc_model_block *mb = (const fdc_model_block *)m->failed; /* b comes first */
  fdc_error_at(bd->diag, mb->file, mb->line, "block '%s' (%s): at the start: %s",
               mb->path, mb->b.type->name,
               mb->b.message[0] ? mb->b.message : "refused to start");
  return -1;
}

fdc_model *fdc_build(fdc_netlist *nl, const fdc_build_options *opt, fdc_diag *diag) {
  static const fdc_build_options none = {0};
  builder bdv;
  builder *bd = &bdv;
  memset(bd, 0, sizeof *bd);
  bd->nl = nl;
  bd->opt = opt ? opt : &none;
  bd->diag = diag;
  bd->m = calloc(1, sizeof *bd->m);
  fdc_model *m = bd->m;
  if (!m) {
    fdc_error_at(diag, nl->path, 0, "out of memory");
    return NULL;
  }
  m->diagram_path = strdup(nl->path);
  int rc = m->diagram_path ? take_blocks(bd) : builder_out_of_memory(bd);
  if (rc == 0) rc = resolve_widths(bd);
  if (rc == 0) rc = make_aliases(bd);
  if (rc == 0) rc = check_input_widths(bd);
  if (rc == 0) rc = builder_sort_blocks(bd);
  if (rc == 0) rc = allocate(bd);
  if (rc == 0 && fdc_plan_make(m, bd->opt->plan) != 0) rc = builder_out_of_memory(bd);
  if (rc == 0 && fdc_model_index_names(m) != 0) rc = builder_out_of_memory(bd);
  if (rc == 0) rc = fdc_run_config_make(&m->run, nl, bd->opt->run, diag);
  if (rc == 0) rc = settings_fit_model(bd);
  if (rc == 0) rc = builder_read_log(bd);
  if (rc == 0) rc = builder_read_stops(bd);
  if (rc == 0) rc = first_samples(bd);
  if (rc != 0 || diag->errors) {
    fdc_model_free(m);
    return NULL;
  }
  return m;
}

fdc_model *fdc_model_load(const char *path, const char *const *lib_dirs, int nlib_dirs,
                          const fdc_build_options *opt, fdc_diag *diag) {
  fdc_loader l;
  fdc_netlist nl;
  memset(&nl, 0, sizeof nl);
  fdc_model *m = NULL;
  if (fdc_loader_load(&l, path, lib_dirs, nlib_dirs, diag) == 0 &&
      fdc_netlist_from_xml(&nl, &l, opt ? opt->overrides : NULL,
                           opt ? opt->noverrides : 0, diag) == 0)
    m = fdc_build(&nl, opt, diag);
  fdc_netlist_free(&nl);
  fdc_loader_free(&l);
  return m;
}
