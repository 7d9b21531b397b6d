/* moorstep-parts BERTH IN [RADIATION [RUNS]] -- the parts of a moorstep run
 * timed apart (bench/moorstep.sh): reading the berth file and the input,
 * building the model, the static equilibrium, the time stepping (moor_run,
 * best of RUNS), the records and statistics, and writing the stream to
 * /dev/null.  Prints "part seconds" lines; "stepping_cpu" is the best
 * process CPU time of the stepping (a check on a loaded machine).
 *
 * moorstep-parts --run RUNS PROGRAM [ARG...] -- the whole tool: the best of
 * RUNS wall times of running PROGRAM (fork, exec, wait; output to
 * /dev/null) and the best CPU time of the child, as "wall" and "cpu"
 * lines.  A shell's date(1) around the command would also count the start
 * of date itself (some milliseconds where processes start slowly). */
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "hdb.h"
#include "moor.h"

static double clock_s(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double now(void)
{
    return clock_s(CLOCK_MONOTONIC);
}

static int fail(const hk_error *err)
{
    fprintf(stderr, "moorstep-parts: %s\n", err->msg);
    return 1;
}

static double child_cpu(void)
{
    struct rusage ru;
    getrusage(RUSAGE_CHILDREN, &ru);
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
           (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

/* --run RUNS PROGRAM [ARG...] */
static int run_program(int runs, char **argv)
{
    double best = 1e30, best_cpu = 1e30;
    for (int i = 0; i < (runs > 0 ? runs : 1); i++) {
        double c = child_cpu(), s = now();
        pid_t pid = fork();
        if (pid < 0) {
            perror("moorstep-parts: fork");
            return 1;
        }
        if (pid == 0) {
            int fd = open("/dev/null", O_WRONLY);
            if (fd >= 0) {
                dup2(fd, STDOUT_FILENO);
                dup2(fd, STDERR_FILENO);
            }
            execvp(argv[0], argv);
            _exit(127);
        }
        int status;
        if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status)) {
            fprintf(stderr, "moorstep-parts: %s failed\n", argv[0]);
            return 1;
        }
        double e = now() - s, ec = child_cpu() - c;
        best = e < best ? e : best;
        best_cpu = ec < best_cpu ? ec : best_cpu;
    }
    printf("wall %.5f\ncpu %.5f\n", best, best_cpu);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc >= 4 && strcmp(argv[1], "--run") == 0)
        return run_program(atoi(argv[2]), argv + 3);
    if (argc < 3 || argc > 5) {
        fprintf(stderr, "usage: moorstep-parts BERTH IN [L|K|state-space [RUNS]]\n"
                        "       moorstep-parts --run RUNS PROGRAM [ARG...]\n");
        return 2;
    }
    int runs = argc > 4 ? atoi(argv[4]) : 5;
    hk_error err;
    moor_berth b;
    moor_berth_init(&b);
    double t0 = now();
    if (moor_berth_read(&b, argv[1], &err))
        return fail(&err);
    FILE *fp = fopen(argv[2], "rb");
    if (!fp) {
        perror(argv[2]);
        return 1;
    }
    hdb_set *set;
    int rc = hdb_read_set(fp, argv[2], &set, &err);
    fclose(fp);
    if (rc)
        return fail(&err);
    double t1 = now();
    moor_options opt;
    moor_options_init(&opt);
    opt.dt = b.dt;
    opt.duration = b.duration;
    opt.ramp = b.ramp;
    opt.equilibrium = b.equilibrium;
    opt.radiation = argc > 3 ? moor_radiation_parse(argv[3]) : MOOR_RADIATION_L;
    if (opt.radiation < 0) {
        fprintf(stderr, "moorstep-parts: radiation '%s': L, K or state-space\n", argv[3]);
        return 2;
    }
    moor_model m;
    if (moor_model_load(&m, set, argv[2], &b, &opt, &err))
        return fail(&err);
    double t2 = now(), x[6] = {0}, res;
    int it;
    /* as moorstep: the pretensions hold at the equilibrium */
    rc = moor_equilibrium(&m, 1, x, &res, &it, &err);
    if (!rc) {
        moor_berth_retension(&b, m.reference, x);
        rc = moor_equilibrium(&m, 0, x, &res, &it, &err);
    }
    if (rc)
        return fail(&err);
    double t3 = now(), best = 1e30, best_cpu = 1e30;
    moor_result r;
    for (int i = 0; i < (runs > 0 ? runs : 1); i++) {
        double s = now(), c = clock_s(CLOCK_PROCESS_CPUTIME_ID);
        if (moor_run(&m, &opt, x, &r, &err))
            return fail(&err);
        double e = now() - s, ec = clock_s(CLOCK_PROCESS_CPUTIME_ID) - c;
        best = e < best ? e : best;
        best_cpu = ec < best_cpu ? ec : best_cpu;
        if (i + 1 < runs)
            moor_result_free(&r);
    }
    memcpy(r.equilibrium, x, sizeof x);
    double t4 = now();
    if (moor_result_move_records(&r, &m, &opt, set, &err))
        return fail(&err);
    double t5 = now();
    FILE *out = fopen("/dev/null", "wb");
    if (!out || hdb_write_set(out, "/dev/null", set, &err))
        return out ? fail(&err) : 1;
    fclose(out);
    double t6 = now();
    printf("read %.5f\nmodel %.5f\nequilibrium %.5f\nstepping %.5f\nstepping_cpu %.5f\n"
           "records %.5f\nwrite %.5f\n",
           t1 - t0, t2 - t1, t3 - t2, best, best_cpu, t5 - t4, t6 - t5);
    moor_result_free(&r);
    moor_model_free(&m);
    hdb_set_free(set);
    moor_berth_free(&b);
    return 0;
}
