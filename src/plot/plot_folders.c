/* tpjb plot: what kind of results folder DIR is (tpjb/io.h). Apart from
 * the figures because it needs no PLplot: `tpjb plot DIR` asks it before
 * it loads the plotting plugin (docs/dev/plugins.md). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "plot_impl.h"

/* Whether DIR/name exists. */
static int has_file(const char *dir, const char *name) {
  char path[1200];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return access(path, F_OK) == 0;
}

int tpjb_io_is_coeffs_folder(const char *dir) {
  return has_file(dir, "coefficients.csv") || has_file(dir, "speed_table.csv");
}

int tpjb_io_is_sweep_folder(const char *dir) {
  return has_file(dir, "sweep_plan.json") || has_file(dir, "sweep.json");
}

int tpjb_io_is_rotor_folder(const char *dir) {
  if (has_file(dir, "rotor_nodes.csv")) return 1;
  char path[1200];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  json_t *j = json_load_file(path, 0, NULL);
  const char *kind = j ? tpjb__jstr(j, "kind") : NULL;
  int yes = kind && !strcmp(kind, "rotor");
  json_decref(j);
  return yes;
}

const char *tpjb_io_folder_unplotted(const char *dir) {
  /* transient.h5 and checkpoint are tpjb transient's only (mechanical and
   * thermal), envelope.csv tpjb envelope's (docs/user/cli.md "results
   * folder"): summary.json there has no pads for the bearing plots */
  if (has_file(dir, "transient.h5") || has_file(dir, "checkpoint")) return "transient";
  if (has_file(dir, "envelope.csv")) return "envelope";
  return NULL;
}
