/*
 * test_untrusted_xml.c: what a hostile diagram cannot make the loader do
 * (docs/untrusted-diagrams.md): expand entities, read a DTD or anything
 * from the network, read a file outside the diagram's directory tree and
 * the -I directories (by an absolute path, by ../, through a symbolic link,
 * through FromFile's file parameter), loop through includes, nest them
 * without end, or make it read a huge file or a FIFO. Each refusal must
 * come with a message located at the element that asked for it.
 *
 * The cases one fixed file shows are in the bad-diagram corpus
 * (tests/bad/hostile_*.xml, include_cycle.xml: entities, an external DTD
 * or entity, XInclude, include, data and FromFile by absolute path or ../,
 * /dev/zero, a directory, a cycle of two files). Here are the ones that
 * need files made at run time: other DOCTYPE forms, a schema next to the
 * diagram, paths relative to a fresh directory, lib=, -I, symbolic links,
 * a file that includes itself, a 30-deep chain, sparse 100 MB files, a
 * FIFO, and control characters in a data file.
 */
#include "hard_support.h"

static void test_dtd_forms_and_schema_hint(void **state) {
  (void)state;
  char dir[256];
  rt_tmpdir("dtd", dir, sizeof dir);
  /* An external DTD is never read, never fetched. The corpus has one by
     http: URL in a SYSTEM id; here a file: URL (which XML_PARSE_NONET
     would not stop) and a PUBLIC id. */
  hs_write(dir, "file.xml",
           "<!DOCTYPE diagram SYSTEM \"file:///etc/passwd\">\n<diagram/>\n");
  hs_refused_at(dir, "file.xml", "file.xml", 1, "DTDs, entities) are not allowed");
  hs_write(
      dir, "net.xml",
      "<!DOCTYPE diagram PUBLIC \"-//x//y\" \"http://127.0.0.1:9/x.dtd\">\n<diagram/>\n");
  hs_refused_at(dir, "net.xml", "net.xml", 1, "DTDs, entities) are not allowed");
  /* A schema hint is not followed: the file names a schema that would
     allow anything, and is still checked against fdc's own. */
  hs_write(
      dir, "lax.xsd",
      "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\">\n"
      "  <xs:element name=\"diagram\"><xs:complexType><xs:sequence>\n"
      "    <xs:any processContents=\"skip\" minOccurs=\"0\" maxOccurs=\"unbounded\"/>\n"
      "  </xs:sequence></xs:complexType></xs:element>\n</xs:schema>\n");
  hs_write(dir, "hint.xml",
           "<diagram xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
           "         xsi:noNamespaceSchemaLocation=\"lax.xsd\">\n"
           "  <anything/>\n</diagram>\n");
  hs_refused_at(dir, "hint.xml", "hint.xml", 3,
                "Element 'anything': This element is not expected");
  rt_rm_rf(dir);
}

static void test_include_outside_the_tree(void **state) {
  (void)state;
  char dir[256];
  rt_tmpdir("escape", dir, sizeof dir);
  /* /tmp/fdc-escape-XXXXXX/../../../../etc/passwd is /etc/passwd. */
  hs_write(
      dir, "data.xml",
      "<diagram>\n  <data href=\"../../../../etc/passwd\" as=\"pw\"/>\n</diagram>\n");
  hs_refused_at(dir, "data.xml", "data.xml", 2,
                "data '../../../../etc/passwd' lies outside");
  /* lib= names are looked up on the library path only. */
  hs_write(dir, "lib.xml",
           "<diagram>\n  <include lib=\"../../../../etc/passwd\"/>\n</diagram>\n");
  fdc_diag d;
  fdc_model *m = hs_load(dir, "lib.xml", NULL, 0, &d);
  assert_null(m);
  assert_non_null(strstr(d.first, "lib.xml:2: error: include"));
  assert_null(strstr(d.first, "root:")); /* nothing of the file was read */

  /* Without -I an include of /etc/passwd is refused
     (tests/bad/hostile_include_etc_passwd.xml). With -I /etc the user
     allows the directory: then it is read, and refused as what it is, not
     XML. */
  hs_write(dir, "abs.xml", "<diagram>\n  <include href=\"/etc/passwd\"/>\n</diagram>\n");
  const char *inc[] = {"/etc"};
  m = hs_load(dir, "abs.xml", inc, 1, &d);
  assert_null(m);
  assert_non_null(strstr(d.first, "/etc/passwd:1: error: "));
  rt_rm_rf(dir);
}

static void test_symlink_out_of_the_tree(void **state) {
  (void)state;
  char dir[256];
  rt_tmpdir("symlink", dir, sizeof dir);
  char link[512], sub[512];
  snprintf(link, sizeof link, "%s/lib.xml", dir);
  assert_int_equal(symlink("/etc/passwd", link), 0);
  snprintf(sub, sizeof sub, "%s/etc", dir);
  assert_int_equal(symlink("/etc", sub), 0);
  hs_write(dir, "file.xml", "<diagram>\n  <include href=\"lib.xml\"/>\n</diagram>\n");
  hs_refused_at(dir, "file.xml", "file.xml", 2, "include 'lib.xml' lies outside");
  hs_write(dir, "dir.xml", "<diagram>\n  <include href=\"etc/passwd\"/>\n</diagram>\n");
  hs_refused_at(dir, "dir.xml", "dir.xml", 2, "include 'etc/passwd' lies outside");
  /* A link that stays inside the tree is fine. */
  hs_write(dir, "real.xml", "<library/>\n");
  snprintf(link, sizeof link, "%s/alias.xml", dir);
  assert_int_equal(symlink("real.xml", link), 0);
  hs_write(dir, "ok.xml",
           "<diagram>\n  <include href=\"alias.xml\"/>\n  <block type=\"Clock\" "
           "name=\"t\"/>\n</diagram>\n");
  fdc_diag d;
  fdc_model *m = hs_load(dir, "ok.xml", NULL, 0, &d);
  assert_non_null(m);
  fdc_model_free(m);
  rt_rm_rf(dir);
}

static void test_fromfile_outside_the_tree(void **state) {
  (void)state;
  char dir[256], other[256];
  rt_tmpdir("fromfile", dir, sizeof dir);
  rt_tmpdir("fromfile-other", other, sizeof other);
  static const char *const form =
      "<diagram>\n  <block type=\"FromFile\" name=\"w\">\n"
      "    <param name=\"file\">%s</param>\n  </block>\n</diagram>\n";
  char text[1024];
  /* By an absolute path, by ../, a device and a directory:
     tests/bad/hostile_fromfile_*.xml. Through a symbolic link: */
  char link[512];
  snprintf(link, sizeof link, "%s/gust.csv", dir);
  assert_int_equal(symlink("/etc/passwd", link), 0);
  snprintf(text, sizeof text, form, "gust.csv");
  hs_write(dir, "link.xml", text);
  hs_refused_at(dir, "link.xml", "link.xml", 3, "file 'gust.csv' lies outside");

  /* Inside the tree, relative to the file that holds the text: here a data
     file in sub/ names wind.csv, which is sub/wind.csv. */
  char sub[512];
  snprintf(sub, sizeof sub, "%s/sub", dir);
  assert_int_equal(mkdir(sub, 0755), 0);
  hs_write(sub, "wind.csv", "time,u\n0,2.5\n10,3.5\n");
  hs_write(sub, "wind.xml",
           "<parameters>\n  <param name=\"file\">wind.csv</param>\n</parameters>\n");
  hs_write(
      dir, "data.xml",
      "<diagram>\n  <data href=\"sub/wind.xml\" as=\"wind\"/>\n"
      "  <block type=\"FromFile\" name=\"w\"><param name=\"file\" ref=\"wind.file\"/>"
      "</block>\n</diagram>\n");
  fdc_diag d;
  fdc_model *m = hs_load(dir, "data.xml", NULL, 0, &d);
  if (!m) fprintf(stderr, "%s\n", d.first);
  assert_non_null(m);
  fdc_model_outputs(m, 0.0, m->x0);
  assert_true(m->signals[0].data[0] == 2.5);
  fdc_model_free(m);

  /* A file elsewhere is allowed once the user passes its directory. */
  hs_write(other, "far.csv", "time,u\n0,7\n1,8\n");
  char far[600];
  snprintf(far, sizeof far, "%s/far.csv", other);
  snprintf(text, sizeof text, form, far);
  hs_write(dir, "far.xml", text);
  hs_refused_at(dir, "far.xml", "far.xml", 3, "lies outside");
  const char *inc[] = {other};
  m = hs_load(dir, "far.xml", inc, 1, &d);
  if (!m) fprintf(stderr, "%s\n", d.first);
  assert_non_null(m);
  fdc_model_outputs(m, 0.0, m->x0);
  assert_true(m->signals[0].data[0] == 7.0);
  fdc_model_free(m);
  rt_rm_rf(dir);
  rt_rm_rf(other);
}

static void test_include_cycle_and_depth(void **state) {
  (void)state;
  char dir[256];
  rt_tmpdir("cycle", dir, sizeof dir);
  /* A cycle of two files is tests/bad/include_cycle.xml; one file that
     includes itself: */
  hs_write(dir, "self.xml", "<library>\n  <include href=\"self.xml\"/>\n</library>\n");
  hs_write(dir, "main2.xml", "<diagram>\n  <include href=\"self.xml\"/>\n</diagram>\n");
  hs_refused_at(dir, "main2.xml", "self.xml", 2, "include cycle: self.xml -> self.xml");
  /* A chain of 30 files, each including the next. */
  for (int i = 0; i < 30; i++) {
    char name[32], text[200];
    snprintf(name, sizeof name, "l%02d.xml", i);
    snprintf(text, sizeof text,
             "<library>\n  <include href=\"l%02d.xml\"/>\n</library>\n", i + 1);
    hs_write(dir, name, i == 29 ? "<library/>\n" : text);
  }
  hs_write(dir, "deep.xml", "<diagram>\n  <include href=\"l00.xml\"/>\n</diagram>\n");
  hs_refused_at(dir, "deep.xml", "l14.xml", 2, "includes nested more than 16 deep");
  rt_rm_rf(dir);
}

static void test_huge_files_refused_by_size(void **state) {
  (void)state;
  char dir[256];
  rt_tmpdir("huge", dir, sizeof dir);
  /* 100 MB, sparse: refused on its size before a byte is read (a read
     would also have to allocate 100 MB). */
  const char *big = hs_write(dir, "big.xml", "<library>\n");
  assert_int_equal(truncate(big, 100L * 1024 * 1024), 0);
  hs_write(dir, "main.xml", "<diagram>\n  <include href=\"big.xml\"/>\n</diagram>\n");
  hs_refused_at(dir, "main.xml", "big.xml", 0,
                "big.xml: error: file is 104857600 bytes; at most 16777216 are read");
  /* The diagram itself. */
  hs_refused_at(dir, "big.xml", "big.xml", 0, "file is 104857600 bytes");

  /* Under the limit one by one, over it together: the same 15 MB file as
     five data sets. */
  const char *part = hs_write(dir, "part.xml", "<parameters/>\n");
  assert_int_equal(truncate(part, 15L * 1024 * 1024), 0);
  hs_write(dir, "many.xml",
           "<diagram>\n"
           "  <data href=\"part.xml\" as=\"a\"/>\n  <data href=\"part.xml\" as=\"b\"/>\n"
           "  <data href=\"part.xml\" as=\"c\"/>\n  <data href=\"part.xml\" as=\"d\"/>\n"
           "  <data href=\"part.xml\" as=\"e\"/>\n</diagram>\n");
  fdc_diag d;
  assert_null(hs_load(dir, "many.xml", NULL, 0, &d));
  char want[600];
  snprintf(want, sizeof want,
           "%s/many.xml:6: error: the diagram's files add up to more than 64 MiB", dir);
  assert_string_equal(d.last, want);
  rt_rm_rf(dir);
}

static void on_alarm(int sig) {
  (void)sig;
  static const char msg[] = "the loader waited on a FIFO\n";
  if (write(2, msg, sizeof msg - 1) < 0) _exit(2);
  _exit(1);
}

static void test_fifo_is_not_waited_on(void **state) {
  (void)state;
  char dir[256], fifo[512];
  rt_tmpdir("fifo", dir, sizeof dir);
  snprintf(fifo, sizeof fifo, "%s/lib.xml", dir);
  assert_int_equal(mkfifo(fifo, 0600), 0);
  hs_write(dir, "main.xml", "<diagram>\n  <include href=\"lib.xml\"/>\n</diagram>\n");
  signal(SIGALRM, on_alarm);
  alarm(10);
  hs_refused_at(dir, "main.xml", "lib.xml", 0, "not a regular file");
  alarm(0);
  rt_rm_rf(dir);
}

static void test_control_characters_not_echoed(void **state) {
  (void)state;
  char dir[256];
  rt_tmpdir("control", dir, sizeof dir);
  /* An escape sequence in a CSV cell, quoted by FromFile's message. */
  hs_write(dir, "esc.csv", "time,a\n0,\033[2J\033]0;owned\007\n");
  hs_write(dir, "main.xml",
           "<diagram>\n  <block type=\"FromFile\" name=\"w\">"
           "<param name=\"file\">esc.csv</param></block>\n</diagram>\n");
  fdc_diag d;
  assert_null(hs_load(dir, "main.xml", NULL, 0, &d));
  assert_non_null(strstr(d.first, "column 2 is '?[2J?]0;owned?'"));
  for (const char *c = d.first; *c; c++)
    assert_true((unsigned char)*c >= 0x20 && *c != 0x7f);
  rt_rm_rf(dir);
}

/* No byte of a C1 control (U+0080..U+009F: UTF-8 C2 80..C2 9F) nor a byte
   an 8-bit terminal would read as one (a lone 80..9F) is left in text. */
static void assert_no_c1(const char *text) {
  const unsigned char *c = (const unsigned char *)text;
  for (; *c; c++) {
    assert_true(*c >= 0x20 && *c != 0x7f);
    if (*c == 0xc2) assert_true(c[1] >= 0xa0);
    if (*c >= 0x80 && *c < 0xa0)
      assert_true(c > (const unsigned char *)text && c[-1] >= 0x80 && c[-1] != 0xc2);
  }
}

static void test_c1_controls_not_echoed(void **state) {
  (void)state;
  char dir[256];
  rt_tmpdir("c1", dir, sizeof dir);
  /* A CSV cell with CSI (U+009B) and NEL (U+0085) in UTF-8, and a raw 0x9B
     byte; each control becomes one '?', a plain e-acute (C3 A9) stays. */
  hs_write(dir, "c1.csv",
           "time,a\n0,\xc2\x9b"
           "2J\xc2\x85x\x9b"
           "1m\xc3\xa9\n");
  hs_write(dir, "main.xml",
           "<diagram>\n  <block type=\"FromFile\" name=\"w\">"
           "<param name=\"file\">c1.csv</param></block>\n</diagram>\n");
  fdc_diag d;
  assert_null(hs_load(dir, "main.xml", NULL, 0, &d));
  if (!strstr(d.first, "'?2J?x?1m\xc3\xa9'")) fail_msg("got: %s", d.first);
  assert_no_c1(d.first);
  /* A parameter holding U+009B, written in XML as a character reference. */
  hs_write(dir, "param.xml",
           "<diagram>\n  <block type=\"Gain\" name=\"g\">"
           "<param name=\"K\">1&#x9b;2J</param></block>\n</diagram>\n");
  assert_null(hs_load(dir, "param.xml", NULL, 0, &d));
  if (!strstr(d.first, "?2J")) fail_msg("got: %s", d.first);
  assert_no_c1(d.first);
  rt_rm_rf(dir);
}

static void test_sanitize_every_control(void **state) {
  (void)state;
  /* Every C0 control, DEL and every C1 control (both as UTF-8 and as a
     raw byte), one at a time between two letters. */
  for (unsigned code = 1; code < 0xa0; code++) {
    if (code >= 0x20 && code < 0x7f) continue;
    char text[8], raw[8];
    if (code < 0x80) {
      snprintf(text, sizeof text, "a%cb", (char)code);
      snprintf(raw, sizeof raw, "a%cb", (char)code);
    } else {
      snprintf(text, sizeof text, "a%c%cb", (char)0xc2, (char)code);
      snprintf(raw, sizeof raw, "a%cb", (char)code);
    }
    const char *want = code == '\n' || code == '\r' || code == '\t' ? "a b" : "a?b";
    fdc_diag_sanitize(text);
    fdc_diag_sanitize(raw);
    assert_string_equal(text, want);
    assert_string_equal(raw, want);
  }
  /* Printable text beyond ASCII is kept: U+00A0, U+00E9, U+20AC, U+1F600. */
  char keep[] = "\xc2\xa0\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80";
  char copy[sizeof keep];
  memcpy(copy, keep, sizeof keep);
  fdc_diag_sanitize(copy);
  assert_string_equal(copy, keep);
  /* A sequence cut short or an invalid lead byte is not passed on. */
  char cut[] = "x\xe2\x82y\xffz";
  fdc_diag_sanitize(cut);
  assert_string_equal(cut, "x??y?z");
}

/* A data file counts toward the 64 MiB total each time a block names it:
   a 2 MiB CSV in a subsystem used 40 times is 80 MiB read, refused at the
   use that passes 64 MiB. */
static void test_file_parameters_count_toward_the_total(void **state) {
  (void)state;
  char dir[256], path[512];
  rt_tmpdir("amplify", dir, sizeof dir);
  snprintf(path, sizeof path, "%s/big.csv", dir);
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  fputs("time,a\n", f);
  for (long k = 0; k < 200000; k++)
    fprintf(f, "%ld,1\n", k);
  long csv_bytes = ftell(f);
  fclose(f);
  assert_true(csv_bytes > (1L << 20) && csv_bytes < (4L << 20));
  static const char *const fmt =
      "<diagram>\n"
      "  <subsystem type=\"Wind\">\n"
      "    <block type=\"FromFile\" name=\"w\"><param name=\"file\">%s</param></block>\n"
      "  </subsystem>\n";
  char text[8192];
  for (int big = 0; big < 2; big++) {
    int n = snprintf(text, sizeof text, fmt, big ? "big.csv" : "small.csv");
    for (int i = 0; i < 40; i++)
      n += snprintf(text + n, sizeof text - (size_t)n,
                    "  <block type=\"Wind\" name=\"s%d\"/>\n", i);
    n += snprintf(text + n, sizeof text - (size_t)n, "</diagram>\n");
    hs_write(dir, "main.xml", text);
    if (!big) {
      /* 40 uses of a 16-byte file are well within the limit. */
      hs_write(dir, "small.csv", "time,a\n0,1\n1,2\n");
      fdc_diag d;
      fdc_model *m = hs_load(dir, "main.xml", NULL, 0, &d);
      if (!m) fail_msg("%s", d.first);
      fdc_model_free(m);
    } else {
      /* The diagram's n bytes, then csv_bytes per use: use k (from 0) is
         refused when n + (k + 1) csv_bytes passes 64 MiB. */
      long k = 0;
      while (n + (k + 1) * csv_bytes <= 64L << 20)
        k++;
      assert_true(k < 40);
      char want[400];
      snprintf(want, sizeof want,
               "block 's%ld.w': parameter 'file': file 'big.csv' (%ld bytes) would bring "
               "what the diagram reads to more than 64 MiB",
               k, csv_bytes);
      hs_refused_at(dir, "main.xml", "main.xml", 3, want);
    }
  }
  rt_rm_rf(dir);
}

/* A loop of symbolic links is named as one, not as a missing file, for
   an include, a data file, FromFile's file and the diagram itself. */
static void test_symlink_loop_named(void **state) {
  (void)state;
  char dir[256], a[512], b[512];
  rt_tmpdir("symloop", dir, sizeof dir);
  snprintf(a, sizeof a, "%s/a.xml", dir);
  snprintf(b, sizeof b, "%s/b.xml", dir);
  assert_int_equal(symlink("b.xml", a), 0);
  assert_int_equal(symlink("a.xml", b), 0);
  static const char *const loop = "its symbolic links form a loop";
  hs_write(dir, "inc.xml", "<diagram>\n  <include href=\"a.xml\"/>\n</diagram>\n");
  hs_refused_at(dir, "inc.xml", "inc.xml", 2, loop);
  hs_write(dir, "data.xml", "<diagram>\n  <data href=\"b.xml\" as=\"d\"/>\n</diagram>\n");
  hs_refused_at(dir, "data.xml", "data.xml", 2, loop);
  hs_write(dir, "ff.xml",
           "<diagram>\n  <block type=\"FromFile\" name=\"w\">"
           "<param name=\"file\">a.xml</param></block>\n</diagram>\n");
  hs_refused_at(dir, "ff.xml", "ff.xml", 2, loop);
  hs_refused_at(dir, "a.xml", "a.xml", 0, loop);
  rt_rm_rf(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_dtd_forms_and_schema_hint),
      cmocka_unit_test(test_include_outside_the_tree),
      cmocka_unit_test(test_symlink_out_of_the_tree),
      cmocka_unit_test(test_fromfile_outside_the_tree),
      cmocka_unit_test(test_include_cycle_and_depth),
      cmocka_unit_test(test_huge_files_refused_by_size),
      cmocka_unit_test(test_fifo_is_not_waited_on),
      cmocka_unit_test(test_control_characters_not_echoed),
      cmocka_unit_test(test_c1_controls_not_echoed),
      cmocka_unit_test(test_sanitize_every_control),
      cmocka_unit_test(test_file_parameters_count_toward_the_total),
      cmocka_unit_test(test_symlink_loop_named),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
