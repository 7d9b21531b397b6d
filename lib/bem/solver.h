/* solver.h -- what solve.c and assemble.c share: the state of a run of
 * the panel solver (bem_solve, bem_solve_layer).  Internal to lib/bem. */
#ifndef HYDROKIT_BEM_SOLVER_H
#define HYDROKIT_BEM_SOLVER_H

#include <complex.h>
#include <stddef.h>

#include "bem_internal.h"
#include "green.h"

typedef enum { KIND_WAVE, KIND_ZERO, KIND_INF } problem_kind;

enum { MAX_CLS = 4 };

typedef struct solver {
    const bem_panel *p;
    size_t n;                                 /* panels (unknowns per system) */
    size_t nl;                                /* lid points of this frequency (extra equations) */
    const double (*lid)[3];                   /* them: lid_fine or lid_coarse */
    /* the lid at its finest (the mesh's lid panels or the grid of the
     * waterline's edge length), which sets m, and a coarser grid for the
     * lower frequencies (choose_lid) */
    const hk_mesh *hull;
    size_t nl_fine, nl_coarse;
    const double (*lid_fine)[3];
    double (*lid_coarse)[3];                  /* owned */
    double grid_fine, grid;                   /* grid steps, m; 0: the mesh's panels */
    double grid_coarse, grid_used;            /* lid_coarse asked for, and its step */
    /* the dense solves (dense.c): nconc classes at a time, each with a
     * workspace and the BLAS in one thread, when the threads are no more
     * than the classes (solve_one); else one after another, the BLAS with
     * its own threads */
    int nconc;
    bem_dense_work *work[MAX_CLS];
    double lid_weight;                        /* of the lid's equations: grid / grid_fine */
    int lid_fine_only;                        /* BEM_LID_FINE: no coarser grids */
    size_t m;                                 /* rows: n + nl, the leading dimension */
    size_t rows;                              /* rows of this frequency: m with the lid, else n */
    double lid_from;                          /* rad/s: the lid from this frequency up */
    int nimg, ncls;
    double img_fx[MAX_CLS], img_fy[MAX_CLS]; /* image k: x -> fx x, y -> fy y */
    double chi[MAX_CLS][MAX_CLS];             /* chi[c][k] */
    int mode_cls[6];
    double rho, g, depth;
    int threads;
    int direct;                               /* 1: Green's identity for phi; 0: sources */
    int finite_green;                         /* this frequency: finite-depth Green function */
    int finite_limit;                         /* limits in finite depth: lim below (limits.c) */
    bem_limit_green lim;
    const double *heading;
    size_t nb;
#ifdef BEM_HAVE_FINITE
    bem_green_fd *fd;
    bem_fd_point *fd_pt;                      /* m: fd's depth factors of the rows' points */
#endif
    bem_green_deep_tab *deep_tab;             /* built at the first deep-water frequency */
    double complex *K[MAX_CLS], *S[MAX_CLS];  /* column-major m x n */
    /* the direct formulation's frequency-independent part of K and S
     * (assemble.c), m x n (half the memory of K and S): the panel rows once
     * built (rank_body) with the sea-bed image as rank_finite says, the
     * lid's rows for rank_nl points on the grid rank_grid */
    double *rank_S[MAX_CLS], *rank_D[MAX_CLS];
    int rank_body, rank_finite;               /* panel rows built; with the sea-bed image */
    size_t rank_nl;                           /* lid rows built, on the grid rank_grid */
    double rank_grid;
    double complex *rhs, *phi;                /* m x (6 + nb) per class */
    size_t ncol[MAX_CLS];                     /* columns of class c: modes, then headings */
    int col_mode[MAX_CLS][6];
    int nmode[MAX_CLS];
} solver;

/* Fills the class matrices K and S of frequency nu = omega^2 / g (or of a
 * limit, kind) for s->rows rows (assemble.c): for the direct formulation
 * K = 2 pi delta_ij - int dG/dn_xi dS, for the source formulation the
 * normal velocity dS/dn_i; S = int G dS. */
void bem_assemble(solver *s, double nu, problem_kind kind);

#endif /* HYDROKIT_BEM_SOLVER_H */
