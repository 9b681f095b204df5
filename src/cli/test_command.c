/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_command.c: bilayer test [FILES or DIRS] [-j N] [--timeout S] [--junit FILE]
 * [name=value ...]: runs every *_test.lua found (or the files given), each as `bilayer scenario`
 * in its own process and its own temporary folder, N at a time, with a time limit; prints one
 * line per test and `N passed, M failed[, K skipped]`; exits 1 when anything failed, timed out or
 * crashed. A test skips by exiting with 77 (bilayer.test's skip). */
#define _DEFAULT_SOURCE /* nftw's FTW_DEPTH, mkdtemp */
#include "cli.h"

#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

enum { SKIP_STATUS = 77, MAX_TESTS = 4096, MAX_PARAMS = 200 };

typedef enum {
  PENDING,
  RUNNING,
  PASSED,
  FAILED,
  SKIPPED,
  TIMED_OUT,
  CRASHED,
  STOPPED /* by the user's Ctrl-C (or SIGTERM) to bilayer test, not by the time limit */
} test_state;
#define NSTATES 8

typedef struct {
  char *path;         /* absolute */
  char *name;         /* as found or given, for the report */
  char dir[PATH_MAX]; /* its temporary folder */
  pid_t pid;
  test_state state;
  int code; /* exit status or signal */
  double start, wall;
  int killed; /* SIGTERM sent at the time limit; SIGKILL follows */
} test_case;

typedef struct {
  test_case *t;
  size_t n;
  int jobs;
  double timeout;
  const char *junit;
  char **params;
  int nparams;
} test_run;

static test_run *collecting; /* for nftw's callback */

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int ends_with(const char *s, const char *tail) {
  size_t n = strlen(s), k = strlen(tail);
  return n >= k && strcmp(s + n - k, tail) == 0;
}

static int add_test(test_run *r, const char *path) {
  if (r->n == MAX_TESTS) return fprintf(stderr, "bilayer test: more than %d tests\n", MAX_TESTS), 0;
  char *abs = realpath(path, NULL);
  if (!abs) return fprintf(stderr, "bilayer test: '%s': %s\n", path, strerror(errno)), 0;
  r->t[r->n++] = (test_case){.path = abs, .name = strdup(path), .state = PENDING};
  return 1;
}

static int found(const char *path, const struct stat *st, int type, struct FTW *ftw) {
  (void)st, (void)ftw;
  if (type == FTW_F && ends_with(path, "_test.lua")) return !add_test(collecting, path);
  return 0;
}

static int by_path(const void *a, const void *b) {
  return strcmp(((const test_case *)a)->path, ((const test_case *)b)->path);
}

static int usage(void) {
  fprintf(stderr, "usage: bilayer test [FILES or DIRS] [-j N] [--timeout S] [--junit FILE] "
                  "[name=value ...]\n");
  return 2;
}

/* Reads the command line into r; 0 after printing what is wrong. */
static int parse(test_run *r, int argc, char **argv, char ***paths, int *npaths) {
  for (int k = 2; k < argc; k++) {
    const char *a = argv[k];
    if ((!strcmp(a, "-j") || !strcmp(a, "--timeout") || !strcmp(a, "--junit")) && k + 1 == argc)
      return fprintf(stderr, "bilayer test: %s needs a value\n", a), 0;
    char *end;
    if (!strcmp(a, "-j")) {
      long j = strtol(argv[++k], &end, 10);
      if (*end || j < 1 || j > 256) return fprintf(stderr, "bilayer test: -j wants 1 to 256\n"), 0;
      r->jobs = (int)j;
    } else if (!strcmp(a, "--timeout")) {
      r->timeout = strtod(argv[++k], &end);
      if (*end || !(r->timeout > 0))
        return fprintf(stderr, "bilayer test: --timeout wants seconds > 0\n"), 0;
    } else if (!strcmp(a, "--junit")) {
      r->junit = argv[++k];
    } else if (a[0] == '-') {
      return fprintf(stderr, "bilayer test: unknown option '%s'\n", a), 0;
    } else if (strchr(a, '=') && a[0] != '=') {
      if (r->nparams == MAX_PARAMS)
        return fprintf(stderr, "bilayer test: too many parameters\n"), 0;
      r->params[r->nparams++] = argv[k];
    } else {
      (*paths)[(*npaths)++] = argv[k];
    }
  }
  return 1;
}

static int collect(test_run *r, char **paths, int npaths) {
  static char *here[] = {"."};
  if (npaths == 0) paths = here, npaths = 1;
  collecting = r;
  for (int k = 0; k < npaths; k++) {
    struct stat st;
    if (stat(paths[k], &st) != 0)
      return fprintf(stderr, "bilayer test: '%s': %s\n", paths[k], strerror(errno)), 0;
    if (S_ISDIR(st.st_mode)) {
      if (nftw(paths[k], found, 16, FTW_PHYS) != 0) return 0;
    } else if (!add_test(r, paths[k])) {
      return 0;
    }
  }
  qsort(r->t, r->n, sizeof *r->t, by_path);
  return 1;
}

/* ---- running ---- */

static const char *self_exe(char *buf, size_t len) {
  ssize_t n = readlink("/proc/self/exe", buf, len - 1);
  if (n <= 0) return "bilayer";
  buf[n] = 0;
  return buf;
}

/* The test's own folder first on LUA_PATH: its helper modules are found by require. */
static void lua_path_with_dir(const char *path) {
  const char *old = getenv("LUA_PATH");
  const char *slash = strrchr(path, '/');
  char buf[8192];
  snprintf(buf, sizeof buf, "%.*s/?.lua;%s", (int)(slash - path), path, old ? old : ";");
  setenv("LUA_PATH", buf, 1);
}

static int start(test_run *r, test_case *t) {
  const char *tmp = getenv("TMPDIR");
  /* XXXXXX: mkdtemp's template, replaced by a unique name */
  int len = snprintf(t->dir, sizeof t->dir, "%s/bilayer-test-XXXXXX", tmp && *tmp ? tmp : "/tmp");
  if (len < 0 || (size_t)len >= sizeof t->dir)
    return fprintf(stderr, "bilayer test: TMPDIR is too long for a folder name\n"), 0;
  if (!mkdtemp(t->dir)) return fprintf(stderr, "bilayer test: mkdtemp: %s\n", strerror(errno)), 0;
  char exe[4096];
  const char *argv[MAX_PARAMS + 4];
  int n = 0;
  argv[n++] = self_exe(exe, sizeof exe);
  argv[n++] = "scenario";
  argv[n++] = t->path;
  for (int k = 0; k < r->nparams; k++) argv[n++] = r->params[k];
  argv[n] = NULL;
  t->start = now();
  t->pid = fork();
  if (t->pid < 0) return fprintf(stderr, "bilayer test: fork: %s\n", strerror(errno)), 0;
  if (t->pid == 0) { /* the test: in its folder, output into log.txt */
    signal(SIGINT, SIG_DFL), signal(SIGTERM, SIG_DFL);
    lua_path_with_dir(t->path);
    int fd = chdir(t->dir) == 0 ? open("log.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644) : -1;
    if (fd < 0 || dup2(fd, 1) < 0 || dup2(fd, 2) < 0) _exit(126);
    close(fd);
    execv(argv[0], (char *const *)argv);
    _exit(127);
  }
  t->state = RUNNING;
  return 1;
}

static int remove_entry(const char *path, const struct stat *st, int type, struct FTW *ftw) {
  (void)st, (void)type, (void)ftw;
  return remove(path);
}

static const char *state_word(const test_case *t) {
  static const char *const words[NSTATES] = {"pending", "running", "ok",    "FAIL",
                                             "skip",    "TIMEOUT", "CRASH", "STOPPED"};
  return words[t->state];
}

/* The test's log, its last `max` lines, each indented (or the SKIP line alone). */
static void show_log(const test_case *t, FILE *out, int max, int skip_line_only) {
  char path[PATH_MAX + 16], line[1024];
  snprintf(path, sizeof path, "%s/log.txt", t->dir);
  FILE *f = fopen(path, "r");
  if (!f) return;
  int total = 0;
  while (fgets(line, sizeof line, f)) total++;
  rewind(f);
  for (int k = 0; fgets(line, sizeof line, f); k++) {
    if (skip_line_only ? strncmp(line, "SKIP: ", 6) == 0 : k >= total - max)
      fprintf(out, "      %s", skip_line_only ? line + 6 : line);
  }
  fclose(f);
}

static volatile sig_atomic_t stop_all;

static void finished(test_case *t, int status) {
  t->wall = now() - t->start;
  /* (a Ctrl-C at the terminal reaches the tests too: they exit 130 or by the signal) */
  const int by_user =
      stop_all &&
      (t->killed || (WIFEXITED(status) && WEXITSTATUS(status) == 130) ||
       (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM)));
  if (by_user)
    t->state = STOPPED;
  else if (t->killed)
    t->state = TIMED_OUT;
  else if (WIFSIGNALED(status))
    t->state = CRASHED, t->code = WTERMSIG(status);
  else if (WEXITSTATUS(status) == 0)
    t->state = PASSED;
  else if (WEXITSTATUS(status) == SKIP_STATUS)
    t->state = SKIPPED;
  else
    t->state = FAILED, t->code = WEXITSTATUS(status);
  printf("%-7s %s (%.1f s)", state_word(t), t->name ? t->name : t->path, t->wall);
  if (t->state == CRASHED) printf(": crashed by signal %d (%s)", t->code, strsignal(t->code));
  if (t->state == TIMED_OUT) printf(": stopped at the time limit");
  if (t->state == STOPPED) printf(": interrupted");
  if (t->state == FAILED) printf(": exit status %d", t->code);
  printf("\n");
  if (t->state == SKIPPED) show_log(t, stdout, 0, 1);
  if (t->state != PASSED && t->state != SKIPPED) {
    show_log(t, stdout, 40, 0);
    printf("      (its folder: %s)\n", t->dir);
  }
  fflush(stdout);
}

static void on_stop(int sig) { stop_all = sig; }

/* Kills tests past the time limit: SIGTERM (they save and say where), SIGKILL 5 s later. */
static void enforce_limits(test_run *r) {
  double t_now = now();
  for (size_t k = 0; k < r->n; k++) {
    test_case *t = &r->t[k];
    if (t->state != RUNNING) continue;
    double age = t_now - t->start;
    if (!t->killed && (stop_all || age > r->timeout)) kill(t->pid, SIGTERM), t->killed = 1;
    if (t->killed && age > r->timeout + 5) kill(t->pid, SIGKILL);
  }
}

static void run_all(test_run *r) {
  size_t next = 0, running = 0;
  struct sigaction sa = {0};
  sa.sa_handler = on_stop;
  sigaction(SIGINT, &sa, NULL), sigaction(SIGTERM, &sa, NULL);
  while (next < r->n || running > 0) {
    while (!stop_all && running < (size_t)r->jobs && next < r->n)
      if (start(r, &r->t[next++])) running++;
    int status;
    pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      for (size_t k = 0; k < r->n; k++)
        if (r->t[k].state == RUNNING && r->t[k].pid == pid) finished(&r->t[k], status), running--;
      continue;
    }
    if (stop_all && next < r->n) next = r->n; /* no new tests after Ctrl-C */
    enforce_limits(r);
    usleep(20000);
  }
}

/* ---- reports ---- */

static void xml_text(FILE *f, const char *s) {
  for (; *s; s++) {
    if (*s == '<')
      fputs("&lt;", f);
    else if (*s == '>')
      fputs("&gt;", f);
    else if (*s == '&')
      fputs("&amp;", f);
    else if (*s == '"')
      fputs("&quot;", f);
    else if ((unsigned char)*s < 0x20 && *s != '\n' && *s != '\t')
      fputc(' ', f);
    else
      fputc(*s, f);
  }
}

static void xml_log(FILE *f, const test_case *t) {
  char path[PATH_MAX + 16], line[1024];
  snprintf(path, sizeof path, "%s/log.txt", t->dir);
  FILE *in = fopen(path, "r");
  if (!in) return;
  while (fgets(line, sizeof line, in)) xml_text(f, line);
  fclose(in);
}

static int write_junit(const test_run *r, const int count[NSTATES], double wall) {
  FILE *f = fopen(r->junit, "w");
  if (!f)
    return fprintf(stderr, "bilayer test: cannot write '%s': %s\n", r->junit, strerror(errno)), 0;
  fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n");
  fprintf(f,
          "<testsuite name=\"bilayer\" tests=\"%zu\" failures=\"%d\" errors=\"%d\" skipped=\"%d\" "
          "time=\"%.3f\">\n",
          r->n, count[FAILED], count[TIMED_OUT] + count[CRASHED] + count[STOPPED], count[SKIPPED],
          wall);
  for (size_t k = 0; k < r->n; k++) {
    const test_case *t = &r->t[k];
    fprintf(f, "  <testcase classname=\"bilayer\" name=\"");
    xml_text(f, t->name ? t->name : t->path);
    fprintf(f, "\" time=\"%.3f\">", t->wall);
    if (t->state == FAILED) fprintf(f, "<failure message=\"exit status %d\">", t->code);
    if (t->state == TIMED_OUT) fprintf(f, "<error message=\"timed out after %g s\">", r->timeout);
    if (t->state == CRASHED) fprintf(f, "<error message=\"crashed by signal %d\">", t->code);
    if (t->state == STOPPED) fprintf(f, "<error message=\"interrupted\">");
    if (t->state == SKIPPED) fprintf(f, "<skipped/>");
    if (t->state == FAILED || t->state == TIMED_OUT || t->state == CRASHED || t->state == STOPPED) {
      xml_log(f, t);
      fprintf(f, t->state == FAILED ? "</failure>" : "</error>");
    }
    fprintf(f, "</testcase>\n");
  }
  fprintf(f, "</testsuite>\n</testsuites>\n");
  return fclose(f) == 0;
}

int bl_test_command(int argc, char **argv) {
  test_run r = {.jobs = 1, .timeout = 600};
  r.t = calloc(MAX_TESTS, sizeof *r.t);
  r.params = calloc(MAX_PARAMS, sizeof *r.params);
  char **paths = calloc((size_t)argc, sizeof *paths);
  int npaths = 0, status = 1;
  if (!r.t || !r.params || !paths) return fprintf(stderr, "bilayer test: out of memory\n"), 1;
  if (!parse(&r, argc, argv, &paths, &npaths)) {
    status = usage();
    goto done;
  }
  if (!collect(&r, paths, npaths)) goto done;
  if (r.n == 0) {
    fprintf(stderr, "bilayer test: no *_test.lua found\n");
    goto done;
  }
  double t0 = now();
  run_all(&r);
  int count[NSTATES] = {0};
  for (size_t k = 0; k < r.n; k++) count[r.t[k].state]++;
  int bad = count[FAILED] + count[TIMED_OUT] + count[CRASHED] + count[STOPPED] + count[RUNNING] +
            count[PENDING];
  double wall = now() - t0;
  printf("%d passed, %d failed", count[PASSED], bad);
  if (count[SKIPPED]) printf(", %d skipped", count[SKIPPED]);
  if (count[TIMED_OUT]) printf(" (%d timed out)", count[TIMED_OUT]);
  if (count[CRASHED]) printf(" (%d crashed)", count[CRASHED]);
  if (count[STOPPED]) printf(" (%d interrupted)", count[STOPPED]);
  printf(" in %.1f s\n", wall);
  if (r.junit && !write_junit(&r, count, wall)) bad++;
  for (size_t k = 0; k < r.n; k++) /* the folders of failed tests stay, to look into */
    if (r.t[k].state == PASSED || r.t[k].state == SKIPPED)
      nftw(r.t[k].dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
  status = stop_all ? 130 : bad ? 1 : 0;
done:
  for (size_t k = 0; k < r.n; k++) free(r.t[k].path), free(r.t[k].name);
  free(r.t), free(r.params), free(paths);
  return status;
}
