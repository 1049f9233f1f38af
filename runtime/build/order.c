/*
 * order.c: the evaluation order of a model's blocks (builder.h): each block
 * after the blocks it reads directly, ties in the diagram's order; a loop of
 * direct feedthrough is an error that names its blocks.
 */
#include <stdlib.h>
#include <string.h>

#include "builder.h"
#include "diag.h"

/* ---- order --------------------------------------------------------------- */

/* A binary min-heap of block indices, for sort_blocks. */
static void heap_push(int *h, int *n, int v) {
  int i = (*n)++;
  while (i > 0 && h[(i - 1) / 2] > v) {
    h[i] = h[(i - 1) / 2];
    i = (i - 1) / 2;
  }
  h[i] = v;
}

static int heap_pop(int *h, int *n) {
  int top = h[0], v = h[--(*n)], i = 0;
  for (;;) {
    int c = 2 * i + 1;
    if (c >= *n) break;
    if (c + 1 < *n && h[c + 1] < h[c]) c++;
    if (h[c] >= v) break;
    h[i] = h[c];
    i = c;
  }
  h[i] = v;
  return top;
}

int builder_sort_blocks(builder *bd) {
  fdc_model *m = bd->m;
  int n = m->nblocks;
  int *indeg = calloc((size_t)n + 1, sizeof *indeg);
  /* Edges driver -> reader for direct-feedthrough inputs; kept as counts
     and re-derived by scanning readers (diagrams are small). */
  int *first_reader = malloc(((size_t)n + 1) * sizeof(int));
  int nedges = 0;
  for (int b = 0; b < n; b++)
    for (int i = 0; i < m->blocks[b].b.nin; i++)
      if (m->blocks[b].b.direct[i] && m->blocks[b].driver[i] >= 0) nedges++;
  int *edge_to = malloc(((size_t)nedges + 1) * sizeof(int));
  int *edge_next = malloc(((size_t)nedges + 1) * sizeof(int));
  m->order = malloc(((size_t)n + 1) * sizeof(int));
  int *heap = malloc(((size_t)n + 1) * sizeof *heap), nheap = 0, tail = 0;
  if (!indeg || !first_reader || !edge_to || !edge_next || !m->order || !heap) {
    free(indeg);
    free(first_reader);
    free(edge_to);
    free(edge_next);
    free(heap);
    return builder_out_of_memory(bd);
  }
  for (int b = 0; b < n; b++)
    first_reader[b] = -1;
  int e = 0;
  for (int b = 0; b < n; b++) {
    for (int i = 0; i < m->blocks[b].b.nin; i++) {
      if (!m->blocks[b].b.direct[i] || m->blocks[b].driver[i] < 0) continue;
      int from = m->signals[m->blocks[b].driver[i]].block;
      edge_to[e] = b;
      edge_next[e] = first_reader[from];
      first_reader[from] = e;
      indeg[b]++;
      e++;
    }
  }
  /* Of the blocks whose inputs are ready, the one declared first goes
     next (a min-heap on the block index, which follows the diagram's
     order, depth first through subsystems): the order is the diagram's
     wherever the data flow leaves it free, as FDC's groups expect. */
  for (int b = 0; b < n; b++)
    if (indeg[b] == 0) heap_push(heap, &nheap, b);
  while (nheap > 0) {
    int b = heap_pop(heap, &nheap);
    m->order[tail++] = b;
    for (int k = first_reader[b]; k >= 0; k = edge_next[k])
      if (--indeg[edge_to[k]] == 0) heap_push(heap, &nheap, edge_to[k]);
  }
  free(heap);
  int rc = 0;
  int *seen = tail < n ? calloc((size_t)n + 1, sizeof *seen) : NULL;
  int *path = tail < n ? malloc(((size_t)n + 1) * sizeof *path) : NULL;
  if (tail < n && (!seen || !path)) {
    rc = builder_out_of_memory(bd);
  } else if (tail < n) {
    /* What is left holds at least one cycle: walk back along unsorted
       drivers until a block repeats. */
    int start = -1;
    for (int b = 0; b < n && start < 0; b++)
      if (indeg[b] > 0) start = b;
    int len = 0, cur = start;
    while (!seen[cur]) {
      seen[cur] = len + 1;
      path[len++] = cur;
      int next = -1;
      fdc_model_block *mb = &m->blocks[cur];
      for (int i = 0; i < mb->b.nin && next < 0; i++) {
        if (!mb->b.direct[i] || mb->driver[i] < 0) continue;
        int from = m->signals[mb->driver[i]].block;
        if (indeg[from] > 0) next = from;
      }
      cur = next;
    }
    int begin = seen[cur] - 1;
    char text[2000] = "";
    /* path runs reader -> driver; print it in the direction signals flow. */
    for (int i = len - 1; i >= begin; i--) {
      strncat(text, m->blocks[path[i]].path, sizeof text - strlen(text) - 1);
      strncat(text, " -> ", sizeof text - strlen(text) - 1);
    }
    strncat(text, m->blocks[path[len - 1]].path, sizeof text - strlen(text) - 1);
    fdc_model_block *at = &m->blocks[path[len - 1]];
    fdc_error_at(bd->diag, at->file, at->line,
                 "algebraic loop (every block on it has direct feedthrough): %s", text);
    for (int i = len - 1; i >= begin; i--)
      fdc_note_at(bd->diag, m->blocks[path[i]].file, m->blocks[path[i]].line,
                  "'%s' (%s) is on the loop", m->blocks[path[i]].path,
                  m->blocks[path[i]].b.type->name);
    rc = -1;
  }
  free(seen);
  free(path);
  free(indeg);
  free(first_reader);
  free(edge_to);
  free(edge_next);
  return rc;
}
