/* SPDX-License-Identifier: GPL-3.0-or-later */
/* plot.c: bilayer plot FILE.h5 [PREFIX]: the paper's pictures drawn by gnuplot from an output
 * file, each as PNG and PDF in the current folder: velocity distributions against the Gaussian
 * on a log scale (Fig. 2), the temperature series with its mean over a plate period, the mixing
 * order parameter and heights against Gamma, the energies, P(z) (Fig. 6), C(r), a trajectory
 * with its collision marks (Fig. 5) and a top view of the last frame with discs to scale
 * (Fig. 1); given several files, F and T_g against the parameter that differs (Figs. 3, 4). */
#include "bilayer_io.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define GAMMA "\xce\x93" /* UTF-8, which the cairo terminals draw */
#define GAMMA_LABEL                                                                                \
  GAMMA " = A (2\xcf\x80"                                                                          \
        "f)^2 / g"

typedef struct {
  const char *file, *prefix;
  FILE *gp;
  int made;
  FILE *fig; /* the figure being written (begin .. end), emitted once per format */
  char *text;
  size_t len;
  char what[200];
} plotter;

/* The formats of every figure: gnuplot terminal and file extension (PDF rather than SVG: gnuplot's
 * SVG draws each disc of the top view as a polygon, 11 MB for the baseline). Enhanced text: v_x, <v^2>,
 * 10^{-3} read as in print; names from the file are written noenhanced. */
static const char *const terminals[2][2] = {
    {"pngcairo size 900,650 enhanced font 'Sans,13' linewidth 1.5", "png"},
    {"pdfcairo size 6in,4.33in enhanced font 'Sans,10' linewidth 1.5", "pdf"}};

/* Starts figure PREFIX_what: its gnuplot commands go to p->fig until end(). */
static FILE *begin(plotter *p, const char *what) {
  snprintf(p->what, sizeof p->what, "%s_%s", p->prefix, what);
  p->text = NULL, p->len = 0;
  p->fig = open_memstream(&p->text, &p->len);
  return p->fig ? p->fig : p->gp; /* out of memory: drawn once, as far as it goes */
}

/* Emits the figure once per format, from a reset state (data blocks survive a reset). */
static void end(plotter *p) {
  if (!p->fig) return;
  fclose(p->fig), p->fig = NULL;
  for (int k = 0; k < 2; k++) {
    fprintf(p->gp, "reset\nset terminal %s\nset output '%s.%s'\n", terminals[k][0], p->what,
            terminals[k][1]);
    fprintf(p->gp, "set grid lc rgb '#d8d8d8'\nset key top right\nset tics nomirror\n");
    fprintf(p->gp, "%s\nunset multiplot\nset output\n", p->text ? p->text : "");
    printf("%s.%s\n", p->what, terminals[k][1]);
  }
  free(p->text), p->text = NULL;
  p->made++;
}

/* Reads columns of a group; their common length (the shortest), 0 if one is missing. */
static size_t columns(const plotter *p, const char *group, const char *const *cols, int ncols,
                      double **data) {
  size_t n = (size_t)-1;
  for (int c = 0; c < ncols; c++) {
    char path[256];
    snprintf(path, sizeof path, "%s/%s", group, cols[c]);
    size_t len = bl_h5_read_doubles(p->file, path, &data[c]);
    if (len < n) n = len;
  }
  if (n == (size_t)-1 || n == 0) {
    for (int c = 0; c < ncols; c++) free(data[c]), data[c] = NULL;
    return 0;
  }
  return n;
}

static void free_columns(double **data, int ncols) {
  for (int c = 0; c < ncols; c++) free(data[c]);
}

/* Writes columns of equal length as a gnuplot inline data block $name, column c scaled by
 * scale[c] (NULL: 1). */
static void write_block(plotter *p, const char *name, double **data, int ncols, size_t n,
                        const double *scale) {
  fprintf(p->gp, "$%s << EOD\n", name);
  for (size_t k = 0; k < n; k++) {
    for (int c = 0; c < ncols; c++)
      if (isnan(data[c][k])) /* gnuplot skips it: a gap */
        fprintf(p->gp, "NaN ");
      else
        fprintf(p->gp, "%.9g ", data[c][k] * (scale ? scale[c] : 1));
    fprintf(p->gp, "\n");
  }
  fprintf(p->gp, "EOD\n");
}

/* Columns of a group as data block $name; 0 if one is missing. lo and hi (optional): the
 * smallest positive and the largest value of column 1. */
static int block(plotter *p, const char *name, const char *group, const char *const *cols,
                 int ncols, double *lo, double *hi) {
  double *data[8] = {0};
  size_t n = columns(p, group, cols, ncols, data);
  if (!n) return 0;
  write_block(p, name, data, ncols, n, NULL);
  if (lo && hi) {
    *lo = INFINITY, *hi = 0;
    for (size_t k = 0; ncols > 1 && k < n; k++) {
      if (data[1][k] > 0 && data[1][k] < *lo) *lo = data[1][k];
      if (data[1][k] > *hi) *hi = data[1][k];
    }
  }
  free_columns(data, ncols);
  return 1;
}

/* The species an observer group is about: the part of its name after the type ("velocity_light"
 * is about "light"); "all particles" when it names none. */
static void subject(const char *group, const char *type, char *out, size_t len) {
  size_t n = strlen(type);
  snprintf(out, len, "%s", group[n] == '_' ? group + n + 1 : "all particles");
}

/* An SI prefix for values up to max: the factor that brings them to 1..1000 and its name. */
static double si_scale(double max, const char **prefix) {
  static const char *const names[] = {"p", "n", "\xc2\xb5", "m", ""};
  static const double factors[] = {1e12, 1e9, 1e6, 1e3, 1};
  for (int k = 0; k < 5; k++)
    if (max * factors[k] < 1000) return *prefix = names[k], factors[k];
  return *prefix = "", 1;
}

/* A log axis whose ticks read as powers of ten, from below the smallest value to above the
 * largest (a curve drawn with the data does not squeeze it). */
static void log_axis(FILE *f, double lo, double hi) {
  fprintf(f, "set logscale y\nset format y '10^{%%L}'\n");
  if (lo > 0 && hi > lo && isfinite(lo))
    fprintf(f, "set yrange [%g:%g]\n", pow(10, floor(log10(lo / 2))), pow(10, ceil(log10(hi * 2))));
}

static void distribution(plotter *p, const char *hg, const char *const *cols, const char *who,
                         const char *kind, const char *xlabel) {
  double lo, hi;
  if (!block(p, "H", hg, cols, 3, &lo, &hi)) return;
  char what[160];
  snprintf(what, sizeof what, "velocity_%s_%s", who, kind);
  FILE *f = begin(p, what);
  fprintf(f, "set title '%s velocity distribution of the %s particles, against the Gaussian'\n",
          kind, who);
  log_axis(f, lo, hi);
  fprintf(f,
          "set xlabel '%s'\nset ylabel 'probability density'\nset key bottom center\n"
          "plot $H u 1:($2>0?$2:1/0) w p pt 7 ps 0.8 t '%s, measured' noenhanced, "
          "$H u 1:3 w l lw 2 lc rgb 'black' t 'Gaussian of the same variance'\n",
          xlabel, who);
  end(p);
}

/* The mean of y over a centred window of width w (a running sum); NaN where the window runs past
 * the series' ends (a mean over part of a period swings with the plate). */
static void running_mean(const double *t, const double *y, size_t n, double w, double *out) {
  size_t a = 0, b = 0;
  double sum = 0;
  for (size_t k = 0; k < n; k++) {
    while (b < n && t[b] <= t[k] + w / 2) sum += y[b++];
    while (a < b && t[a] < t[k] - w / 2) sum -= y[a++];
    int whole = t[k] - w / 2 >= t[0] && t[k] + w / 2 <= t[n - 1];
    out[k] = whole && b > a ? sum / (double)(b - a) : NAN;
  }
}

/* T_g(t): every sample, thin, and its mean over one plate period (the heavy layer's T_g swings
 * with the plate at its frequency), in the SI prefix that suits it. */
static void temperature(plotter *p, const char *g, const char *who) {
  static const char *const names[] = {"time", "temperature"};
  double *c[3] = {0};
  size_t n = columns(p, g, names, 2, c);
  if (!n || !(c[2] = malloc(n * sizeof *c[2]))) {
    free_columns(c, 3);
    return;
  }
  double f = 0, max = 0, w;
  for (size_t k = 0; k < n; k++) max = fmax(max, c[1][k]);
  int known = bl_h5_read_attr(p->file, "/parameters", "plate_frequency", &f) && f > 0;
  w = known ? 1 / f : (c[0][n - 1] - c[0][0]) / 20; /* files before plate_frequency */
  running_mean(c[0], c[1], n, w, c[2]);
  const char *pre;
  double s = si_scale(max, &pre), scale[3] = {1, s, s};
  write_block(p, "T", c, 3, n, scale);
  free_columns(c, 3);
  char what[160];
  snprintf(what, sizeof what, "velocity_%s_temperature", who);
  FILE *fp = begin(p, what);
  fprintf(fp, "set title 'granular temperature of the %s particles'\n", who);
  fprintf(fp,
          "set xlabel 't (s)'\nset ylabel 'T_g = (1/2) m <v_x^2 + v_y^2>   (%sJ)'\n"
          "set format y '%%g'\nset yrange [0:*]\nset autoscale xfix\n"
          "plot $T u 1:2 w l lw 0.5 lc rgb '#a0a0a0' t 'every sample', "
          "$T u 1:3 w l lw 2.5 lc rgb '#1f4e9c' t 'mean over %s%.3g ms'\n",
          pre, known ? "one plate period, " : "", 1e3 * w);
  end(p);
}

static void velocity(plotter *p, const char *g, const char *name) {
  static const char *const h[] = {"x_h", "p_h", "gauss_h"}, *const z[] = {"x_z", "p_z", "gauss_z"};
  char hg[160], who[64];
  snprintf(hg, sizeof hg, "%s/histograms", g);
  subject(name, "velocity", who, sizeof who);
  distribution(p, hg, h, who, "horizontal", "v / v_0   (v_x and v_y pooled; v_0^2 = <v_x^2>)");
  distribution(p, hg, z, who, "vertical", "v_z / v_{0z}   (v_{0z}^2 = <v_z^2>)");
  temperature(p, g, who);
}

/* The energy observer's columns, the panel each is drawn in and its legend; a column the file
 * lacks is left out (a new one is a row here). */
static const struct {
  const char *column, *legend;
  int panel; /* 0: the small terms, 1: the potential energy and the total it dominates */
} energy_columns[] = {{"kinetic", "kinetic (translation)", 0},
                      {"rotational", "kinetic (rotation)", 0},
                      {"elastic", "elastic (contact springs)", 0},
                      {"potential", "potential m g z", 1},
                      {"total", "total", 1}};
enum { ENERGY_COLUMNS = sizeof energy_columns / sizeof *energy_columns };

static void energy(plotter *p, const char *g, const char *name) {
  double *c[ENERGY_COLUMNS + 1] = {0}, max[2] = {0, 0};
  char path[200];
  snprintf(path, sizeof path, "%s/time", g);
  size_t n = bl_h5_read_doubles(p->file, path, &c[0]);
  int have[ENERGY_COLUMNS] = {0};
  for (int k = 0; k < ENERGY_COLUMNS; k++) {
    snprintf(path, sizeof path, "%s/%s", g, energy_columns[k].column);
    have[k] = n && bl_h5_read_doubles(p->file, path, &c[k + 1]) >= n;
    for (size_t i = 0; have[k] && i < n; i++)
      max[energy_columns[k].panel] = fmax(max[energy_columns[k].panel], fabs(c[k + 1][i]));
  }
  const char *pre[2];
  double s[2] = {si_scale(max[0], &pre[0]), si_scale(max[1], &pre[1])};
  double scale[ENERGY_COLUMNS + 1] = {1};
  for (int k = 0; k < ENERGY_COLUMNS; k++) {
    scale[k + 1] = s[energy_columns[k].panel];
    if (!have[k]) free(c[k + 1]), c[k + 1] = c[0]; /* a placeholder column, not drawn */
  }
  int any = 0;
  for (int k = 0; k < ENERGY_COLUMNS; k++) any += have[k];
  if (n && any) write_block(p, "E", c, ENERGY_COLUMNS + 1, n, scale);
  for (int k = 0; k < ENERGY_COLUMNS; k++)
    if (have[k]) free(c[k + 1]);
  free(c[0]);
  if (!n || !any) return;
  char who[64];
  subject(name, "energy", who, sizeof who);
  FILE *f = begin(p, name);
  fprintf(f, "set autoscale xfix\nset multiplot layout 2,1 title 'energies of the %s%s'\n",
          strcmp(who, "all particles") ? who : "mobile particles",
          strcmp(who, "all particles") ? " particles" : "");
  for (int panel = 0; panel < 2; panel++) {
    fprintf(f, "set xlabel '%s'\nset ylabel 'E (%sJ)'\nset format y '%%g'\nplot ",
            panel ? "t (s)" : "", pre[panel]);
    int drawn = 0;
    for (int k = 0; k < ENERGY_COLUMNS; k++)
      if (have[k] && energy_columns[k].panel == panel)
        fprintf(f, "%s$E u 1:%d w l lw 1.5 t '%s'", drawn++ ? ", " : "", k + 2,
                energy_columns[k].legend);
    fprintf(f, "%s\n", drawn ? "" : "NaN t ''");
  }
  end(p);
}

/* The mixing order parameter and both mean heights against Gamma when the run swept it (a
 * ramp), else against time. */
static void mixing(plotter *p, const char *g, const char *name) {
  static const char *const cols[] = {"time", "mixing", "height_bottom", "height_top", "gamma"};
  double *c[5] = {0};
  size_t n = columns(p, g, cols, 5, c), old = 0;
  if (!n) old = n = columns(p, g, cols, 4, c); /* files before the gamma column */
  if (!n) return;
  double gmin = INFINITY, gmax = -INFINITY, top = 0;
  for (size_t k = 0; !old && k < n; k++) gmin = fmin(gmin, c[4][k]), gmax = fmax(gmax, c[4][k]);
  for (size_t k = 0; k < n; k++) top = fmax(top, c[1][k]);
  int by_gamma = !old && gmax - gmin > 1e-3;
  double scale[5] = {1, 1, 1e3, 1e3, 1};
  write_block(p, "M", c, old ? 4 : 5, n, scale);
  free_columns(c, 5);
  char who[64];
  subject(name, "mixing", who, sizeof who);
  const char *x = by_gamma ? "5" : "1";
  FILE *f = begin(p, name);
  fprintf(f, "set autoscale xfix\nset multiplot layout 2,1 title 'mixing of the layers%s'\n",
          by_gamma ? " as " GAMMA " is ramped" : "");
  fprintf(f,
          "set xlabel ''\nset ylabel 'fraction mixed'\nset yrange [0:%g]\n"
          "plot $M u %s:2 w l lw 2 t 'top-layer centres below <z_{%s}> + R_{%s}'\n",
          top > 0 ? 1.15 * top : 1, x, who, who);
  fprintf(f,
          "set xlabel '%s'\nset ylabel 'mean height (mm)'\nset yrange [*:*]\n"
          "plot $M u %s:3 w l lw 2 t '%s (bottom layer)', $M u %s:4 w l lw 2 t 'top layer'\n",
          by_gamma ? GAMMA_LABEL : "t (s)", x, who, x);
  end(p);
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
  double lo = INFINITY, hi = 0;
  for (int k = 0; k < 4; k++) {
    char x[32], y[32], bname[8];
    snprintf(x, sizeof x, "z_%s", kinds[k]), snprintf(y, sizeof y, "p_%s", kinds[k]);
    snprintf(bname, sizeof bname, "P%d", k);
    const char *cols[] = {x, y};
    double l, h;
    if (block(p, bname, hg, cols, 2, &l, &h))
      any++, lo = fmin(lo, l), hi = fmax(hi, h);
    else /* an empty block, so that the plot command stays valid */
      fprintf(p->gp, "$%s << EOD\nNaN NaN\nEOD\n", bname);
  }
  if (!any) return;
  double bs = NAN, bo = NAN;
  bl_h5_read_attr(p->file, g, "beta_same", &bs), bl_h5_read_attr(p->file, g, "beta_other", &bo);
  double cs = tail_prefactor(p, hg, "same_h", bs), co = tail_prefactor(p, hg, "other_h", bo);
  char who[64];
  subject(name, "first_collision", who, sizeof who);
  FILE *f = begin(p, name);
  fprintf(f, "set title 'P(z) of the %s particles before their first collision'\n", who);
  log_axis(f, fmax(lo, 1e-6), hi);
  fprintf(f,
          "set xlabel 'z = v . v^* / <v_{1x}^2>'\nset ylabel 'P(z)'\nset xrange [-12:12]\n"
          "set key outside below maxrows 3\n"
          "plot $P0 u 1:($2>0?$2:1/0) w p pt 7 t 'same species, horizontal', "
          "$P1 u 1:($2>0?$2:1/0) w p pt 5 t 'other species, horizontal', "
          "$P2 u 1:($2>0?$2:1/0) w p pt 6 t 'same species, 3D', "
          "$P3 u 1:($2>0?$2:1/0) w p pt 4 t 'other species, 3D', "
          "(x<0 ? %g*exp(%g*x) : 1/0) w l lw 2 lc rgb 'black' t 'predicted exp(%.3f z), same', "
          "(x<0 ? %g*exp(%g*x) : 1/0) w l lw 2 dt 2 lc rgb 'black' "
          "t 'predicted exp(%.3f z), other'\n",
          cs, bs, bs, co, bo, bo);
  end(p);
}

static void correlation(plotter *p, const char *g, const char *name) {
  static const char *const cols[] = {"r", "C_par", "C_par_err", "C_perp", "C_perp_err"};
  double *c[5] = {0};
  size_t n = columns(p, g, cols, 5, c);
  if (!n) return;
  double scale[5] = {1e3, 1, 1, 1, 1};
  write_block(p, "C", c, 5, n, scale);
  free_columns(c, 5);
  char who[64];
  subject(name, "correlation", who, sizeof who);
  FILE *f = begin(p, name);
  fprintf(f, "set title 'velocity correlations of the %s particles'\n", who);
  fprintf(f, "set xrange [0:*]\nset offsets 0, graph 0.03, graph 0.05, graph 0.05\n"
             "set xlabel 'r (mm)'\nset ylabel 'C(r) / <v_x^2>'\n"
             "plot $C u 1:2:3 w yerrorbars pt 7 t 'parallel to the separation, C_{par}', "
             "$C u 1:4:5 w yerrorbars pt 5 t 'perpendicular, C_{perp}', 0 lc rgb 'black' t ''\n");
  end(p);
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

/* A tick step of 1, 2 or 5 times a power of ten, at least x (a narrow path's ticks apart). */
static double nice_step(double x) {
  double p = pow(10, floor(log10(x)));
  return x <= p ? p : x <= 2 * p ? 2 * p : x <= 5 * p ? 5 * p : 10 * p;
}

static double nearest_image(double d, double l) { return l > 0 ? d - l * round(d / l) : d; }

/* The species groups of /particles in the order of their 1-based index (the script's order,
 * from the species dataset; files without it keep the groups' alphabetical order). */
static int species_in_order(const plotter *p, char (*out)[64], int max) {
  char names[16][64];
  int n = bl_h5_list(p->file, "/particles", names, max < 16 ? max : 16), placed = 0;
  int slot[16];
  for (int s = 0; s < n; s++) {
    char path[128];
    double *idx = NULL;
    snprintf(path, sizeof path, "/particles/%s/species", names[s]);
    slot[s] = bl_h5_read_doubles(p->file, path, &idx) ? (int)idx[0] - 1 : -1;
    free(idx);
    placed += slot[s] >= 0 && slot[s] < n;
  }
  for (int s = 0; s < n; s++) out[s][0] = 0;
  for (int s = 0; s < n; s++) {
    int k = placed == n ? slot[s] : s;
    if (k >= 0 && k < n && !out[k][0])
      snprintf(out[k], 64, "%s", names[s]);
    else
      return memcpy(out, names, sizeof names[0] * (size_t)n), n; /* indices that collide */
  }
  return n;
}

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
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; wx && k < kept; k++) lo = fmin(lo, wx[k]), hi = fmax(hi, wx[k]);
    free(wx), free(wy);
    FILE *f = begin(p, name);
    fprintf(f, "set title 'path of particle %.0f seen from above, with its collisions'\n", first);
    fprintf(
        f,
        "set size ratio -1\nset key outside below maxrows 2\nset xlabel 'x (mm), from its start'\n"
        "set ylabel 'y (mm)'\n");
    if (hi > lo) fprintf(f, "set xtics %g\n", nice_step(1e3 * (hi - lo) / 4));
    fprintf(f, "plot $J u 1:2 w l lc rgb 'gray40' t 'path'");
    char species[8][64];
    int ns = species_in_order(p, species, 8);
    for (int q = 0; q <= ns; q++) /* partner categories: the species in order, the plate last */
      fprintf(f, ", $K u ($3==%d?$1:1/0):2 w p pt 7 ps 1.2 t 'collision with %s%s'", q + 1,
              q < ns ? "a " : "the plate", q < ns ? species[q] : "");
    fprintf(f, "\n");
    end(p);
  }
  for (int k = 0; k < 4; k++) free(c[k]);
  for (int k = 0; k < 5; k++) free(m[k]);
}

/* The last frame of one species as a data block $F<s>: x, y and radius in mm. */
static int last_frame(plotter *p, const char *species, int s, double *time) {
  char path[256];
  double *pos = NULL, *t = NULL, *r = NULL, radius = 0;
  snprintf(path, sizeof path, "/particles/%s/position/value", species);
  size_t len = bl_h5_read_doubles(p->file, path, &pos);
  snprintf(path, sizeof path, "/particles/%s/position/time", species);
  size_t frames = bl_h5_read_doubles(p->file, path, &t);
  size_t per = frames && len ? len / frames / 3 : 0;
  snprintf(path, sizeof path, "/particles/%s/radius", species);
  size_t nr = bl_h5_read_doubles(p->file, path, &r); /* per particle, else the attribute */
  snprintf(path, sizeof path, "/particles/%s", species);
  if (nr < per && !bl_h5_read_attr(p->file, path, "radius", &radius)) per = 0;
  if (per) {
    *time = t[frames - 1];
    fprintf(p->gp, "$F%d << EOD\n", s);
    for (size_t i = 0; i < per; i++) {
      const double *x = pos + 3 * ((frames - 1) * per + i);
      fprintf(p->gp, "%.6g %.6g %.6g\n", 1e3 * x[0], 1e3 * x[1], 1e3 * (nr >= per ? r[i] : radius));
    }
    fprintf(p->gp, "EOD\n");
  }
  free(pos), free(t), free(r);
  return per > 0;
}

/* Fig. 1: the last frame seen from above, each particle a disc of its radius, species in the
 * order of the script (the first drawn first: the bottom layer under the top one). */
static void top_view(plotter *p) {
  char species[16][64];
  int n = species_in_order(p, species, 16);
  static const char *const colors[] = {"#c62828", "#1f4e9c", "#2e7d32", "#ef6c00"};
  char cmd[2048] = "plot ";
  double time = 0, lx, ly;
  for (int s = 0; s < n && s < 4; s++)
    if (last_frame(p, species[s], s, &time))
      snprintf(cmd + strlen(cmd), sizeof cmd - strlen(cmd),
               "%s$F%d u 1:2:3 w circles lc rgb '%s' fs transparent solid 0.8 border rgb 'black' t "
               "'%s' noenhanced",
               strlen(cmd) > 5 ? ", " : "", s, colors[s], species[s]);
  if (strlen(cmd) == 5) return; /* no frame yet: a run killed before its first flush */
  box_edges(p, &lx, &ly);
  FILE *f = begin(p, "top_view");
  fprintf(f, "set title 'top view at t = %.4g s, discs to scale'\n", time);
  fprintf(f, "set size ratio -1\nset key outside top center horizontal\nunset grid\n"
             "set xlabel 'x (mm)'\nset ylabel 'y (mm)'\n");
  if (lx > 0 && ly > 0) fprintf(f, "set xrange [0:%g]\nset yrange [0:%g]\n", 1e3 * lx, 1e3 * ly);
  fprintf(f, "%s\n", cmd);
  end(p);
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

/* An axis label for a scenario parameter: the shipped scenarios' names with their units. */
static const char *param_label(const char *name) {
  static const char *const labels[][2] = {{"coverage", "coverage c of the light layer"},
                                          {"c", "coverage c of the light layer"},
                                          {"gamma", GAMMA_LABEL},
                                          {"frequency", "plate frequency f (Hz)"},
                                          {"f", "plate frequency f (Hz)"},
                                          {"e_n", "restitution e_n"},
                                          {"mu", "friction coefficient mu"},
                                          {"seed", "seed"}};
  for (size_t k = 0; k < sizeof labels / sizeof *labels; k++)
    if (!strcmp(name, labels[k][0])) return labels[k][1];
  return name;
}

/* One sweep figure: quantity q (0: F_h, 1: T_g) of each velocity observer against param. */
static void sweep_figure(plotter *p, char **files, int n, const char *param, char (*groups)[64],
                         int ng, int q) {
  static const char *const attrs[2][2] = {{"F_h", "F_h_err"},
                                          {"temperature_mean", "temperature_err"}};
  double lo = q ? 0 : 3, hi = q ? 0 : 3, scale = 1; /* F: the Gaussian's 3 in range */
  const char *pre = "";
  for (int pass = 0; pass < 2; pass++) /* the range and the SI prefix first, then the data */
    for (int g = 0; g < ng; g++) {
      if (strncmp(groups[g], "velocity", 8)) continue;
      if (pass) fprintf(p->gp, "$S%d << EOD\n", g);
      for (int k = 0; k < n; k++) {
        char obj[160];
        double x, y = NAN, e = 0;
        snprintf(obj, sizeof obj, "/observables/%s", groups[g]);
        if (!param_value(files[k], param, &x) || !bl_h5_read_attr(files[k], obj, attrs[q][0], &y))
          continue;
        bl_h5_read_attr(files[k], obj, attrs[q][1], &e);
        if (pass)
          fprintf(p->gp, "%g %g %g\n", x, y * scale, e * scale);
        else
          lo = fmin(lo, y - e), hi = fmax(hi, y + e);
      }
      if (pass) fprintf(p->gp, "EOD\n");
      if (!pass && q) scale = si_scale(hi, &pre);
    }
  if (!(hi > lo)) return;
  char name[128], who[64];
  snprintf(name, sizeof name, "%s_%s", q ? "temperature" : "flatness", param);
  FILE *f = begin(p, name);
  fprintf(f, "set title '%s against %s'\n", q ? "granular temperature" : "flatness", param);
  double pad = 0.08 * (hi - lo) * scale;
  fprintf(f,
          "set offsets graph 0.05, graph 0.05, 0, 0\nset yrange [%g:%g]\nset format y '%%g'\n"
          "set key outside below horizontal\n",
          q ? 0 : lo * scale - pad, hi * scale + pad);
  fprintf(f, "set xlabel '%s'\n", param_label(param));
  if (q)
    fprintf(f, "set ylabel 'T_g (%sJ)'\nplot ", pre);
  else
    fprintf(f, "set ylabel 'flatness F = <v^4> / <v^2>^2   (v_x, v_y)'\nplot ");
  int curves = 0;
  for (int g = 0; g < ng; g++) {
    if (strncmp(groups[g], "velocity", 8)) continue;
    subject(groups[g], "velocity", who, sizeof who);
    fprintf(f, "%s$S%d u 1:2:3 w yerrorlines pt 7 lw 2 t '%s particles' noenhanced",
            curves++ ? ", " : "", g, who);
  }
  fprintf(f, "%s\n", q ? "" : ", 3 w l dt 2 lc rgb 'black' t 'Gaussian, F = 3'");
  end(p);
}

/* Figs. 3 and 4: F and T_g of each velocity observer against the swept parameter. Files that
 * differ in no parameter have nothing to sweep: said, and not an error. */
static int sweep(char **files, int n, const char *prefix) {
  char param[80], first[1024] = "", other[1024];
  bl_h5_read_attr_string(files[0], "/parameters", "scenario_file", first, sizeof first);
  for (int k = 1; k < n; k++) { /* a sweep is of one scenario: glued.h5 mixing.h5 is none */
    other[0] = 0;
    bl_h5_read_attr_string(files[k], "/parameters", "scenario_file", other, sizeof other);
    const char *a = strrchr(first, '/') ? strrchr(first, '/') + 1 : first;
    const char *b = strrchr(other, '/') ? strrchr(other, '/') + 1 : other;
    if (strcmp(a, b)) {
      fprintf(stderr,
              "bilayer: plot: '%s' and '%s' come from different scenarios (%s, %s): no sweep "
              "figures\n",
              files[0], files[k], *a ? a : "?", *b ? b : "?");
      return 0;
    }
  }
  if (!swept_parameter(files, n, param, sizeof param)) {
    fprintf(stderr, "bilayer: plot: no command-line parameter differs between the files: no "
                    "sweep figures\n");
    return 0;
  }
  char groups[64][64];
  int ng = bl_h5_list(files[0], "/observables", groups, 64);
  plotter p = {files[0], prefix, popen("gnuplot", "w"), 0, NULL, NULL, 0, ""};
  if (!p.gp) return fprintf(stderr, "bilayer: plot: cannot run gnuplot\n"), 1;
  for (int q = 0; q < 2; q++) sweep_figure(&p, files, n, param, groups, ng, q);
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
      mixing(p, g, name);
    else if (!strncmp(name, "energy", 6))
      energy(p, g, name);
    else if (!strncmp(name, "first_collision", 15))
      first_collision(p, g, name);
    else if (!strncmp(name, "correlation", 11))
      correlation(p, g, name);
    else if (!strncmp(name, "trajectory", 10))
      trajectory(p, g, name);
  }
  top_view(p);
}

/* Whether the figures PREFIX_*.png can be written: the folder of PREFIX is there and writable;
 * else one line saying why (gnuplot would print a block per figure and fail at the end). */
static int prefix_writable(const char *prefix) {
  const char *slash = strrchr(prefix, '/');
  char dir[1024];
  if (!slash)
    snprintf(dir, sizeof dir, ".");
  else
    snprintf(dir, sizeof dir, "%.*s", slash == prefix ? 1 : (int)(slash - prefix), prefix);
  if (access(dir, W_OK | X_OK) == 0) return 1;
  fprintf(stderr, "bilayer: plot: cannot write the figures %s_*.png: folder '%s': %s\n", prefix,
          dir, strerror(errno));
  return 0;
}

int bl_plot_command(int argc, char **argv) {
  int nfiles = 0;
  while (2 + nfiles < argc && is_h5(argv[2 + nfiles])) nfiles++;
  if (nfiles < 1 || argc > 2 + nfiles + 1) {
    const char *use = "bilayer plot FILE.h5 [PREFIX] | bilayer plot A.h5 B.h5 ... [PREFIX]";
    if (2 + nfiles < argc) /* (say which argument: a file without .h5, one too many) */
      fprintf(stderr, "bilayer: plot: '%s' is not a FILE.h5%s (usage: %s)\n", argv[2 + nfiles],
              nfiles ? " nor the last argument (PREFIX)" : "", use);
    else
      fprintf(stderr, "usage: %s\n", use);
    return 2;
  }
  const char *given = argc == 3 + nfiles ? argv[2 + nfiles] : NULL;
  if (given && !prefix_writable(given)) return 1;
  int status = 0;
  for (int f = 0; f < nfiles; f++) {
    const char *file = argv[2 + f];
    const char *base = strrchr(file, '/') ? strrchr(file, '/') + 1 : file;
    char prefix[1024];
    if (given && nfiles == 1)
      snprintf(prefix, sizeof prefix, "%s", given);
    else /* in the current folder, not beside the input */
      snprintf(prefix, sizeof prefix, "%.*s", (int)strlen(base) - 3, base);
    char groups[64][64], err[1024];
    if (bl_output_check(file, err, sizeof err) != BL_OK)
      return fprintf(stderr, "bilayer: plot: %s\n", err), 1;
    int ng = bl_h5_list(file, "/observables", groups, 64);
    plotter p = {file, prefix, popen("gnuplot", "w"), 0, NULL, NULL, 0, ""};
    if (!p.gp) return fprintf(stderr, "bilayer: plot: cannot run gnuplot (gnuplot-nox)\n"), 1;
    draw_all(&p, groups, ng);
    int st = pclose(p.gp);
    if (st != 0)
      fprintf(stderr, "bilayer: plot: gnuplot failed (status %d)\n", st), status = 1;
    else if (!p.made)
      fprintf(stderr, "bilayer: plot: '%s' holds no frames and no results yet\n", file), status = 1;
    else
      fprintf(stderr, "bilayer: %d figure(s) from %s, PNG and PDF\n", p.made, file);
  }
  if (nfiles > 1) status |= sweep(argv + 2, nfiles, given ? given : "sweep");
  return status;
}
