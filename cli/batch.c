/* fmatrix --batch: the pairs of a list, one JSON line each in list order.
 * The list is read in chunks; for each, the main thread reads the matches
 * files (so that their errors can be caught into the pair's line), worker
 * threads estimate the pairs, and the main thread prints the lines in
 * order. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "batch.h"
#include "cli_common.h"
#include "json_report.h"

/* Pairs read ahead of the estimation, per thread: enough to keep every
 * thread busy to the end of a chunk, few enough that the matches of a
 * chunk are small and the progress line moves. */
#define BATCH_PAIRS_PER_THREAD 16

/* The most options a line may carry. */
#define BATCH_MAX_ARGS 64

typedef struct batch_job {
  const char *file;     /* in the list's line buffer */
  fm_estimator *e;      /* NULL when the pair failed before estimation */
  cli_matches m;
  int code;             /* the pair's exit status */
  char error[512];      /* why it failed */
  char *line;           /* the JSON line to print (malloc'd), or NULL */
} batch_job;

typedef struct batch_pool {
  batch_job *jobs;
  size_t count, next;
  pthread_mutex_t lock;
} batch_pool;

/* ---- the list ----------------------------------------------------------- */

/* The lines of the list that name a pair (trailing newline removed). */
typedef struct batch_list {
  char **lines;
  size_t count;
} batch_list;

static void list_free(batch_list *list)
{
  size_t i;
  for (i = 0; i < list->count; i++)
    free(list->lines[i]);
  free(list->lines);
}

static int is_pair_line(const char *line)
{
  line += strspn(line, " \t\r");
  return *line != '\0' && *line != '#';
}

static int read_list(const char *prog, const char *path, batch_list *list)
{
  FILE *f = strcmp(path, "-") == 0 ? stdin : fopen(path, "r");
  char *line = NULL;
  size_t size = 0, capacity = 0, number = 0, len;
  int ok = 1, reported = 0, got = CLI_LINE_END;
  list->lines = NULL;
  list->count = 0;
  if (!f) {
    cli_error(prog, "%s: cannot read the list", path);
    return 0;
  }
  while (ok && (got = cli_read_line(f, &line, &size, &len)) == CLI_LINE_READ) {
    char **grown;
    number++;
    /* A NUL would cut the file name short: another file would be read. */
    if (memchr(line, '\0', len)) {
      cli_error(prog, "%s:%zu: NUL byte: not a text list", path, number);
      ok = 0;
      reported = 1;
      break;
    }
    while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r'))
      line[--len] = '\0';
    if (!is_pair_line(line))
      continue;
    if (list->count == capacity) {
      capacity = capacity ? 2 * capacity : 64;
      grown = realloc(list->lines, capacity * sizeof *grown);
      if (!grown) {
        ok = 0;
        break;
      }
      list->lines = grown;
    }
    if (!(list->lines[list->count] = strdup(line)))
      ok = 0;
    else
      list->count++;
  }
  if (ok && got == CLI_LINE_TOO_LONG) {
    cli_error(prog, "%s:%zu: line longer than %d bytes: not a list", path,
              number + 1, CLI_MAX_LINE);
    ok = 0;
  } else if (ok && got == CLI_LINE_READ_ERROR) {
    cli_error(prog, "%s: cannot read the list: %s", path, strerror(errno));
    ok = 0;
  } else if (!ok && !reported) {
    cli_error(prog, "out of memory");
  } else if (ok && got == CLI_LINE_NO_MEMORY) {
    cli_error(prog, "out of memory");
    ok = 0;
  }
  free(line);
  if (f != stdin)
    fclose(f);
  if (!ok)
    list_free(list);
  return ok;
}

/* ---- preparing a pair (main thread) ------------------------------------- */

static fm_status set_estimator(void *e, const char *name, const char *value)
{
  return fm_estimator_set_string(e, name, value);
}

static const char *estimator_message(const void *e)
{
  return fm_estimator_message(e);
}

static void job_fail(batch_job *job, int code)
{
  job->code = code;
  fm_estimator_free(job->e);
  job->e = NULL;
}

/* The options after the file name on the line, on a copy of base. */
static void parse_line_options(const char *prog, batch_job *job, int argc,
                               char **argv, const unsigned char *base_given)
{
  size_t count = fm_options_count(FM_TABLE_ESTIMATOR);
  unsigned char *given = malloc(count);
  int i = 1;
  if (!given) {
    snprintf(job->error, sizeof job->error, "out of memory");
    job_fail(job, CLI_EXIT_FAILURE);
    return;
  }
  memcpy(given, base_given, count);
  while (i < argc) {
    int k = cli_table_option_index(FM_TABLE_ESTIMATOR, argv[i]);
    if (k < 0) {
      snprintf(job->error, sizeof job->error, "'%s' is no estimation option "
               "(a line holds a file and options --NAME VALUE)", argv[i]);
      break;
    }
    if (cli_parse_table_option(prog, FM_TABLE_ESTIMATOR, job->e,
                               set_estimator, estimator_message, argc, argv,
                               &i) < 0)
      break;
    given[k] = 1;
  }
  if (i >= argc && cli_check_options_read(prog, job->e, given))
    job->code = CLI_EXIT_OK;
  else
    job_fail(job, CLI_EXIT_USAGE);
  free(given);
}

/* Splits line in place into words; returns their count (at most max). */
static int split_words(char *line, char **words, int max)
{
  int count = 0;
  char *save = NULL, *word = strtok_r(line, " \t\r", &save);
  while (word && count < max) {
    words[count++] = word;
    word = strtok_r(NULL, " \t\r", &save);
  }
  return word ? max + 1 : count;
}

/* The pair of a list line: its options and matches, or the reason it
 * cannot be estimated. cli_error writes into job->error meanwhile. */
static void prepare_job(const char *prog, batch_job *job, char *line,
                        const fm_estimator *base, const unsigned char *given)
{
  char *words[BATCH_MAX_ARGS];
  int argc = split_words(line, words, BATCH_MAX_ARGS);
  memset(job, 0, sizeof *job);
  job->file = words[0];
  cli_error_capture(job->error, sizeof job->error);
  if (argc > BATCH_MAX_ARGS) {
    snprintf(job->error, sizeof job->error, "more than %d words on the line",
             BATCH_MAX_ARGS - 1);
    job->code = CLI_EXIT_USAGE;
  } else if (strcmp(job->file, "-") == 0) {
    /* Standard input may hold the list; several pairs cannot share it. */
    snprintf(job->error, sizeof job->error, "a pair's matches come from a "
             "file, not from standard input");
    job->code = CLI_EXIT_USAGE;
  } else if (!(job->e = fm_estimator_copy(base))) {
    snprintf(job->error, sizeof job->error, "out of memory");
    job->code = CLI_EXIT_FAILURE;
  } else {
    parse_line_options(prog, job, argc, words, given);
    /* The batch spreads the pairs over the threads: each pair runs on one
     * (its result is the same on any number). */
    if (job->e)
      fm_estimator_set_int(job->e, "threads", 1);
    if (job->e && !cli_read_matches(prog, job->file, &job->m))
      job_fail(job, CLI_EXIT_INPUT);
  }
  cli_error_capture(NULL, 0);
}

/* ---- estimating (worker threads) ---------------------------------------- */

/* {"file": FILE, "exit_status": CODE, then rest}: rest is the text after
 * the opening brace of an object. */
static char *line_for(const batch_job *job, const char *rest)
{
  char *text = NULL;
  size_t size = 0;
  FILE *f = open_memstream(&text, &size);
  if (!f)
    return NULL;
  fputs("{\"file\": ", f);
  cli_json_string(f, job->file);
  fprintf(f, ", \"exit_status\": %d, %s", job->code, rest);
  if (fclose(f) != 0) {
    free(text);
    return NULL;
  }
  return text;
}

static char *error_line(const batch_job *job)
{
  char *text = NULL, *line;
  size_t size = 0;
  FILE *f = open_memstream(&text, &size);
  if (!f)
    return NULL;
  fputs("\"error\": ", f);
  cli_json_string(f, job->error);
  fputc('}', f);
  if (fclose(f) != 0) {
    free(text);
    return NULL;
  }
  line = line_for(job, text);
  free(text);
  return line;
}

static char *result_line(const batch_job *job, const fm_result *r)
{
  char *text = NULL, *line;
  size_t size = 0;
  FILE *f = open_memstream(&text, &size);
  int written;
  if (!f)
    return NULL;
  written = cli_json_report(f, r, 1);
  if (fclose(f) != 0 || !written) {
    free(text);
    return NULL;
  }
  line = text[0] == '{' ? line_for(job, text + 1) : NULL;
  free(text);
  return line;
}

static void run_job(batch_job *job)
{
  fm_result *r = NULL;
  fm_status status;
  if (!job->e) {
    job->line = error_line(job);
    return;
  }
  status = fm_estimate(job->e, job->m.n, job->m.x1, job->m.x2, &r);
  if (status == FM_OK) {
    job->line = result_line(job, r);
  } else {
    snprintf(job->error, sizeof job->error, "%s (%s)",
             fm_estimator_message(job->e), fm_status_string(status));
    job->code = status == FM_EINVAL ? CLI_EXIT_USAGE : CLI_EXIT_FAILURE;
    job->line = error_line(job);
  }
  fm_result_free(r);
}

static void *worker(void *arg)
{
  batch_pool *pool = arg;
  for (;;) {
    size_t k;
    pthread_mutex_lock(&pool->lock);
    k = pool->next++;
    pthread_mutex_unlock(&pool->lock);
    if (k >= pool->count)
      return NULL;
    run_job(&pool->jobs[k]);
  }
}

/* Runs the jobs on up to `threads` threads (the calling one among them). */
static void run_jobs(batch_pool *pool, int threads)
{
  pthread_t id[1024];
  int t, started = 0;
  pool->next = 0;
  for (t = 1; t < threads && t < 1024 && (size_t)t < pool->count; t++) {
    if (pthread_create(&id[started], NULL, worker, pool) != 0)
      break; /* the threads already started (and this one) do the rest */
    started++;
  }
  worker(pool);
  for (t = 0; t < started; t++)
    pthread_join(id[t], NULL);
}

/* ---- the batch ---------------------------------------------------------- */

static int thread_count(const fm_estimator *base)
{
  long long threads = 1;
  long cores;
  fm_estimator_get_int(base, "threads", &threads);
  if (threads > 0)
    return (int)threads;
  cores = sysconf(_SC_NPROCESSORS_ONLN);
  return cores > 0 ? (int)(cores < 1024 ? cores : 1024) : 1;
}

/* Prints the chunk's lines in order and frees its jobs; returns the
 * largest exit status among them (CLI_EXIT_OUTPUT when a line could not
 * be made). */
static int print_jobs(batch_job *jobs, size_t count)
{
  size_t k;
  int code = CLI_EXIT_OK;
  for (k = 0; k < count; k++) {
    batch_job *job = &jobs[k];
    if (job->line) {
      fputs(job->line, stdout);
      fputc('\n', stdout);
      if (job->code > code)
        code = job->code;
    } else {
      code = CLI_EXIT_OUTPUT;
    }
    free(job->line);
    fm_estimator_free(job->e);
    cli_matches_free(&job->m);
  }
  fflush(stdout);
  return code;
}

int batch_run(const char *prog, const char *path, const fm_estimator *base,
              const unsigned char *given)
{
  batch_list list;
  batch_pool pool;
  size_t first, k, chunk;
  int code = CLI_EXIT_OK, threads = thread_count(base);
  int progress = isatty(STDERR_FILENO);
  if (!read_list(prog, path, &list))
    return CLI_EXIT_INPUT;
  chunk = (size_t)threads * BATCH_PAIRS_PER_THREAD;
  pool.jobs = malloc(chunk * sizeof *pool.jobs);
  if (!pool.jobs || pthread_mutex_init(&pool.lock, NULL) != 0) {
    free(pool.jobs);
    list_free(&list);
    cli_error(prog, "out of memory");
    return CLI_EXIT_FAILURE;
  }
  for (first = 0; first < list.count; first += pool.count) {
    int chunk_code;
    pool.count = list.count - first < chunk ? list.count - first : chunk;
    for (k = 0; k < pool.count; k++)
      prepare_job(prog, &pool.jobs[k], list.lines[first + k], base, given);
    run_jobs(&pool, threads);
    chunk_code = print_jobs(pool.jobs, pool.count);
    if (chunk_code > code)
      code = chunk_code;
    if (progress)
      fprintf(stderr, "\r%s: %zu of %zu pairs", prog, first + pool.count,
              list.count);
  }
  if (progress && list.count > 0)
    fputc('\n', stderr);
  pthread_mutex_destroy(&pool.lock);
  free(pool.jobs);
  list_free(&list);
  return code;
}
