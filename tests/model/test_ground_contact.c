/*
 * Every shipped diagram with an aircraft ends its run on the ground: a
 * stop condition on the aircraft's height. Started 5 m up at 25 m/s, well
 * below the 35 m/s the Beaver is trimmed for, it has about half the lift
 * it needs (lift grows as V^2: (25/35)^2 = 0.51), so it sinks at about
 * half a g and reaches the ground within a few seconds (5 m at 4.9 m/s^2
 * takes 1.4 s). The run must end there, at H = 0 found by root finding,
 * exit 0, instead of flying on through the ground.
 *
 * The F-16's diagrams start at the book's sea-level point (H = 0 ft) and
 * take the ground 1000 ft below it. Started 100 ft above that ground at
 * 150 ft/s with the 502 ft/s trim's angle of attack, it has (150/502)^2 =
 * 0.09 of the lift it needs and sinks at about 0.9 g, whatever the
 * example's controls do, so it reaches the ground within a few seconds
 * (100 ft at 29 ft/s^2 takes 2.6 s), and the run ends at H = -1000.
 */
#include "../runtime/hard_support.h"

#include <dirent.h>

/* The 1-based column of name in the CSV header (time is column 0). */
static int column_of(const char *path, const char *name) {
  char *text = rt_read_file(path);
  assert_non_null(text);
  char *end = strchr(text, '\n');
  assert_non_null(end);
  *end = '\0';
  int col = -1, i = 0;
  for (char *tok = strtok(text, ","); tok; tok = strtok(NULL, ","), i++)
    if (strcmp(tok, name) == 0) col = i;
  free(text);
  return col;
}

typedef struct aircraft {
  const char *type;   /* as the diagram names its block type */
  const char *set;    /* --set of a start above the ground, too slow to hold height */
  const char *height; /* the height signal */
  const char *stop;   /* the stop condition's report */
  double ground;      /* the height of the ground */
} aircraft;

static const aircraft kinds[] = {
    {"type=\"Beaver", "beaver.x0=25 0.2189 -0.0226 0 0 0 0 0.2189 0 0 0 5", "beaver.x.H",
     "stop condition 'beaver.x.H below 0' reached", 0},
    {"type=\"F16\"", "f16.x0=150 0.0369 0 0 0 0 0 0.0369 0 0 0 -900", "f16.x.H",
     "stop condition 'f16.x.H below -1000' reached", -1000},
};

static int flies_into_ground(const char *rel, const char *dir) {
  char path[1024], csv[1024];
  snprintf(path, sizeof path, "%s/%s", FDC_SOURCE_DIR, rel);
  char *text = rt_read_file(path);
  assert_non_null(text);
  const aircraft *ac = NULL;
  for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
    if (strstr(text, kinds[k].type)) ac = &kinds[k];
  free(text);
  if (!ac) return 0;
  snprintf(csv, sizeof csv, "%s/run.csv", dir);
  rt_write_file(csv, "");
  hs_run r = hs_fdcrun_to(
      (const char *const[]){path, "--stop", "600", "--set", ac->set, NULL}, 0, csv);
  if (r.status != 0) fail_msg("%s: exit %d: %s", rel, r.status, r.err);
  if (!strstr(r.err, ac->stop))
    fail_msg("%s: no ground contact reported: %s", rel, r.err);
  int col = column_of(csv, ac->height);
  if (col < 1) fail_msg("%s: %s is not logged", rel, ac->height);
  double t = 0, h = 1;
  long rows = hs_check_csv(csv, col, &t, &h);
  assert_true(rows > 2);
  if (!(t > 0.5 && t < 10)) fail_msg("%s: ground reached at t = %g s", rel, t);
  if (fabs(h - ac->ground) > 1e-6)
    fail_msg("%s: the last row has H = %g, not %g", rel, h, ac->ground);
  return 1;
}

static void test_every_aircraft_diagram_stops_at_the_ground(void **state) {
  (void)state;
  char dir[512];
  rt_tmpdir("ground", dir, sizeof dir);
  int n = 0;
  const char *folders[] = {"diagrams", "diagrams/examples"};
  for (int f = 0; f < 2; f++) {
    char full[1024];
    snprintf(full, sizeof full, "%s/%s", FDC_SOURCE_DIR, folders[f]);
    DIR *d = opendir(full);
    assert_non_null(d);
    for (struct dirent *e; (e = readdir(d));) {
      size_t len = strlen(e->d_name);
      if (len < 5 || strcmp(e->d_name + len - 4, ".xml") != 0) continue;
      char rel[600];
      snprintf(rel, sizeof rel, "%s/%s", folders[f], e->d_name);
      n += flies_into_ground(rel, dir);
    }
    closedir(d);
  }
  rt_rm_rf(dir);
  assert_true(n >= 12); /* beaver, beaver_heavy, f16 and their examples */
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_every_aircraft_diagram_stops_at_the_ground),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
