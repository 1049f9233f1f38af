/* methods.c: the integration methods by name (fdc_method_parse, solver.h):
   erk, implicit and the Butcher tables SUNDIALS 6.4 knows. */
#include <stdio.h>
#include <string.h>

#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>

#include "solver.h"

/* The Butcher tables SUNDIALS 6.4 knows, by the names of its own enums (a
   misspelt entry here does not compile). */
#define TABLE(id)                                                                        \
  { #id, id }
static const struct {
  const char *name;
  int id;
} erk_tables[] =
    {
        TABLE(ARKODE_HEUN_EULER_2_1_2),      TABLE(ARKODE_BOGACKI_SHAMPINE_4_2_3),
        TABLE(ARKODE_ARK324L2SA_ERK_4_2_3),  TABLE(ARKODE_ZONNEVELD_5_3_4),
        TABLE(ARKODE_ARK436L2SA_ERK_6_3_4),  TABLE(ARKODE_SAYFY_ABURUB_6_3_4),
        TABLE(ARKODE_CASH_KARP_6_4_5),       TABLE(ARKODE_FEHLBERG_6_4_5),
        TABLE(ARKODE_DORMAND_PRINCE_7_4_5),  TABLE(ARKODE_ARK548L2SA_ERK_8_4_5),
        TABLE(ARKODE_VERNER_8_5_6),          TABLE(ARKODE_FEHLBERG_13_7_8),
        TABLE(ARKODE_KNOTH_WOLKE_3_3),       TABLE(ARKODE_ARK437L2SA_ERK_7_3_4),
        TABLE(ARKODE_ARK548L2SAb_ERK_8_4_5),
},
  dirk_tables[] = {
      TABLE(ARKODE_SDIRK_2_1_2),
      TABLE(ARKODE_BILLINGTON_3_3_2),
      TABLE(ARKODE_TRBDF2_3_3_2),
      TABLE(ARKODE_KVAERNO_4_2_3),
      TABLE(ARKODE_ARK324L2SA_DIRK_4_2_3),
      TABLE(ARKODE_CASH_5_2_4),
      TABLE(ARKODE_CASH_5_3_4),
      TABLE(ARKODE_SDIRK_5_3_4),
      TABLE(ARKODE_KVAERNO_5_3_4),
      TABLE(ARKODE_ARK436L2SA_DIRK_6_3_4),
      TABLE(ARKODE_KVAERNO_7_4_5),
      TABLE(ARKODE_ARK548L2SA_DIRK_8_4_5),
      TABLE(ARKODE_ARK437L2SA_DIRK_7_3_4),
      TABLE(ARKODE_ARK548L2SAb_DIRK_8_4_5),
      TABLE(ARKODE_ESDIRK324L2SA_4_2_3),
      TABLE(ARKODE_ESDIRK325L2SA_5_2_3),
      TABLE(ARKODE_ESDIRK32I5L2SA_5_2_3),
      TABLE(ARKODE_ESDIRK436L2SA_6_3_4),
      TABLE(ARKODE_ESDIRK43I6L2SA_6_3_4),
      TABLE(ARKODE_QESDIRK436L2SA_6_3_4),
      TABLE(ARKODE_ESDIRK437L2SA_7_3_4),
      TABLE(ARKODE_ESDIRK547L2SA_7_4_5),
      TABLE(ARKODE_ESDIRK547L2SA2_7_4_5),
};
#undef TABLE

int fdc_method_parse(const char *text, fdc_run_config *x, char *err, size_t len) {
  if (strcmp(text, "erk") == 0 || strcmp(text, "explicit") == 0) {
    x->method = FDC_METHOD_ERK;
    x->table[0] = '\0';
    return 0;
  }
  if (strcmp(text, "implicit") == 0 || strcmp(text, "dirk") == 0) {
    x->method = FDC_METHOD_IMPLICIT;
    x->table[0] = '\0';
    return 0;
  }
  for (size_t i = 0; i < sizeof erk_tables / sizeof erk_tables[0]; i++) {
    if (strcmp(text, erk_tables[i].name) == 0) {
      x->method = FDC_METHOD_ERK;
      snprintf(x->table, sizeof x->table, "%s", text);
      return 0;
    }
  }
  for (size_t i = 0; i < sizeof dirk_tables / sizeof dirk_tables[0]; i++) {
    if (strcmp(text, dirk_tables[i].name) == 0) {
      x->method = FDC_METHOD_IMPLICIT;
      snprintf(x->table, sizeof x->table, "%s", text);
      return 0;
    }
  }
  snprintf(
      err, len,
      "use erk, implicit, or an ARKODE table name such as ARKODE_DORMAND_PRINCE_7_4_5 "
      "(explicit) or ARKODE_SDIRK_5_3_4 (implicit)");
  return -1;
}
