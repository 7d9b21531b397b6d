/* check.h -- the smallest test harness: CHECK(cond) counts and reports;
 * a test program returns check_summary(), non-zero when anything failed. */
#ifndef HYDROKIT_CHECK_H
#define HYDROKIT_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_failures, check_count;

#define CHECK(cond)                                                          \
    do {                                                                     \
        check_count++;                                                       \
        if (!(cond)) {                                                       \
            check_failures++;                                                \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, \
                    #cond);                                                  \
        }                                                                    \
    } while (0)

/* |a - b| <= tol * max(|b|, floor) */
#define CHECK_NEAR(a, b, tol)                                                  \
    do {                                                                       \
        double check_a_ = (a), check_b_ = (b);                                 \
        check_count++;                                                         \
        if (!(fabs(check_a_ - check_b_) <= (tol) * fmax(fabs(check_b_), 1e-300))) { \
            check_failures++;                                                  \
            fprintf(stderr, "%s:%d: CHECK_NEAR failed: %s = %.17g, %s = %.17g\n", \
                    __FILE__, __LINE__, #a, check_a_, #b, check_b_);           \
        }                                                                      \
    } while (0)

static inline int check_summary(const char *name)
{
    printf("%s: %d checks, %d failed\n", name, check_count, check_failures);
    return check_failures != 0;
}

#endif
