/* tpjb plot: one picture with PLplot's cairo driver (PNG: pngcairo, SVG:
 * svgcairo), 900 x 600, the colour maps, drawn under a temporary name in
 * DIR/plots and put in place only when complete (plot_impl.h). PLplot
 * keeps its state in globals: pictures are drawn from one thread at a
 * time (the CLI draws after the solves). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "plot_impl.h"

#ifdef TPJB_HAVE_PLPLOT
#include <plplot.h>

#define PLOT_W 900
#define PLOT_H 600

typedef tpjb__pic pic; /* plot_impl.h */

static int driver_present(const char *dev) {
  const char **menu, **names;
  int n = 64;
  menu = malloc(64 * sizeof *menu);
  names = malloc(64 * sizeof *names);
  if (!menu || !names) {
    free(menu);
    free(names);
    return 0;
  }
  plgDevs(&menu, &names, &n);
  int found = 0;
  for (int i = 0; i < n; i++)
    if (names[i] && !strcmp(names[i], dev)) found = 1;
  free(menu);
  free(names);
  return found;
}

static void set_colormap(void) {
  /* viridis-like map 1 (perceptually ordered, readable in grey) */
  PLFLT pos[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
  PLFLT r[5] = {68 / 255., 59 / 255., 33 / 255., 94 / 255., 253 / 255.};
  PLFLT g[5] = {1 / 255., 82 / 255., 145 / 255., 201 / 255., 231 / 255.};
  PLFLT b[5] = {84 / 255., 139 / 255., 140 / 255., 98 / 255., 37 / 255.};
  plscmap1n(256);
  plscmap1l(1, 5, pos, r, g, b, NULL);
  /* map 0: black text, then distinct line colours */
  static const int c0[][3] = {{255, 255, 255}, {0, 0, 0},     {31, 119, 180},
                              {255, 127, 14},  {44, 160, 44}, {214, 39, 40},
                              {148, 103, 189}, {140, 86, 75}, {227, 119, 194},
                              {127, 127, 127}, {188, 189, 34}, {23, 190, 207},
                              {0, 0, 128},     {128, 0, 0},   {0, 128, 0},
                              {128, 128, 0}};
  plscmap0n(16);
  for (int i = 0; i < 16; i++) plscol0(i, c0[i][0], c0[i][1], c0[i][2]);
}

int tpjb__pic_begin(pic *p, const char *dir, const char *name,
                    const char *ext, tpjb_ctx *ctx) {
  p->open = 0;
  snprintf(p->final, sizeof p->final, "%s/plots/%s.%s", dir, name, ext);
  snprintf(p->tmp, sizeof p->tmp, "%s/plots/.%s.%s.tmpXXXXXX", dir, name, ext);
  int fd = mkstemp(p->tmp);
  if (fd < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_IO, "%s: cannot create: %s", p->final,
                      strerror(errno));
  close(fd);
  plsdev(!strcmp(ext, "png") ? "pngcairo" : "svgcairo");
  plsfnam(p->tmp);
  char geo[32];
  snprintf(geo, sizeof geo, "%dx%d", PLOT_W, PLOT_H);
  plsetopt("geometry", geo);
  plscolbg(255, 255, 255);
  plinit();
  set_colormap();
  plcol0(1);
  plschr(0.0, 0.9);
  p->open = 1;
  return TPJB_SUCCESS;
}

int tpjb__pic_end(pic *p, tpjb_ctx *ctx) {
  if (p->open) plend();
  p->open = 0;
  /* cairo does not report a failed write (a full disk): the file must end
   * as its format does before it is put in place */
  const char *ext = strrchr(p->final, '.');
  int st = tpjb__file_complete(p->tmp, p->final, ext ? ext + 1 : "", ctx);
  return st ? st : tpjb__file_commit(-1, p->tmp, p->final, ctx);
}

/* A legend's line sample from x0 to x1 at height y in colour c (width 2),
 * leaving width 1 and colour 1 (black). */
void tpjb__plot_legend_swatch(double x0, double x1, double y, int c) {
  PLFLT lx[2] = {x0, x1}, ly[2] = {y, y};
  plcol0(c);
  plwidth(2.0);
  plline(2, lx, ly);
  plwidth(1.0);
  plcol0(1);
}

int tpjb__plot_check_drivers(unsigned formats, tpjb_ctx *ctx) {
  if ((formats & TPJB_PLOT_PNG) && !driver_present("pngcairo"))
    return TPJB_ERROR(ctx, TPJB_ERR_IO,
                      "plots: PLplot has no pngcairo driver (install the "
                      "Debian package plplot-driver-cairo)");
  if ((formats & TPJB_PLOT_SVG) && !driver_present("svgcairo"))
    return TPJB_ERROR(ctx, TPJB_ERR_IO,
                      "plots: PLplot has no svgcairo driver (install the "
                      "Debian package plplot-driver-cairo)");
  return TPJB_SUCCESS;
}

void tpjb__plot_pad_range(double *lo, double *hi, double frac) {
  double d = (*hi - *lo) * frac;
  *lo -= d;
  *hi += d;
}

#else

int tpjb__plot_check_drivers(unsigned formats, tpjb_ctx *ctx) {
  (void)formats;
  return TPJB_ERROR(ctx, TPJB_ERR_IO,
                    "plots: this tpjb was built without PLplot (install "
                    "libplplot-dev and plplot-driver-cairo, then rebuild)");
}

#endif
