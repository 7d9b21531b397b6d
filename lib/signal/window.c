/* window.c -- the periodic data windows of hk_signal.h. */
#include <math.h>
#include <string.h>

#include "hk_signal.h"

static const char *const window_names[] = {"bartlett", "hann", "rect"};

const char *hk_window_name(hk_window window)
{
    if ((int)window < 0 || (size_t)window >= sizeof window_names / sizeof *window_names)
        return NULL;
    return window_names[window];
}

int hk_window_parse(const char *name, hk_window *window)
{
    for (size_t i = 0; name && i < sizeof window_names / sizeof *window_names; i++)
        if (strcmp(name, window_names[i]) == 0) {
            *window = (hk_window)i;
            return HK_OK;
        }
    return HK_EINVAL;
}

/* Periodic ("DFT-even") forms: the symmetric window of length n + 1 without
 * its last point.  That is what spectral analysis wants (the window's DFT
 * is real up to a linear phase on the n-point grid) and what
 * scipy.signal.get_window returns, so the scipy cross-check compares like
 * with like. */
void hk_window_fill(hk_window window, size_t n, double *w)
{
    const double pi = 3.14159265358979323846;
    for (size_t i = 0; i < n; i++) {
        double x = (double)i / (double)n;   /* 0 <= x < 1 */
        switch (window) {
        case HK_WINDOW_BARTLETT:
            w[i] = 1.0 - fabs(2.0 * x - 1.0);
            break;
        case HK_WINDOW_HANN:
            w[i] = 0.5 - 0.5 * cos(2.0 * pi * x);
            break;
        default:
            w[i] = 1.0;
            break;
        }
    }
}
