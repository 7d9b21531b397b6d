/*
 * strtodloop.c -- the floor for parsing WAMIT text: reads every
 * whitespace-separated number of the files with strtod and sums them.
 *
 *   strtodloop FILE...
 *
 * Words that are not numbers are stepped over.  Prints the count and the
 * sum, so the work cannot be optimised away.
 */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>

static char *slurp(const char *path, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    size_t cap = 1 << 16, n = 0, got;
    char *buf = malloc(cap + 1);
    while (buf && (got = fread(buf + n, 1, cap - n, fp)) > 0) {
        n += got;
        if (n == cap) {
            char *p = realloc(buf, (cap *= 2) + 1);
            if (!p)
                free(buf);
            buf = p;
        }
    }
    fclose(fp);
    if (buf)
        buf[n] = 0;
    *len = n;
    return buf;
}

int main(int argc, char **argv)
{
    double sum = 0;
    unsigned long count = 0;
    for (int i = 1; i < argc; i++) {
        size_t len;
        char *buf = slurp(argv[i], &len);
        if (!buf) {
            perror(argv[i]);
            return 1;
        }
        char *p = buf;
        while (*p) {
            while (isspace((unsigned char)*p))
                p++;
            if (!*p)
                break;
            char *end;
            double v = strtod(p, &end);
            if (end == p) {
                while (*p && !isspace((unsigned char)*p))
                    p++;
                continue;
            }
            sum += v;
            count++;
            p = end;
        }
        free(buf);
    }
    printf("%lu numbers, sum %.17g\n", count, sum);
    return 0;
}
