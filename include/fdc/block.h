/*
 * fdc/block.h: the contract between the fdc runtime and a block type
 * (contract 2).
 *
 * A block type is a static description (ports, parameters, state counts,
 * direct feedthrough, hints) plus a handful of functions. The runtime owns
 * every buffer: it parses the parameters, resolves port widths, wires each
 * input to its driver's output buffer and hands the block slices of the
 * state, state-derivative and sampled-state vectors. While the solver
 * runs, a block only reads its inputs, parameters and states and writes
 * its outputs, derivatives or sampled states; it allocates nothing. It
 * reads b->u, b->y, b->x, b->dx and b->z afresh in each call and keeps
 * none of them: the runtime may point them elsewhere between calls (an
 * output straight into the solver's derivative vector, say). So output()
 * writes every element of every output and never reads what y held
 * before: y may point into the solver's dx, which holds whatever the
 * solver left there, not the block's last output.
 *
 * Life of a block instance:
 *   setup(b)          shapes from parameters: number of inputs (variadic
 *                     types), port widths, number of states (b->nx) and
 *                     of sampled states (b->nz), feedthrough, and the
 *                     sample time (b->sample_period, b->sample_offset).
 *   init(b, x0)       widths are all known: validate, prepare work data,
 *                     write the initial state into x0[0 .. nx-1] and the
 *                     initial sampled state into b->z[0 .. nz-1].
 *   output(b, t)      y = g(t, x, z, u)        (every evaluation; for a
 *                                               sampled block see below)
 *   derivative(b, t)  dx = f(t, x, u)          (blocks with states)
 *   update(b, t)      z = h(t, z, u)           (sampled blocks, at hits)
 *   next_event(b, t)  the next time > t at which this block is
 *                     discontinuous; the solver stops there and restarts.
 *   release(b)        frees what init made.
 *
 * Status. output, derivative and update return an fdc_block_status:
 *   FDC_BLOCK_OK     all is well.
 *   FDC_BLOCK_RETRY  a value is outside the block's valid domain (a
 *                    non-positive temperature, a zero airspeed): inside
 *                    the solver's right-hand side the solver is asked to
 *                    retry with a smaller step (SUNDIALS' recoverable
 *                    error); if the run fails in the end, its message
 *                    names the block and the reason. Anywhere else
 *                    (initial outputs, output rows, trim, linearisation,
 *                    sample hits) a retry is a failure.
 *   FDC_BLOCK_FAIL   stop: the message is shown located at the block's
 *                    element and the run ends as a failed simulation.
 * The reason goes in b->message: `return fdc_block_retry(b, "...")` or
 * `return fdc_block_fail(b, "...")` set it and return the status.
 *
 * Sampled (discrete) states. A block whose setup sets b->sample_period > 0
 * is sampled, with hits at t_k = sample_offset + k * sample_period
 * (k = 0, 1, ...; those at or after the start). The runtime
 *   - calls its output() once at the start, to give y a first value, and
 *     then only at its hits, holding y in between (nothing else writes
 *     its output buffer: a sampled block's output is never aliased);
 *   - at a hit t_k, once every output at t_k is computed (in evaluation
 *     order, continuous blocks and the sampled blocks hit at t_k), calls
 *     update() of the blocks hit at t_k in evaluation order, which write
 *     z from z and u(t_k);
 *   - makes every hit an event: the solver stops exactly at t_k and
 *     restarts there, as for next_event.
 * An output row at a hit time shows the values after the hit's outputs
 * (Simulink's convention): a zero-order hold shows u(t_k) at t_k, a unit
 * delay u(t_{k-1}). A sampled block declares direct feedthrough as any
 * block does: a unit delay's input is not direct (its output is z), so
 * it breaks algebraic loops. The type's ndiscrete is the fixed count of
 * sampled states (setup may change b->nz); b->z is the runtime's storage.
 *
 * Hints. The flags FDC_OUTPUT_IS_PARAMETER, FDC_OUTPUT_IS_INPUTS,
 * FDC_STATES_ARE_OUTPUT, FDC_DERIVATIVE_IS_INPUT and b->output_is_input
 * are promises a block makes about what its functions compute. The
 * runtime may use them to skip a call or share a buffer, or ignore them
 * (a reference plan runs every block and gives every signal its own
 * buffer): the functions must compute the same thing either way.
 *
 * Tables. Port and parameter tables are written with index enums and
 * designated initializers, and their counts with FDC_COUNT:
 *   enum { IN_X, IN_U };
 *   static const fdc_port_spec inputs[] = {
 *       [IN_X] = {.name = "x", .width = 12, .direct = 1, .doc = "..."},
 *       [IN_U] = {.name = "u", .width = 2, .direct = 1, .doc = "..."},
 *   };
 *   ... .inputs = inputs, .ninputs = FDC_COUNT(inputs), ...
 * and the code reads b->u[IN_X], b->p[P_K], never a bare index.
 *
 * A generic block type lives in blocks/core/<Name>.c, one of FDC's
 * aircraft blocks in blocks/fdc/<Name>.c, as `const fdc_block_type
 * fdc_block_<Name>`; the build registers every such file, and the file's
 * leading comment (equations, ports, parameters) is what `fdcrun help
 * <Name>` prints. A program linking libfdc adds its own types with
 * fdc_register_block_type (fdc/registry.h).
 *
 * Discontinuous sources (Step, Pulse, ...) choose their branch from
 * *b->t_segment, the start time of the current integration segment, not
 * from t: the solver splits segments exactly at event times, so within a
 * segment the block is smooth and the jump is never smeared across a step.
 */
#ifndef FDC_BLOCK_H
#define FDC_BLOCK_H

#ifdef __cplusplus
extern "C" {
#endif

/* Most ports a block may have on either side. */
#define FDC_MAX_PORTS 32
/* Widest port a block may declare or be given. */
#define FDC_MAX_WIDTH 100000

/* Input width: take whatever width the driver has. */
#define FDC_WIDTH_ANY (-1)
/* Output width: equal to the (resolved) width of input k. */
#define FDC_SAME_AS_INPUT(k)       (-100 - (k))
#define FDC_IS_SAME_AS_INPUT(w)    ((w) <= -100)
#define FDC_SAME_AS_INPUT_INDEX(w) (-100 - (w))

/* The number of entries of a table: a port or parameter count. */
#define FDC_COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* What output, derivative and update return (see the top comment). */
typedef enum fdc_block_status {
  FDC_BLOCK_OK = 0,
  FDC_BLOCK_RETRY = 1,
  FDC_BLOCK_FAIL = -1
} fdc_block_status;

/* Parameter shape: any number of rows or columns. */
#define FDC_ANY_SIZE (-1)

typedef struct fdc_port_spec {
  const char *name;
  int width;            /* fixed width, FDC_WIDTH_ANY or FDC_SAME_AS_INPUT */
  const char *elements; /* space-separated element names, or NULL */
  int direct;           /* inputs only: 1 if some output depends on it at
                           the same instant (direct feedthrough) */
  const char *doc;
} fdc_port_spec;

/*
 * FDC_FILE is text naming a file the block reads. The runtime resolves it
 * before setup: relative to the file the value is written in, it must lie
 * inside the diagram's directory tree or a library (-I) directory and be
 * a regular file within the size limit; the block gets the real path.
 */
typedef enum fdc_param_kind { FDC_NUMBER = 0, FDC_TEXT = 1, FDC_FILE = 2 } fdc_param_kind;

/*
 * A parameter's required shape. rows == 1 with a fixed cols == n means a
 * vector of n values, accepted as a row or a column. FDC_ANY_SIZE leaves
 * a dimension free; a block checks finer constraints in setup.
 */
typedef struct fdc_param_spec {
  const char *name;
  fdc_param_kind kind;
  int rows, cols;
  const char *default_value; /* text form; NULL means the parameter is required */
  const char *unit;
  const char *doc;
} fdc_param_spec;

/* A parsed parameter value. Numbers are stored row by row. */
typedef struct fdc_value {
  int rows, cols;
  int count;        /* rows * cols */
  const double *v;  /* FDC_NUMBER: count values; NULL for FDC_TEXT */
  const char *text; /* the text as written (both kinds) */
} fdc_value;

typedef struct fdc_block fdc_block;
typedef struct fdc_block_type fdc_block_type;

struct fdc_block {
  const fdc_block_type *type;
  const char *path; /* full dotted path in the flattened diagram */

  int nin, nout, nx;
  int in_width[FDC_MAX_PORTS];
  int out_width[FDC_MAX_PORTS];
  unsigned char direct[FDC_MAX_PORTS]; /* per input; set from the spec,
                                          setup may clear or set it */

  const double *u[FDC_MAX_PORTS]; /* input i: in_width[i] values */
  double *y[FDC_MAX_PORTS];       /* output i: out_width[i] values */
  const double *x;                /* nx states */
  double *dx;                     /* nx derivatives */

  int nz;    /* sampled states (set from the type's ndiscrete; setup may
                change it, or set FDC_SAME_AS_INPUT(k): as many as input
                k's resolved width) */
  double *z; /* nz sampled states: the runtime's storage, written by init
                (the initial values) and update */
  /* Set by setup for a sampled block: hits at sample_offset + k *
     sample_period; a period of 0 means the block is not sampled. */
  double sample_period, sample_offset;

  const fdc_value *p; /* parameters, in the order of type->params */
  void *work;         /* block-owned data made by init */
  /* A hint (see the top comment): init may set this when, for these
     parameters, output 0 is input 0 unchanged (an xfix that fixes
     nothing): the runtime may then point the output at the input's values
     and skip output(). */
  int output_is_input;
  const double *t_segment; /* start of the current integration segment */
  /* The experiment's random seed (<experiment seed>, --seed), for noise
     blocks: read it at run time (in output or update), not in setup or
     init, which run before the command line's seed is known. */
  const unsigned long long *seed;
  /* The model's store of shared data (fdc_block_shared), set by the
     runtime before setup. */
  struct fdc_shared_store *shared;

  char message[256]; /* set by fdc_block_fail and fdc_block_retry */
};

/* Flags in fdc_block_type.flags. FDC_STATES_ARE_OUTPUT,
   FDC_OUTPUT_IS_PARAMETER, FDC_OUTPUT_IS_INPUTS and FDC_DERIVATIVE_IS_INPUT
   are hints: the runtime may use or ignore them, so the block's functions
   compute the same values as the shortcut would. */
enum {
  /* The type has one input spec used as a pattern: setup sets nin and the
     ports are named <spec name>1 .. <spec name>N. */
  FDC_VARIADIC_INPUTS = 1u << 0,
  /* Same for outputs. */
  FDC_VARIADIC_OUTPUTS = 1u << 1,
  /* Output 0 is the states, unchanged (an integrator): a state takes the
     name of that output's element, and the runtime may copy the states
     there itself and skip output(). */
  FDC_STATES_ARE_OUTPUT = 1u << 2,
  /* Output 0 is parameter 0's values, unchanged (a Constant): the runtime
     may point the output at the parameter's storage and skip output(). */
  FDC_OUTPUT_IS_PARAMETER = 1u << 3,
  /* Output 0 is the inputs one after another (a Mux): the runtime may have
     the drivers write straight into it and skip output(). */
  FDC_OUTPUT_IS_INPUTS = 1u << 4,
  /* The derivatives are input 0, unchanged (an integrator): the runtime
     may copy them itself and skip derivative(). */
  FDC_DERIVATIVE_IS_INPUT = 1u << 5,
  /* setup may make the block sampled (a Ts parameter) even when the
     type's ndiscrete is 0: the type has an update function. */
  FDC_MAY_SAMPLE = 1u << 6,
  /* setup may give the block states even when the type's nstates is 0:
     the type has a derivative function. */
  FDC_MAY_HAVE_STATES = 1u << 7
};

struct fdc_block_type {
  const char *name;    /* as written in a diagram's type attribute */
  const char *summary; /* one line for `fdcrun blocks` */
  /* The description `fdcrun help` prints (equations, ports, parameters).
     A built-in type leaves it NULL: its file's leading comment is used. */
  const char *help;

  const fdc_port_spec *inputs;
  int ninputs;
  const fdc_port_spec *outputs;
  int noutputs;
  const fdc_param_spec *params;
  int nparams;
  int nstates;   /* fixed state count; setup may change b->nx */
  int ndiscrete; /* fixed sampled-state count; setup may change b->nz */
  unsigned flags;

  int (*setup)(fdc_block *b);                             /* optional */
  int (*init)(fdc_block *b, double *x0);                  /* optional */
  fdc_block_status (*output)(fdc_block *b, double t);     /* required */
  fdc_block_status (*derivative)(fdc_block *b, double t); /* when nx > 0 */
  fdc_block_status (*update)(fdc_block *b, double t);     /* when sampled */
  double (*next_event)(const fdc_block *b, double t);     /* optional */
  void (*release)(fdc_block *b);                          /* optional */
};

/*
 * Records why setup or init refused the block (shown located at the
 * block's element) and returns -1, so a block can write
 *   return fdc_block_fail(b, "K must be square, got %dx%d", r, c);
 */
int fdc_block_fail(fdc_block *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/*
 * Records why output, derivative or update found a value outside the
 * block's domain and returns FDC_BLOCK_RETRY:
 *   if (T <= 0) return fdc_block_retry(b, "temperature %g K at H = %g m", T, H);
 */
int fdc_block_retry(fdc_block *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/*
 * Read-only data that many instances share, such as the parsed table of
 * a data file that every instance of a subsystem reads: the first block
 * of a model asking with this key and make function gets what make(b,
 * key) returns; every later one gets the same pointer without make being
 * called again (or, when make failed, NULL with the same b->message). The
 * model owns the data: it calls drop(data) after every block's release,
 * so a block may keep the pointer in b->work but never frees it. make
 * returns NULL after fdc_block_fail. Call it from setup or init; a
 * FDC_FILE parameter's text (the file's real path) makes a good key.
 */
const void *fdc_block_shared(fdc_block *b, const char *key,
                             void *(*make)(fdc_block *b, const char *key),
                             void (*drop)(void *data));

#ifdef __cplusplus
}
#endif
#endif
