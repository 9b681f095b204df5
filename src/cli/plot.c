/* SPDX-License-Identifier: GPL-3.0-or-later */
/* plot.c: bilayer plot FILE.h5 [PREFIX]: the paper's pictures as PNG, drawn by gnuplot from an
 * output file: velocity distributions against the Gaussian on a log scale (Fig. 2), the
 * temperature series, the mixing order parameter, P(z) (Fig. 6), C(r), a trajectory with its
 * collision marks (Fig. 5) and a top view of the last frame, heavy red and light blue (Fig. 1). */
#include "bilayer_io.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
  char hg[160];
  snprintf(hg, sizeof hg, "%s/histograms", g);
  if (block(p, "H", hg, h, 3)) {
    snprintf(what, sizeof what, "%s_horizontal", name);
    out(p, what, "horizontal velocity distribution (vx, vy pooled) against the Gaussian");
    fprintf(p->gp,
            "set logscale y\nset xlabel 'v / v0'\nset ylabel 'P'\n"
            "plot $H u 1:($2>0?$2:1/0) w p pt 7 t '%s', $H u 1:3 w l lw 2 t 'Gaussian'\n"
            "unset logscale y\n",
            name);
  }
  if (block(p, "Z", hg, z, 3)) {
    snprintf(what, sizeof what, "%s_vertical", name);
    out(p, what, "vertical velocity distribution against the Gaussian");
    fprintf(p->gp,
            "set logscale y\nplot $Z u 1:($2>0?$2:1/0) w p pt 7 t '%s', $Z u 1:3 w l "
            "lw 2 t 'Gaussian'\nunset logscale y\n",
            name);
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

/* The predicted tail c exp(beta z), c matched to the data at the bin nearest z = -1. */
static double tail_prefactor(const plotter *p, const char *hg, const char *kind, double beta) {
  char px[64], pp[64];
  snprintf(px, sizeof px, "%s/z_%s", hg, kind), snprintf(pp, sizeof pp, "%s/p_%s", hg, kind);
  double *x = NULL, *y = NULL, c = 0, best = 1e300;
  size_t n = bl_h5_read_doubles(p->file, px, &x);
  if (bl_h5_read_doubles(p->file, pp, &y) < n) n = 0;
  for (size_t k = 0; k < n; k++)
    if (y[k] > 0 && fabs(x[k] + 1) < best) best = fabs(x[k] + 1), c = y[k] * exp(-beta * x[k]);
  free(x), free(y);
  return c;
}

static void first_collision(plotter *p, const char *g, const char *name) {
  static const char *const kinds[] = {"same_h", "other_h", "same_3d", "other_3d"};
  char hg[160];
  snprintf(hg, sizeof hg, "%s/histograms", g);
  int any = 0;
  for (int k = 0; k < 4; k++) {
    char x[32], y[32], bname[8];
    snprintf(x, sizeof x, "z_%s", kinds[k]), snprintf(y, sizeof y, "p_%s", kinds[k]);
    snprintf(bname, sizeof bname, "P%d", k);
    const char *cols[] = {x, y};
    any += block(p, bname, hg, cols, 2);
  }
  if (!any) return;
  double bs = NAN, bo = NAN;
  bl_h5_read_attr(p->file, g, "beta_same", &bs), bl_h5_read_attr(p->file, g, "beta_other", &bo);
  double cs = tail_prefactor(p, hg, "same_h", bs), co = tail_prefactor(p, hg, "other_h", bo);
  out(p, name, "P(z), z = v . v* in units of <v1x^2>, and the predicted tails exp(beta z)");
  fprintf(p->gp,
          "set logscale y\nset xlabel 'z'\nset ylabel 'P(z)'\nset xrange [-12:12]\nset yrange "
          "[1e-6:*]\n"
          "plot $P0 u 1:($2>0?$2:1/0) w p pt 7 t 'same species, horizontal', "
          "$P1 u 1:($2>0?$2:1/0) w p pt 5 t 'other species, horizontal', "
          "$P2 u 1:($2>0?$2:1/0) w p pt 6 t 'same, 3D', $P3 u 1:($2>0?$2:1/0) w p pt 4 "
          "t 'other, 3D', (x<0 ? %g*exp(%g*x) : 1/0) w l lw 2 t 'exp(%.3f z), same', "
          "(x<0 ? %g*exp(%g*x) : 1/0) w l lw 2 dt 2 t 'exp(%.3f z), other'\n"
          "unset logscale y\nset xrange [*:*]\nset yrange [*:*]\n",
          cs, bs, bs, co, bo, bo);
}

static void correlation(plotter *p, const char *g, const char *name) {
  static const char *const cols[] = {"r", "C_par", "C_par_err", "C_perp", "C_perp_err"};
  if (!block(p, "C", g, cols, 5)) return;
  out(p, name, "velocity correlations C_par(r), C_perp(r) in units of <vx^2>");
  fprintf(p->gp, "set xlabel 'r (m)'\nset ylabel 'C'\nplot $C u 1:2:3 w e t 'C_par', $C u "
                 "1:4:5 w e t 'C_perp', 0 t ''\n");
}

/* The periodic box's edges, from the first species' box group (0 when absent). */
static void box_edges(plotter *p, double *lx, double *ly) {
  char species[4][64], path[160];
  double *e = NULL;
  *lx = *ly = 0;
  if (bl_h5_list(p->file, "/particles", species, 4) <= 0) return;
  snprintf(path, sizeof path, "/particles/%s/box/edges", species[0]);
  if (bl_h5_read_doubles(p->file, path, &e) >= 2) *lx = e[0], *ly = e[1];
  free(e);
}

static double nearest_image(double d, double l) { return l > 0 ? d - l * round(d / l) : d; }

/* Fig. 5: a light particle's horizontal path with its collision points by partner, unwrapped
 * across the periodic edges and drawn in mm from its start (a path crossing an edge would
 * otherwise span the whole box). */
static void trajectory(plotter *p, const char *g, const char *name) {
  static const char *const cols[] = {"particle", "time", "x", "y"};
  static const char *const mcols[] = {"mark_particle", "mark_time", "mark_x", "mark_y",
                                      "mark_partner"};
  double *c[4] = {0}, *m[5] = {0}, lx, ly;
  char path[200];
  size_t n = (size_t)-1, nm = (size_t)-1;
  for (int k = 0; k < 4; k++) {
    snprintf(path, sizeof path, "%s/%s", g, cols[k]);
    size_t len = bl_h5_read_doubles(p->file, path, &c[k]);
    if (len < n) n = len;
  }
  for (int k = 0; k < 5; k++) {
    snprintf(path, sizeof path, "%s/events/%s", g, mcols[k]);
    size_t len = bl_h5_read_doubles(p->file, path, &m[k]);
    if (len < nm) nm = len;
  }
  box_edges(p, &lx, &ly);
  if (n > 0 && n != (size_t)-1) {
    double first = c[0][0], ux = 0, uy = 0, px = c[2][0], py = c[3][0];
    double *wx = malloc(n * sizeof *wx), *wy = malloc(n * sizeof *wy);
    size_t kept = 0;
    fprintf(p->gp, "$J << EOD\n");
    for (size_t k = 0; wx && wy && k < n; k++) {
      if (c[0][k] != first) continue;
      ux += nearest_image(c[2][k] - px, lx), uy += nearest_image(c[3][k] - py, ly);
      px = c[2][k], py = c[3][k];
      c[1][kept] = c[1][k], c[2][kept] = c[2][k], c[3][kept] = c[3][k]; /* this particle only */
      wx[kept] = ux, wy[kept] = uy, kept++;
      fprintf(p->gp, "%.6g %.6g\n", 1e3 * ux, 1e3 * uy);
    }
    fprintf(p->gp, "EOD\n$K << EOD\n");
    for (size_t q = 0, k = 0; wx && wy && nm != (size_t)-1 && q < nm; q++) {
      if (m[0][q] != first) continue;
      while (k + 1 < kept && c[1][k + 1] <= m[1][q]) k++; /* the path sample at its time */
      fprintf(p->gp, "%.6g %.6g %g\n", 1e3 * (wx[k] + nearest_image(m[2][q] - c[2][k], lx)),
              1e3 * (wy[k] + nearest_image(m[3][q] - c[3][k], ly)), m[4][q]); /* 1-based partner */
    }
    fprintf(p->gp, "EOD\n");
    free(wx), free(wy);
    out(p, name,
        "path of a followed particle seen from above, from its start, with its collisions");
    fprintf(p->gp, "set size ratio -1\nset xlabel 'x (mm)'\nset ylabel 'y (mm)'\nplot $J u 1:2 "
                   "w l lc rgb 'gray40' t 'path'");
    char species[8][64];
    int ns = bl_h5_list(p->file, "/particles", species, 8);
    for (int q = 0; q <= ns; q++) /* partner categories: the species in order, the plate last */
      fprintf(p->gp, ", $K u ($3==%d?$1:1/0):2 w p pt 7 ps 1.2 t 'collision with %s'", q + 1,
              q < ns ? species[q] : "the plate");
    fprintf(p->gp, "\nset size noratio\n");
  }
  for (int k = 0; k < 4; k++) free(c[k]);
  for (int k = 0; k < 5; k++) free(m[k]);
}

/* Fig. 1: the last frame seen from above. */
static void top_view(plotter *p) {
  char species[16][64];
  int n = bl_h5_list(p->file, "/particles", species, 16);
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
               "%s$F%d w p pt 7 ps 0.6 lc rgb '%s' t '%s'", strlen(cmd) > 5 ? ", " : "", s,
               colors[s], species[s]);
    }
    free(pos), free(steps);
  }
  if (strlen(cmd) == 5) return; /* no frame yet: a run killed before its first flush */
  out(p, "top_view", "top view of the last frame (first species red, second blue)");
  fprintf(p->gp, "set size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n");
  fprintf(p->gp, "%s\nset size noratio\n", cmd);
}

/* The value of parameter `name` in a file's command-line parameters ("a=1\nb=2\n"). */
static int param_value(const char *file, const char *name, double *v) {
  char text[4096], key[80];
  if (!bl_h5_read_attr_string(file, "/parameters", "command_line_parameters", text, sizeof text))
    return 0;
  snprintf(key, sizeof key, "%s=", name);
  char *save = NULL;
  for (char *line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save))
    if (!strncmp(line, key, strlen(key))) return *v = atof(line + strlen(key)), 1;
  return 0;
}

/* The first parameter whose value differs between the files. */
static int swept_parameter(char **files, int n, char *out, size_t len) {
  char text[4096];
  if (!bl_h5_read_attr_string(files[0], "/parameters", "command_line_parameters", text,
                              sizeof text))
    return 0;
  char *save = NULL;
  for (char *line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
    char *eq = strchr(line, '=');
    if (!eq) continue;
    *eq = 0;
    double a, b;
    for (int k = 1; k < n; k++)
      if (param_value(files[0], line, &a) && param_value(files[k], line, &b) && a != b)
        return snprintf(out, len, "%s", line), 1;
  }
  return 0;
}

/* Figs. 3 and 4: F and T_g of each velocity observer against the swept parameter. */
static int sweep(char **files, int n, const char *prefix) {
  char param[80];
  if (!swept_parameter(files, n, param, sizeof param)) {
    fprintf(stderr, "bilayer: plot: no command-line parameter differs between the files\n");
    return 1;
  }
  char groups[64][64];
  int ng = bl_h5_list(files[0], "/observables", groups, 64);
  plotter p = {files[0], prefix, popen("gnuplot", "w"), 0};
  if (!p.gp) return fprintf(stderr, "bilayer: plot: cannot run gnuplot\n"), 1;
  fprintf(p.gp, "set terminal pngcairo size 900,650 noenhanced\nset grid\n");
  static const char *const what[2][3] = {{"F_h", "F_h_err", "flatness F of vx, vy"},
                                         {"temperature_mean", "", "granular temperature (J)"}};
  for (int q = 0; q < 2; q++) {
    char plot[4096] = "plot ";
    int curves = 0;
    for (int g = 0; g < ng; g++) {
      if (strncmp(groups[g], "velocity", 8)) continue;
      fprintf(p.gp, "$S%d << EOD\n", g);
      for (int k = 0; k < n; k++) {
        char obj[160];
        double x, y = NAN, e = 0;
        snprintf(obj, sizeof obj, "/observables/%s", groups[g]);
        if (!param_value(files[k], param, &x) || !bl_h5_read_attr(files[k], obj, what[q][0], &y))
          continue;
        if (*what[q][1]) bl_h5_read_attr(files[k], obj, what[q][1], &e);
        fprintf(p.gp, "%g %g %g\n", x, y, e);
      }
      fprintf(p.gp, "EOD\n");
      snprintf(plot + strlen(plot), sizeof plot - strlen(plot),
               "%s$S%d u 1:2:3 w yerrorlines "
               "pt 7 t '%s'",
               curves++ ? ", " : "", g, groups[g]);
    }
    if (!curves) continue;
    char name[128];
    snprintf(name, sizeof name, "sweep_%s_%s", q ? "temperature" : "flatness", param);
    out(&p, name, what[q][2]);
    fprintf(p.gp, "set xlabel '%s'\nset ylabel '%s'\n%s%s\n", param, what[q][0], plot,
            q ? "" : ", 3 w l dt 2 t 'Gaussian'");
  }
  return pclose(p.gp) != 0;
}

static int is_h5(const char *s) {
  size_t n = strlen(s);
  return n > 3 && !strcmp(s + n - 3, ".h5");
}

/* Every figure of one output file: each observer group of /observables by its type, then the
 * top view (the fuzzer's file harness calls this too, with gnuplot's input discarded). */
static void draw_all(plotter *p, char (*groups)[64], int ng) {
  for (int k = 0; k < ng; k++) {
    char g[128];
    snprintf(g, sizeof g, "/observables/%s", groups[k]);
    const char *name = groups[k];
    if (!strncmp(name, "velocity", 8))
      velocity(p, g, name);
    else if (!strncmp(name, "mixing", 6))
      series(p, g, name, "time", "mixing", "mixing order parameter", "t (s)", "fraction mixed");
    else if (!strncmp(name, "energy", 6))
      series(p, g, name, "time", "total", "total energy", "t (s)", "E (J)");
    else if (!strncmp(name, "first_collision", 15))
      first_collision(p, g, name);
    else if (!strncmp(name, "correlation", 11))
      correlation(p, g, name);
    else if (!strncmp(name, "trajectory", 10))
      trajectory(p, g, name);
  }
  top_view(p);
}

int bl_plot_command(int argc, char **argv) {
  int nfiles = 0;
  while (2 + nfiles < argc && is_h5(argv[2 + nfiles])) nfiles++;
  if (nfiles < 1 || argc > 2 + nfiles + 1) {
    fprintf(stderr, "usage: bilayer plot FILE.h5 [PREFIX] | bilayer plot A.h5 B.h5 ... [PREFIX]\n");
    return 2;
  }
  const char *given = argc == 3 + nfiles ? argv[2 + nfiles] : NULL;
  int status = 0;
  for (int f = 0; f < nfiles; f++) {
    const char *file = argv[2 + f];
    char prefix[1024];
    if (given && nfiles == 1)
      snprintf(prefix, sizeof prefix, "%s", given);
    else
      snprintf(prefix, sizeof prefix, "%.*s", (int)strlen(file) - 3, file);
    char groups[64][64], err[1024];
    if (bl_output_check(file, err, sizeof err) != BL_OK)
      return fprintf(stderr, "bilayer: plot: %s\n", err), 1;
    int ng = bl_h5_list(file, "/observables", groups, 64);
    plotter p = {file, prefix, popen("gnuplot", "w"), 0};
    if (!p.gp) return fprintf(stderr, "bilayer: plot: cannot run gnuplot (gnuplot-nox)\n"), 1;
    fprintf(p.gp, "set terminal pngcairo size 900,650 noenhanced\nset grid\nset key top right\n");
    draw_all(&p, groups, ng);
    int st = pclose(p.gp);
    if (st != 0)
      fprintf(stderr, "bilayer: plot: gnuplot failed (status %d)\n", st), status = 1;
    else if (!p.made)
      fprintf(stderr, "bilayer: plot: '%s' holds no frames and no results yet\n", file), status = 1;
    else
      fprintf(stderr, "bilayer: %d figure(s) from %s\n", p.made, file);
  }
  if (nfiles > 1) status |= sweep(argv + 2, nfiles, given ? given : "sweep");
  return status;
}
