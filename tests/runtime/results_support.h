/*
 * results_support.h: reading back the pictures and files fdc writes, for
 * the tests of plots, diagram pictures and MAT files: PNG decoded with
 * libpng, SVG parsed with libxml2, PDF pages counted.
 */
#ifndef FDC_RESULTS_SUPPORT_H
#define FDC_RESULTS_SUPPORT_H

#include <dirent.h>
#include <png.h>

#include <libxml/parser.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>

#include "rt_support.h"

/* An RGB picture. */
typedef struct rs_image {
  int w, h;
  unsigned char *rgb; /* h rows of w * 3 bytes */
} rs_image;

/* Decodes a PNG file (fails the test if it is not one). */
static inline rs_image rs_read_png(const char *path) {
  png_image img;
  memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  assert_true(png_image_begin_read_from_file(&img, path));
  img.format = PNG_FORMAT_RGB;
  rs_image out = {(int)img.width, (int)img.height, NULL};
  out.rgb = malloc(PNG_IMAGE_SIZE(img));
  assert_non_null(out.rgb);
  assert_true(png_image_finish_read(&img, NULL, out.rgb, 0, NULL));
  return out;
}

/* A curve's colour: saturated, not the white background, the black axes
   and text or the grey grid lines. */
static inline int rs_coloured(const rs_image *im, int x, int y) {
  if (x < 0 || y < 0 || x >= im->w || y >= im->h) return 0;
  const unsigned char *p = im->rgb + ((size_t)y * (size_t)im->w + (size_t)x) * 3;
  int hi = p[0] > p[1] ? (p[0] > p[2] ? p[0] : p[2]) : (p[1] > p[2] ? p[1] : p[2]);
  int lo = p[0] < p[1] ? (p[0] < p[2] ? p[0] : p[2]) : (p[1] < p[2] ? p[1] : p[2]);
  return hi - lo > 80;
}

/* Is there a curve-coloured pixel within r pixels of (x, y)? */
static inline int rs_coloured_near(const rs_image *im, double x, double y, int r) {
  for (int dy = -r; dy <= r; dy++)
    for (int dx = -r; dx <= r; dx++)
      if (rs_coloured(im, (int)(x + 0.5) + dx, (int)(y + 0.5) + dy)) return 1;
  return 0;
}

/* Counts the curve-coloured pixels strictly inside a rectangle. */
static inline long rs_count_coloured(const rs_image *im, int x0, int y0, int x1, int y1) {
  long n = 0;
  for (int y = y0; y <= y1; y++)
    for (int x = x0; x <= x1; x++)
      n += rs_coloured(im, x, y);
  return n;
}

/* Parses an SVG file with libxml2 (fails the test unless its root is
   <svg>). */
static inline xmlDoc *rs_read_svg(const char *path) {
  xmlDoc *doc = xmlReadFile(path, NULL, XML_PARSE_NONET | XML_PARSE_NOERROR);
  assert_non_null(doc);
  xmlNode *root = xmlDocGetRootElement(doc);
  assert_non_null(root);
  assert_string_equal((const char *)root->name, "svg");
  return doc;
}

/* Number of nodes an XPath expression selects (SVG namespace as "s"). */
static inline int rs_xpath_count(xmlDoc *doc, const char *expr) {
  xmlXPathContext *ctx = xmlXPathNewContext(doc);
  xmlXPathRegisterNs(ctx, BAD_CAST "s", BAD_CAST "http://www.w3.org/2000/svg");
  xmlXPathObject *r = xmlXPathEvalExpression(BAD_CAST expr, ctx);
  assert_non_null(r);
  int n = r->nodesetval ? r->nodesetval->nodeNr : 0;
  xmlXPathFreeObject(r);
  xmlXPathFreeContext(ctx);
  return n;
}

/* A PDF's page count: its header is checked, then the page objects
   ("/Type /Page", not "/Type /Pages") are counted. */
static inline int rs_pdf_pages(const char *path) {
  FILE *f = fopen(path, "rb");
  assert_non_null(f);
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *buf = malloc((size_t)n + 1);
  assert_non_null(buf);
  assert_int_equal(fread(buf, 1, (size_t)n, f), (size_t)n);
  fclose(f);
  buf[n] = '\0';
  assert_int_equal(memcmp(buf, "%PDF-", 5), 0);
  int pages = 0;
  for (long i = 0; i + 11 < n; i++)
    if (memcmp(buf + i, "/Type /Page", 11) == 0 && buf[i + 11] != 's') pages++;
  /* A complete PDF ends with its end-of-file marker. */
  assert_non_null(strstr(buf + (n > 64 ? n - 64 : 0), "%%EOF"));
  free(buf);
  return pages;
}

/* How many entries dir holds besides "." and ".." (temporary files left
   behind count). */
static inline int rs_dir_entries(const char *dir) {
  DIR *d = opendir(dir);
  assert_non_null(d);
  int n = 0;
  struct dirent *e;
  while ((e = readdir(d)))
    if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) n++;
  closedir(d);
  return n;
}

#endif
