/* plot.c: bilayer plot FILE.h5 [PREFIX]: the paper's pictures as PNG, drawn by gnuplot from an
 * output file: velocity distributions against the Gaussian on a log scale (Fig. 2), the
 * temperature series, the mixing order parameter, P(z) (Fig. 6), C(r), a trajectory with its
 * collision marks (Fig. 5) and a top view of the last frame, heavy red and light blue (Fig. 1). */
#include "bilayer.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

size_t bl_h5_read_doubles(const char *file, const char *path, double **out);
int bl_h5_list(const char *file, const char *group, char (*names)[64], int max);

typedef struct {
  const char *file, *prefix;
  FILE *gp;
  int made;
} plotter;

/* Writes columns of equal length (the shortest) as a gnuplot inline data block $name. */
static int block(plotter *p, const char *name, const char *group, const char *const *cols,
                 int ncols) {
  double *data[8];
  size_t n = (size_t)-1;
  for (int c = 0; c < ncols; c++) {
    char path[256];
    snprintf(path, sizeof path, "%s/%s", group, cols[c]);
    size_t len = bl_h5_read_doubles(p->file, path, &data[c]);
    if (len < n) n = len;
  }
  if (n == 0 || n == (size_t)-1) {
    for (int c = 0; c < ncols; c++) free(data[c]);
    return 0;
  }
  fprintf(p->gp, "$%s << EOD\n", name);
  for (size_t k = 0; k < n; k++) {
    for (int c = 0; c < ncols; c++) fprintf(p->gp, "%.9g ", data[c][k]);
    fprintf(p->gp, "\n");
  }
  fprintf(p->gp, "EOD\n");
  for (int c = 0; c < ncols; c++) free(data[c]);
  return 1;
}

static void out(plotter *p, const char *what, const char *title) {
  fprintf(p->gp, "set output '%s_%s.png'\nset title '%s' noenhanced\n", p->prefix, what, title);
  printf("%s_%s.png\n", p->prefix, what);
  p->made++;
}

static void velocity(plotter *p, const char *g, const char *name) {
  static const char *const h[] = {"x_h", "p_h", "gauss_h"}, *const z[] = {"x_z", "p_z", "gauss_z"};
  static const char *const t[] = {"time", "temperature"};
  char what[128];
  if (block(p, "H", g, h, 3)) {
    snprintf(what, sizeof what, "%s_horizontal", name);
    out(p, what, "horizontal velocity distribution (vx, vy pooled) against the Gaussian");
    fprintf(p->gp, "set logscale y\nset xlabel 'v / v0'\nset ylabel 'P'\n"
                   "plot $H u 1:($2>0?$2:1/0) w p pt 7 t '%s', $H u 1:3 w l lw 2 t 'Gaussian'\n"
                   "unset logscale y\n", name);
  }
  if (block(p, "Z", g, z, 3)) {
    snprintf(what, sizeof what, "%s_vertical", name);
    out(p, what, "vertical velocity distribution against the Gaussian");
    fprintf(p->gp, "set logscale y\nplot $Z u 1:($2>0?$2:1/0) w p pt 7 t '%s', $Z u 1:3 w l "
                   "lw 2 t 'Gaussian'\nunset logscale y\n", name);
  }
  if (block(p, "T", g, t, 2)) {
    snprintf(what, sizeof what, "%s_temperature", name);
    out(p, what, "granular temperature (1/2) M <vx^2 + vy^2>");
    fprintf(p->gp, "set xlabel 't (s)'\nset ylabel 'T_g (J)'\nplot $T u 1:2 w l t '%s'\n", name);
  }
}

static void series(plotter *p, const char *g, const char *name, const char *x, const char *y,
                   const char *title, const char *xl, const char *yl) {
  const char *cols[] = {x, y};
  char what[128];
  if (!block(p, "S", g, cols, 2)) return;
  snprintf(what, sizeof what, "%s_%s", name, y);
  out(p, what, title);
  fprintf(p->gp, "set xlabel '%s'\nset ylabel '%s'\nplot $S u 1:2 w l lw 2 t '%s'\n", xl, yl, y);
}

static void first_collision(plotter *p, const char *g, const char *name) {
  static const char *const kinds[] = {"same_h", "other_h", "same_3d", "other_3d"};
  char what[128];
  snprintf(what, sizeof what, "%s", name);
  out(p, what, "P(z), z = v . v* in units of <v1x^2>, with the predicted tails exp(beta z)");
  double *bs = NULL, *bo = NULL;
  char path[256];
  snprintf(path, sizeof path, "%s", g);
  fprintf(p->gp, "set logscale y\nset xlabel 'z'\nset ylabel 'P(z)'\n");
  int any = 0;
  for (int k = 0; k < 4; k++) {
    char x[32], y[32];
    snprintf(x, sizeof x, "z_%s", kinds[k]), snprintf(y, sizeof y, "p_%s", kinds[k]);
    const char *cols[] = {x, y};
    char bname[8];
    snprintf(bname, sizeof bname, "P%d", k);
    any += block(p, bname, g, cols, 2);
  }
  (void)bs, (void)bo;
  if (any)
    fprintf(p->gp, "plot $P0 u 1:($2>0?$2:1/0) w lp t 'same species, horizontal', $P1 u "
                   "1:($2>0?$2:1/0) w lp t 'other species, horizontal', $P2 u 1:($2>0?$2:1/0) "
                   "w lp t 'same, 3D', $P3 u 1:($2>0?$2:1/0) w lp t 'other, 3D'\n");
  fprintf(p->gp, "unset logscale y\n");
}

static void correlation(plotter *p, const char *g, const char *name) {
  static const char *const cols[] = {"r", "C_par", "C_par_err", "C_perp", "C_perp_err"};
  if (!block(p, "C", g, cols, 5)) return;
  out(p, name, "velocity correlations C_par(r), C_perp(r) in units of <vx^2>");
  fprintf(p->gp, "set xlabel 'r (m)'\nset ylabel 'C'\nplot $C u 1:2:3 w e t 'C_par', $C u "
                 "1:4:5 w e t 'C_perp', 0 t ''\n");
}

static void trajectory(plotter *p, const char *g, const char *name) {
  static const char *const path[] = {"x", "z"}, *const marks[] = {"mark_x", "mark_z",
                                                                  "mark_partner"};
  if (!block(p, "J", g, path, 2)) return;
  int m = block(p, "K", g, marks, 3);
  out(p, name, "trajectory (x, z) with collision points by partner species");
  fprintf(p->gp, "set xlabel 'x (m)'\nset ylabel 'z (m)'\nplot $J u 1:2 w l t 'path'%s\n",
          m ? ", $K u 1:2:3 w p pt 7 lc variable t 'collisions'" : "");
}

/* Fig. 1: the last frame seen from above. */
static void top_view(plotter *p) {
  char species[16][64];
  int n = bl_h5_list(p->file, "/particles", species, 16);
  if (n <= 0) return;
  out(p, "top_view", "top view of the last frame (first species red, second blue)");
  fprintf(p->gp, "set size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n");
  static const char *const colors[] = {"red", "blue", "dark-green", "orange"};
  char cmd[2048] = "plot ";
  for (int s = 0; s < n && s < 4; s++) {
    char path[256];
    double *pos = NULL, *steps = NULL;
    snprintf(path, sizeof path, "/particles/%s/position/value", species[s]);
    size_t len = bl_h5_read_doubles(p->file, path, &pos);
    snprintf(path, sizeof path, "/particles/%s/position/step", species[s]);
    size_t frames = bl_h5_read_doubles(p->file, path, &steps);
    if (frames && len) {
      size_t per = len / frames / 3;
      fprintf(p->gp, "$F%d << EOD\n", s);
      for (size_t i = 0; i < per; i++)
        fprintf(p->gp, "%.6g %.6g\n", pos[3 * ((frames - 1) * per + i)],
                pos[3 * ((frames - 1) * per + i) + 1]);
      fprintf(p->gp, "EOD\n");
      snprintf(cmd + strlen(cmd), sizeof cmd - strlen(cmd),
               "%s$F%d w p pt 7 ps 0.6 lc rgb '%s' t '%s'", s ? ", " : "", s, colors[s], species[s]);
    }
    free(pos), free(steps);
  }
  fprintf(p->gp, "%s\nset size noratio\n", cmd);
}

int bl_plot_command(int argc, char **argv) {
  if (argc < 3 || argc > 4) {
    fprintf(stderr, "usage: bilayer plot FILE.h5 [PREFIX]\n");
    return 2;
  }
  char prefix[1024];
  size_t n = strlen(argv[2]);
  snprintf(prefix, sizeof prefix, "%.*s", (int)(argc == 4 ? strlen(argv[3]) : (n > 3 && !strcmp(argv[2] + n - 3, ".h5") ? n - 3 : n)), argc == 4 ? argv[3] : argv[2]);
  char groups[64][64];
  int ng = bl_h5_list(argv[2], "/observables", groups, 64);
  if (ng < 0) return fprintf(stderr, "bilayer: plot: cannot open '%s' as HDF5\n", argv[2]), 1;
  plotter p = {argv[2], prefix, popen("gnuplot", "w"), 0};
  if (!p.gp) return fprintf(stderr, "bilayer: plot: cannot run gnuplot (gnuplot-nox)\n"), 1;
  fprintf(p.gp, "set terminal pngcairo size 900,650 noenhanced\nset grid\nset key top right\n");
  for (int k = 0; k < ng; k++) {
    char g[128];
    snprintf(g, sizeof g, "/observables/%s", groups[k]);
    const char *name = groups[k];
    if (!strncmp(name, "velocity", 8)) velocity(&p, g, name);
    else if (!strncmp(name, "mixing", 6))
      series(&p, g, name, "time", "mixing", "mixing order parameter", "t (s)", "fraction mixed");
    else if (!strncmp(name, "energy", 6))
      series(&p, g, name, "time", "total", "total energy", "t (s)", "E (J)");
    else if (!strncmp(name, "first_collision", 15)) first_collision(&p, g, name);
    else if (!strncmp(name, "correlation", 11)) correlation(&p, g, name);
    else if (!strncmp(name, "trajectory", 10)) trajectory(&p, g, name);
  }
  top_view(&p);
  int st = pclose(p.gp);
  if (st != 0) return fprintf(stderr, "bilayer: plot: gnuplot failed (status %d)\n", st), 1;
  fprintf(stderr, "bilayer: %d figure(s) from %s\n", p.made, argv[2]);
  return 0;
}
