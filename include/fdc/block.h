/*
 * fdc/block.h: the contract between the fdc runtime and a block type.
 *
 * A block type is a static description (ports, parameters, state count,
 * direct feedthrough) plus a handful of functions. The runtime owns every
 * buffer: it parses the parameters, resolves port widths, wires each input
 * to its driver's output buffer and hands the block slices of the state and
 * state-derivative vectors. While the solver runs, a block only reads its
 * inputs, parameters and states and writes its outputs or derivatives; it
 * allocates nothing. It reads b->u, b->y, b->x and b->dx afresh in each
 * call and keeps none of them: the runtime may point them elsewhere between
 * calls (an output straight into the solver's derivative vector, say).
 * So output() writes every element of every output and never reads what
 * y held before: y may point into the solver's dx, which holds whatever
 * the solver left there, not the block's last output.
 *
 * Life of a block instance:
 *   setup(b)          shapes from parameters: number of inputs (variadic
 *                     types), port widths, number of states, feedthrough.
 *   init(b, x0)       widths are all known: validate, prepare work data,
 *                     write the initial state into x0[0 .. nx-1].
 *   output(b, t)      y = g(t, x, u)           (every evaluation)
 *   derivative(b, t)  dx = f(t, x, u)          (blocks with states)
 *   next_event(b, t)  the next time > t at which this block is
 *                     discontinuous; the solver stops there and restarts.
 *   release(b)        frees what init made.
 *
 * A block type lives in blocks/<Name>.c as `const fdc_block_type
 * fdc_block_<Name>`; the build registers every such file, and the file's
 * leading comment (equations, ports, parameters) is what `fdcrun help
 * <Name>` prints.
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

  const fdc_value *p; /* parameters, in the order of type->params */
  void *work;         /* block-owned data made by init */
  /* init may set this when, for these parameters, output 0 is input 0
     unchanged (an xfix that fixes nothing): the runtime may then point the
     output at the input's values and skip output(). */
  int output_is_input;
  const double *t_segment; /* start of the current integration segment */

  char message[256]; /* set by fdc_block_fail */
};

/* Flags in fdc_block_type.flags */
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
  FDC_DERIVATIVE_IS_INPUT = 1u << 5
};

struct fdc_block_type {
  const char *name;    /* as written in a diagram's type attribute */
  const char *summary; /* one line for `fdcrun blocks` */

  const fdc_port_spec *inputs;
  int ninputs;
  const fdc_port_spec *outputs;
  int noutputs;
  const fdc_param_spec *params;
  int nparams;
  int nstates; /* fixed state count; setup may change b->nx */
  unsigned flags;

  int (*setup)(fdc_block *b);                         /* optional */
  int (*init)(fdc_block *b, double *x0);              /* optional */
  void (*output)(fdc_block *b, double t);             /* required */
  void (*derivative)(fdc_block *b, double t);         /* required when nx > 0 */
  double (*next_event)(const fdc_block *b, double t); /* optional */
  void (*release)(fdc_block *b);                      /* optional */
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

#ifdef __cplusplus
}
#endif
#endif
