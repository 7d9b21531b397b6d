/*
 * mesh.h -- panel meshes of hulls: reading WAMIT .gdf and HAMS .pnl files,
 * placing and mirroring them, and hydrostatics and mass properties from the
 * wetted surface.  Formats, formulas and measured accuracy: share/doc/mesh.md.
 *
 * A mesh is a list of vertices and a list of panels of four vertex indices
 * (0-based); a triangle has -1 as its fourth index.  Vertices that coincide
 * exactly are merged on reading.  The mesh keeps WAMIT's symmetry flags: with
 * isx (isy) set only the half x >= 0 (y >= 0) is stored and the body is its
 * mirror image about x = 0 (y = 0) as well.
 *
 * Errors: functions return HK_OK or a negative hk_status and fill an hk_error
 * that names the place ("hull.gdf:12: ...").  Nothing here prints, exits or
 * keeps global state.  Meshes returned through an out-parameter belong to the
 * caller (hk_mesh_free).
 */
#ifndef HYDROKIT_MESH_H
#define HYDROKIT_MESH_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "hdb.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hk_mesh {
    size_t nv, np;
    double *v;      /* [nv][3], m */
    int64_t *p;     /* [np][4], vertex indices; p[4k+3] = -1 for a triangle */
    int isx, isy;   /* WAMIT symmetry flags (0 or 1) */
    double ulen;    /* length scale of the file (ULEN), 1 when absent */
    double grav;    /* gravity from the file, 0 when absent */
} hk_mesh;

void hk_mesh_free(hk_mesh *mesh);

/* WAMIT low-order geometry: title, ULEN GRAV, ISX ISY, NPAN, then 4 vertices
 * (12 numbers) per panel, laid out on lines freely.  label names the file in
 * messages.  Coordinates are multiplied by ULEN. */
int hk_mesh_read_gdf(FILE *fp, const char *label, hk_mesh **out, hk_error *err);
/* HAMS hull mesh: "npanels nnodes isx isy", nnodes lines "id x y z", npanels
 * lines "id n v1 .. vn" (n = 3 or 4); lines starting with '#' or '-' and
 * blank lines are skipped. */
int hk_mesh_read_pnl(FILE *fp, const char *label, hk_mesh **out, hk_error *err);
/* Opens path and reads it by its extension (.gdf or .pnl, any case). */
int hk_mesh_read_file(const char *path, hk_mesh **out, hk_error *err);

/* x -> scale x + shift. */
void hk_mesh_transform(hk_mesh *mesh, double scale, const double shift[3]);
/* Reverses the vertex order of every panel (turns the normals round),
 * keeping the first vertex and so the diagonal a quadrilateral is split on. */
void hk_mesh_flip(hk_mesh *mesh);
/* Lowest z of the vertices (the keel); 0 for an empty mesh. */
double hk_mesh_zmin(const hk_mesh *mesh);
/* A new mesh of the whole body: the stored part and its mirror images, with
 * the panels of the images reversed so that they face the same way, the
 * vertices on the symmetry planes merged and both flags cleared. */
int hk_mesh_expand(const hk_mesh *mesh, hk_mesh **out, hk_error *err);

/* ---- hydrostatics ---------------------------------------------------------- */

/* The still-water plane is z = 0; moments and the restoring matrix are about
 * the origin (the reference point). */
typedef struct hk_hydro_input {
    double rho;        /* kg/m^3 */
    double g;          /* m/s^2 */
    double cog[3];     /* centre of gravity, m */
} hk_hydro_input;

typedef struct hk_hydrostatics {
    double vol3[3];     /* volume by the x, y and z components, m^3 */
    double volume;      /* their mean, m^3 */
    double spread;      /* (max - min) / mean of vol3 */
    double cob[3];      /* centre of buoyancy, m */
    double awp;         /* waterplane area, m^2 */
    double cof[2];      /* centre of flotation x, y, m */
    double wp_xx;       /* integral of x^2 over the waterplane, m^4 */
    double wp_yy;       /* integral of y^2, m^4 */
    double wp_xy;       /* integral of x y, m^4 */
    double it, il;      /* second moments about axes through the CoF, m^4:
                           it about the x-parallel axis, il about y */
    double bmt, bml;    /* metacentric radii it / V, il / V, m */
    double gmt, gml;    /* z_B + BM - z_G, m */
    double mass;        /* rho V, kg */
    double c[36];       /* restoring matrix [6][6] (WAMIT's definitions) */
    size_t n_wet;       /* panels wholly or partly below z = 0 */
    size_t n_clipped;   /* of those, cut at z = 0 */
    size_t n_lid;       /* panels lying in z = 0 (an interior lid), left out */
    size_t n_dry;       /* panels wholly above z = 0 */
    int flipped;        /* 1 when the panels faced into the body */
} hk_hydrostatics;

/* Hydrostatics of the wetted surface of the whole body (expand a half mesh
 * first).  Panels are split into triangles (a quadrilateral along its 1-3
 * diagonal) and cut at z = 0; the integrals are exact for those flat
 * triangles.  The panel orientation is found from the sign of the volume. */
int hk_mesh_hydrostatics(const hk_mesh *mesh, const hk_hydro_input *in,
                         hk_hydrostatics *out, hk_error *err);

/* Rigid-body mass matrix [6][6] about the origin (Newman 1992, p. 307) of a
 * body of mass m with its centre of gravity at cog and radii of gyration
 * gyr (about axes through the CoG parallel to x, y, z). */
void hk_mass_matrix(double m, const double cog[3], const double gyr[3], double out[36]);

/* ---- lofting from transverse sections (loft.c) ------------------------------ */

/* Transverse sections of offsets as PDSTRIP's geomet.out holds them: a line
 * "nsections symmetric draught", then per section a line "x npoints flag",
 * the npoints y values and then the npoints z values (each list starting on
 * a new line, free layout within it).  z is measured from the keel; the
 * sections must follow each other forward (x increasing). */
typedef struct hk_sections {
    size_t n;           /* sections */
    double draught;     /* waterline z above the keel from the file (0: none) */
    double *x;          /* [n] */
    size_t *npt;        /* [n] points of each section */
    size_t *off;        /* [n + 1] offsets of the sections in y and z */
    double *y, *z;      /* [off[n]] */
} hk_sections;

/* Reads a section file; errors name label:line (a wrong point count, a value
 * that is not a finite number, a truncated file). */
int hk_sections_read(FILE *fp, const char *label, hk_sections **out, hk_error *err);
void hk_sections_free(hk_sections *s);

typedef struct hk_loft_options {
    size_t panels;        /* target panel count of the mesh returned */
    int half;             /* 1: the half y >= 0 only, with ISY = 1 */
    double draught;       /* waterline z above the keel; <= 0: the file's */
    double end_grading;   /* 0..1: station spacing at the ends is (1 - this)
                             times the mean */
    double bilge_grading; /* weight of the turning angle (per radian, times
                             the girth) against arc length in the girth spacing */
    double aspect;        /* panel length / girthwise width aimed at */
} hk_loft_options;

/* Defaults: 2500 panels, whole body, the file's draught, grading 0.6 and
 * 0.15, aspect 1.5. */
void hk_loft_defaults(hk_loft_options *o);
/* Lofts the hull below the waterline: each half section resampled at the
 * same count of points by arc length (weighted by turning, so they gather at
 * the bilge), monotone cubics through the sections along x, stations graded
 * towards the ends, flat end caps (transom and bow) at the first and last
 * sections.  The mesh has the waterline at z = 0 and keeps the file's x. */
int hk_loft(const hk_sections *s, const hk_loft_options *o, hk_mesh **out, hk_error *err);

/* Writes mesh as a WAMIT low-order .gdf (a triangle repeats its third
 * vertex); title is put on the first line. */
int hk_mesh_write_gdf(FILE *fp, const hk_mesh *mesh, const char *title, hk_error *err);

/* ---- records ---------------------------------------------------------------- */

/* Adds mesh/vertices, mesh/panels and mesh/symmetry for mesh (the stored
 * part), labelled with source. */
int hk_mesh_put_records(hdb_set *set, const hk_mesh *mesh, const char *source,
                        hk_error *err);

#ifdef __cplusplus
}
#endif

#endif /* HYDROKIT_MESH_H */
