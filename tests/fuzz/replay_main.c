/*
 * replay_main.c -- runs a fuzz target over files, without libFuzzer.
 *
 *   replay_fuzz_hdb FILE|DIR...
 *
 * Linked with a fuzz_*.c in ordinary builds (gcc, or the ASan/UBSan build),
 * so every corpus file is a regression test.  A directory stands for the
 * files in it, in name order.  Each input is passed in a buffer of exactly
 * its size, as libFuzzer does, so a read past the end is seen by ASan.
 * Exits 1 when an argument cannot be read or no input was found; a crash
 * or a violated property aborts and names the input on stderr first.
 */
#include "fuzz.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static int replay_file(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        perror(path);
        return -1;
    }
    size_t cap = 4096, len = 0;
    uint8_t *buf = malloc(cap);
    size_t got;
    while (buf && (got = fread(buf + len, 1, cap - len, fp)) > 0) {
        len += got;
        if (len == cap) {
            uint8_t *p = realloc(buf, cap *= 2);
            if (!p)
                free(buf);
            buf = p;
        }
    }
    int bad = !buf || ferror(fp);
    fclose(fp);
    if (bad) {
        fprintf(stderr, "%s: cannot read\n", path);
        free(buf);
        return -1;
    }
    /* exactly len bytes, so that ASan sees a read one past the end */
    uint8_t *exact = malloc(len ? len : 1);
    if (!exact) {
        free(buf);
        return -1;
    }
    memcpy(exact, buf, len);
    free(buf);
    fprintf(stderr, "replay: %s (%zu bytes)\n", path, len);
    LLVMFuzzerTestOneInput(exact, len);
    free(exact);
    return 1;
}

static int skip_name(const struct dirent *e) { return e->d_name[0] != '.'; }

static int replay_path(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        perror(path);
        return -1;
    }
    if (!S_ISDIR(st.st_mode))
        return replay_file(path);
    struct dirent **list;
    int n = scandir(path, &list, skip_name, alphasort);
    if (n < 0) {
        perror(path);
        return -1;
    }
    int count = 0;
    for (int i = 0; i < n; i++) {
        size_t len = strlen(path) + strlen(list[i]->d_name) + 2;
        char *full = malloc(len);
        int r = -1;
        if (full) {
            snprintf(full, len, "%s/%s", path, list[i]->d_name);
            r = replay_path(full);
            free(full);
        }
        free(list[i]);
        if (r < 0) {
            while (++i < n)
                free(list[i]);
            free(list);
            return -1;
        }
        count += r;
    }
    free(list);
    return count;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s FILE|DIR...\n", argv[0]);
        return 2;
    }
    int total = 0;
    for (int i = 1; i < argc; i++) {
        int r = replay_path(argv[i]);
        if (r < 0)
            return 1;
        total += r;
    }
    if (total == 0) {
        fprintf(stderr, "%s: no inputs found\n", argv[0]);
        return 1;
    }
    printf("replayed %d inputs\n", total);
    return 0;
}
