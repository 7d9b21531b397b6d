/* wamit2db -- import a WAMIT run (or HAMS files in WAMIT format) into an HDB
 * stream.  See wamit2db(1) and share/doc/wamit.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "hdb.h"
#include "wamit.h"

static const char usage_text[] =
    "Usage: wamit2db [options] PATH... > OUT.hdb\n"
    "Import a WAMIT run into an HDB stream: dimensional SI records (share/doc/schema.md).\n"
    "PATH is a WAMIT file (.1 .2 .3 .3fk .3sc .4 .7 .8 .9 .hst .10d .10s .11d .11s .12d\n"
    ".12s .cfg .pot .frc .out .gdf), a run's basename (dir/tanker finds dir/tanker.1,\n"
    "dir/tanker.3, ...) or a directory holding one run.\n"
    "\n"
    "Options (they override what the files say):\n"
    "  -o, --output FILE     write to FILE (atomically) instead of stdout\n"
    "      --ulen L          length scale ULEN in m (else .out, .gdf, 1)\n"
    "      --rho RHO         water density in kg/m^3 (else .out, .frc, 1025)\n"
    "      --g G             gravity in m/s^2 (else .out, .gdf, 9.80665)\n"
    "      --depth H         water depth in m, or inf (else .out, .pot, inf)\n"
    "      --first-column K  period|omega|kl|nul or 1..4 (else .cfg IPEROUT/IPERIO, period)\n"
    "      --writer W        wamit|hams: who wrote the files (default wamit)\n"
    "      --conjugate       flip the sign of Im of .2 .3 .4 (HAMS 2021-12-13..2023-03-11)\n"
    "  -q, --quiet           no report or summary on stderr\n"
    "      --help            this help\n"
    "      --version         the version\n"
    "\n"
    "Standard input ('-') is not read: a WAMIT run is several files.\n"
    "Exit status: 0 success, 1 failure, 2 usage error.\n";

typedef struct args {
    const char *out;
    int quiet;
    wamit_options opt;
    const char **paths;
    size_t npaths;
} args;

static int parse_first_column(const char *s, int *k)
{
    static const char *const names[4] = {"period", "omega", "kl", "nul"};
    for (int i = 0; i < 4; i++)
        if (strcmp(s, names[i]) == 0 || (s[0] == '1' + i && s[1] == 0)) {
            *k = i + 1;
            return 0;
        }
    return -1;
}

static int number_option(const hk_tool *tool, const char *name, const char *v, double *out,
                         int allow_inf)
{
    if (!v)
        return hk_cli_usage(tool, "%s needs a value", name);
    if (hk_parse_double(v, out, allow_inf) != 0 || !(*out > 0))
        return hk_cli_usage(tool, "%s: '%s' is not a positive number%s", name, v,
                            allow_inf ? " or inf" : "");
    return 0;
}

static int parse_option(const hk_tool *tool, int argc, char **argv, int *i, args *a)
{
    const char *s = argv[*i];
    if (strcmp(s, "-q") == 0 || strcmp(s, "--quiet") == 0) {
        a->quiet = 1;
        return 0;
    }
    if (strcmp(s, "--conjugate") == 0) {
        a->opt.conjugate = 1;
        return 0;
    }
    if (strcmp(s, "-o") == 0 || hk_cli_is_option(s, "--output")) {
        a->out = strcmp(s, "-o") == 0 ? (*i + 1 < argc ? argv[++*i] : NULL)
                                      : hk_cli_option_value(argc, argv, i, "--output");
        return a->out ? 0
                      : hk_cli_usage(tool, "%s needs a file name",
                                     strcmp(s, "-o") == 0 ? "-o" : "--output");
    }
    if (hk_cli_is_option(s, "--ulen"))
        return number_option(tool, "--ulen", hk_cli_option_value(argc, argv, i, "--ulen"),
                             &a->opt.ulen, 0);
    if (hk_cli_is_option(s, "--rho"))
        return number_option(tool, "--rho", hk_cli_option_value(argc, argv, i, "--rho"),
                             &a->opt.rho, 0);
    if (hk_cli_is_option(s, "--g"))
        return number_option(tool, "--g", hk_cli_option_value(argc, argv, i, "--g"), &a->opt.g, 0);
    if (hk_cli_is_option(s, "--depth"))
        return number_option(tool, "--depth", hk_cli_option_value(argc, argv, i, "--depth"),
                             &a->opt.depth, 1);
    if (hk_cli_is_option(s, "--first-column")) {
        const char *v = hk_cli_option_value(argc, argv, i, "--first-column");
        if (!v || parse_first_column(v, &a->opt.first_column) != 0)
            return hk_cli_usage(tool, "--first-column: expected period, omega, kl, nul or 1..4");
        return 0;
    }
    if (hk_cli_is_option(s, "--writer")) {
        const char *v = hk_cli_option_value(argc, argv, i, "--writer");
        if (v && strcmp(v, "wamit") == 0)
            a->opt.writer = WAMIT_BY_WAMIT;
        else if (v && strcmp(v, "hams") == 0)
            a->opt.writer = WAMIT_BY_HAMS;
        else
            return hk_cli_usage(tool, "--writer: expected wamit or hams");
        return 0;
    }
    return hk_cli_usage(tool, "unknown option '%s'", s);
}

/* Returns -1 to go on, or an exit code. */
static int parse_args(const hk_tool *tool, int argc, char **argv, args *a)
{
    memset(a, 0, sizeof *a);
    wamit_options_init(&a->opt);
    a->paths = malloc((size_t)argc * sizeof *a->paths);
    if (!a->paths) {
        hk_cli_error(tool, "out of memory");
        return HK_EXIT_FAILURE;
    }
    int only_paths = 0;
    for (int i = 1; i < argc; i++) {
        const char *s = argv[i];
        if (!only_paths && strcmp(s, "--help") == 0) {
            fputs(usage_text, stdout);
            return HK_EXIT_OK;
        }
        if (!only_paths && strcmp(s, "--version") == 0)
            return hk_cli_version(tool);
        if (!only_paths && strcmp(s, "--") == 0) {
            only_paths = 1;
            continue;
        }
        if (!only_paths && s[0] == '-' && s[1] != 0) {
            int rc = parse_option(tool, argc, argv, &i, a);
            if (rc)
                return rc;
            continue;
        }
        if (!only_paths && strcmp(s, "-") == 0)
            return hk_cli_usage(tool, "'-': reading standard input is not supported (a WAMIT "
                                "run is several files): give the files, their basename or "
                                "their directory");
        a->paths[a->npaths++] = s;
    }
    if (a->npaths == 0)
        return hk_cli_usage(tool, "no WAMIT files or basename given");
    return -1;
}

static void print_report(const hk_tool *tool, const wamit_report *rep, const hdb_set *set)
{
    for (size_t i = 0; i < rep->n; i++)
        fprintf(stderr, "%s: %s\n", tool->name, rep->lines[i]);
    char *summary = NULL;
    if (wamit_summary(set, &summary, NULL) == HK_OK) {
        fprintf(stderr, "%s: %s\n", tool->name, summary);
        free(summary);
    }
}

int main(int argc, char **argv)
{
    hk_tool tool;
    hk_cli_init(&tool, "wamit2db", argc, argv);
    args a;
    int code = parse_args(&tool, argc, argv, &a);
    if (code >= 0) {
        free(a.paths);
        return code;
    }
    hk_error err;
    hdb_set *set = NULL;
    wamit_report rep;
    wamit_report_init(&rep);
    int rc = hdb_set_new(&set, &err);
    if (!rc)
        rc = wamit_import(a.paths, a.npaths, &a.opt, set, &rep, &err);
    if (!rc)
        rc = hk_cli_write_set(&tool, set, a.out, &err);
    if ((rc == HK_OK || rc == HK_EPIPE) && !a.quiet)
        print_report(&tool, &rep, set);
    code = hk_cli_finish(&tool, rc, &err);
    wamit_report_free(&rep);
    hdb_set_free(set);
    free(a.paths);
    return code;
}
