/* fab.h: the fabrication plan of a stable design - holes and insertion angles on every
 * tube, tube and cable cut lengths, tensions, labels, length groups, the bill of
 * materials, and the hazards an engineer checks before drilling.
 *
 * In:  a validated, pure tg_structure (every node the end of exactly one strut), the
 *      self-stress of stability.h (force densities, struts then cables, largest cable 1)
 *      or NULL, whether the design is certified stable, and the parts (tg_fab_parts).
 * Out: tg_fab_plan, owned by the caller and released by tg_fab_plan_free. Inside the
 *      plan every length is in metres, every force in newtons, every angle in degrees;
 *      the writers (tg_fab_render_*, tg_fab_write_dir) convert lengths to millimetres.
 * The plan code (plan.c, checks.c, units.c) is pure geometry: no I/O. fab_write.c renders
 * and writes the output folder. Hand-written: no Debian library computes these.
 *
 * Physical model (paper Sec. 2 and 6.1: tubes drilled at their extremities, bent bolts in
 * the holes, cables on threaded terminals). Coordinates are the design's times `scale`
 * (metres per design unit).
 *  - A node is an end of a strut's axis; the tube is a cylinder of outer radius
 *    r = tube_od / 2 around that axis.
 *  - Each cable meets the strut at a hole: the point where the line from the cable's far
 *    node through the node meets the outer surface on the side facing the cable, so every
 *    force still passes through the node (pin joints, Sec. 2). With theta the angle
 *    between the cable (node -> far node) and the tube axis (node -> other end of the
 *    strut), the hole centre lies r cos(theta)/sin(theta) = r/tan(theta) from the node
 *    along the axis, positive into the tube, negative beyond the node. Its azimuth is the
 *    cable's direction around the axis; the drill follows the cable direction.
 *  - Insertion angle = the acute angle between the cable line and the axis,
 *    min(theta, 180 - theta); drill tilt from the surface normal = 90 - insertion. The
 *    hole's outline on the surface is elongated along the axis to hole_d / sin(insertion)
 *    (exact along the generator line through the centre: the drill axis lies in the plane
 *    of the tube axis and the surface normal); across it is hole_d wide.
 *  - Azimuth ("angle around") is measured from the tube's reference line: the generator
 *    line in the direction of the design's +z projected on the plane normal to the axis
 *    (the design's +x when the axis is within TG_FAB_REF_MIN_SIN of z), positive by the
 *    right-hand rule about the axis from end A to end B, i.e. clockwise when looking down
 *    the tube from end A towards B. One reference line serves both ends, so a builder
 *    draws one straight line along the tube.
 *  - Tube cut length = node-to-node length + extension at each end. An end's extension is
 *    the least e >= 0 such that every hole at that end keeps edge_distance of material
 *    between its outline (centre - elongated/2 along the axis) and the tube end.
 *  - Cable: in-situ length L = hole to hole. The terminal allowance a per end is the
 *    hardware between the hole point and the start of the wire, so the wire spans L - 2a
 *    in place. Tension T = force density x node-to-node length, scaled so the most loaded
 *    cable carries `pretension`. Rest length of the wire (L - 2a) / (1 + T / (E A)); cut
 *    length = rest + 2 loop_allowance. A workshop must never cut the in-situ length.
 *  - Struts carry compression F = -force density x length, same scale. A tube buckles
 *    at the Euler load of a pin-ended column, P = pi^2 E I / l^2 with l its cut length
 *    and I = pi (D^4 - (D - 2 w)^4) / 64 (outer diameter D, wall w): the bent bolts at
 *    its ends hold it like pins, and the cut length is the longer, safe choice.
 *
 * Labels: struts S01.. and cables C001.. in the design file's order (index k gets k + 1;
 * the width grows with the count), strut ends A (struts[k].a) and B (struts[k].b); each
 * cable end reads "C017 → S03-A". Length groups: cables sorted by cut length (ties by
 * index); a group starts at the shortest unassigned cable and takes every cable whose
 * cut length is within length_bin of that first one; groups are lettered A..Z, AA, AB..
 * in increasing length, with colours from a fixed 12-colour palette in the same order.
 */
#ifndef TG_FAB_H
#define TG_FAB_H

#include "structure.h"

/* ---- parts ------------------------------------------------------------------------- */

typedef struct tg_fab_parts {
    double scale;              /* metres per design unit (> 0) */
    double tube_od;            /* m, outer diameter */
    double tube_wall;          /* m, wall thickness (mass and buckling) */
    double tube_density;       /* kg/m^3 */
    double tube_modulus;       /* Pa, Young's modulus of the tube (buckling) */
    double buckling_factor;    /* required Euler load / compression (>= 1) */
    double cable_d;            /* m, nominal cable diameter */
    double cable_modulus;      /* Pa, effective modulus of the cable */
    double cable_area;         /* m^2 metallic area; 0 = TG_FAB_FILL_FACTOR pi d^2 / 4 */
    double hole_d;             /* m, drilled hole diameter */
    double terminal_allowance; /* m per end: hole point to the start of the wire */
    double loop_allowance;     /* m per end: wire consumed by a crimped loop */
    double edge_distance;      /* m, material between a hole outline and the tube end */
    double min_ligament;       /* m, material between two hole outlines at one end */
    double min_insertion_deg;  /* degrees, smallest acceptable insertion angle */
    double clearance;          /* m, margin added to contact distances */
    double pretension;         /* N, tension of the most loaded cable */
    double length_bin;         /* m, cut lengths agreeing within this form a group */
} tg_fab_parts;

/* Metallic area / (pi d^2 / 4) of a 7x19 steel wire rope (metallic area ~0.455 d^2). */
#define TG_FAB_FILL_FACTOR 0.58

/* The documented defaults: a build like the paper's (Sec. 6.1): 60 mm stainless steel
 * tubes with 2 mm wall (8000 kg/m^3), 4 mm 7x19 stainless wire rope (effective modulus
 * 120 GPa), 6.5 mm holes for M6 bent bolts, 40 mm of terminal per end, no crimped loop,
 * 10 mm edge distance, 6 mm ligament, 20 degree minimum insertion, 5 mm clearance,
 * 1000 N pretension, 2 mm length bins, tube modulus 193 GPa (stainless steel), a safety
 * factor of 3 against buckling. scale is set to 1 (metres). */
void tg_fab_parts_default(tg_fab_parts *p);

/* Euler buckling load (N) of a pin-ended tube of the given length (m): pi^2 E I / l^2. */
double tg_fab_euler_load(const tg_fab_parts *p, double length);

/* The metallic area in use (cable_area, or the fill-factor estimate when it is 0). */
double tg_fab_cable_area(const tg_fab_parts *p);

/* Check every part value (positive, finite, hole narrower than the tube, ...). */
tg_status tg_fab_parts_validate(const tg_fab_parts *p, tg_error *err);

/* ---- units ------------------------------------------------------------------------- */

/* A length with an optional unit: "60mm", "2.3 m", "0.5in", "6cm", "2ft"; a plain number
 * is metres. *metres receives the value. TG_ERR_INVALID names the text and the units.
 * Magnitudes outside [TG_FAB_LENGTH_MIN, TG_FAB_LENGTH_MAX] (other than 0) are refused:
 * no part is a picometre or a million kilometres, and inside the range every length
 * converts to every unit and back without overflow or subnormal numbers (which strtod
 * reads from some spellings and refuses from others: a fuzz finding). */
#define TG_FAB_LENGTH_MIN 1e-12
#define TG_FAB_LENGTH_MAX 1e12
tg_status tg_fab_parse_length(const char *text, double *metres, tg_error *err);

/* Format metres in unit ("mm", "cm", "m", "in" or "ft") as the shortest text that parses
 * back to the same double (e.g. "60mm"); when no text can (a unit conversion maps a
 * coarser grid of doubles onto a finer one), the text that parses back closest, within
 * an ulp or two. buf holds at least 48 bytes. */
tg_status tg_fab_format_length(double metres, const char *unit, char *buf, size_t size,
                               tg_error *err);

/* Metres per unit for a design's units string ("m", "mm", "cm", "in", "ft"); 0 if unknown. */
double tg_fab_unit_metres(const char *unit);

/* ---- the plan ---------------------------------------------------------------------- */

typedef struct tg_fab_hole {
    int strut, end; /* end 0 = A (struts[strut].a), 1 = B */
    int node, cable, far_node;
    double theta_deg;     /* angle between cable and axis into the tube, 0..180 */
    double insertion_deg; /* min(theta, 180 - theta) */
    double tilt_deg;      /* 90 - insertion */
    double angle_deg;     /* azimuth from the reference line, [0, 360) */
    double from_node;     /* m along the axis, + into the tube, - beyond the node */
    double from_tube_end; /* m from the physical (cut) tube end to the hole centre */
    double elongated;     /* m, outline length along the axis */
    double pos[3];        /* hole centre, m */
    double dir[3];        /* unit drilling direction (node -> far node) */
} tg_fab_hole;

typedef struct tg_fab_strut {
    char label[16];
    int node[2];
    double axis_len;      /* m, node to node */
    double ext[2];        /* m, extension beyond each node */
    double cut;           /* m */
    double force;         /* N, compression (> 0 when compressed) */
    double buckling_load; /* N, Euler load of the tube (pin-ended, cut length) */
    double ref[3];        /* unit reference-line direction (normal to the axis) */
    double end_pos[2][3]; /* physical tube ends, m */
    int n_holes[2];
} tg_fab_strut;

typedef struct tg_fab_cable {
    char label[16];
    char end_label[2][48];                  /* "C017 → S03-A" for the ends at node[0], node[1] */
    char end_name[2][40];                   /* "S03-A", or an anchor's label */
    int node[2], strut[2], end[2], hole[2]; /* -1 for an end at an anchor */
    double end_pos[2][3];                   /* m: the hole, or the anchor point */
    double length;                          /* m, node to node */
    double in_situ;                         /* m, hole to hole: L */
    double wire;                            /* m, L - 2a */
    double rest;                            /* m, (L - 2a) / (1 + T/(EA)) */
    double cut;                             /* m, rest + 2 loop allowance */
    double tension;                         /* N */
    double force_density;                   /* the self-stress value (largest cable 1) */
    int group;
} tg_fab_cable;

typedef struct tg_fab_group {
    char letter[8];
    char colour[8]; /* "#rrggbb" */
    int count;
    double min_cut, max_cut, nominal_cut; /* m; nominal = midpoint */
} tg_fab_group;

typedef enum tg_fab_hazard_kind {
    TG_FAB_NOT_CERTIFIED,   /* the design is not certified stable (only with force) */
    TG_FAB_SLACK_CABLE,     /* no tension in the self-stress */
    TG_FAB_CABLE_TOO_SHORT, /* in-situ length does not exceed the two terminals */
    TG_FAB_HOLE_BEYOND_END, /* hole centre beyond the node: the tube is extended */
    TG_FAB_HOLE_CLASH,      /* ligament between two holes of one end below the minimum */
    TG_FAB_LOW_INSERTION,   /* insertion angle below the minimum */
    TG_FAB_CABLE_TUBE,      /* a cable too close to a tube it does not attach to */
    TG_FAB_TUBE_TUBE,       /* two tubes closer than 2r + clearance */
    TG_FAB_LOW_TENSION,     /* tension under TG_TOL_LOW_TENSION of the largest (warning) */
    TG_FAB_STRUT_BUCKLING   /* compression x buckling_factor above the tube's Euler load */
} tg_fab_hazard_kind;
#define TG_FAB_N_HAZARD_KINDS 10

typedef enum tg_fab_severity { TG_FAB_WARNING, TG_FAB_ERROR } tg_fab_severity;

/* The stable name of a kind ("slack_cable", ...) and of a severity ("warning"/"error"). */
const char *tg_fab_hazard_name(tg_fab_hazard_kind k);
const char *tg_fab_severity_name(tg_fab_severity s);

typedef struct tg_fab_hazard {
    tg_fab_hazard_kind kind;
    tg_fab_severity severity;
    int struts[2], cables[2], holes[2]; /* indices involved, -1 when unused */
    double value, limit;                /* the measured number and its limit (SI) */
    char message[320];
} tg_fab_hazard;

typedef struct tg_fab_bom {
    int tubes, cables, holes, bolts, terminals;
    double tube_m, tube_kg, cable_m; /* total cut lengths, tube mass */
    double longest_tube_m, longest_cable_m, max_tension_n, max_compression_n;
} tg_fab_bom;

/* What would clear the plan's contact errors (tube_tube, cable_tube), hole clashes and
 * buckling tubes, tg_fab_find_fixes (fixes.c): each remedy was planned again and found
 * free of them. */
#define TG_FAB_FIX_SCALE_STEP 0.01 /* the build factor's resolution */
#define TG_FAB_FIX_MAX_SCALE 10.0  /* no larger build is searched */
#define TG_FAB_FIX_OD_STEP 1e-4    /* m, the tube diameter's resolution (0.1 mm) */
#define TG_FAB_FIX_MAX_OD 3.0      /* no tube thicker than this times the plan's is searched */
#define TG_FAB_FIX_TEXT 96
typedef struct tg_fab_fixes {
    int searched;                                    /* tg_fab_find_fixes ran on this plan */
    int tube_tube, cable_tube, hole_clash, buckling; /* the plan's errors of those kinds */
    /* the smallest build factor (a multiple of TG_FAB_FIX_SCALE_STEP) with none, the scale
     * and z extent (m) it means; 0: none up to TG_FAB_FIX_MAX_SCALE (or a contact at 0) */
    double scale_factor, scale, height;
    int scale_other_errors;            /* errors of other kinds in that plan */
    char scale_other[TG_FAB_FIX_TEXT]; /* "kind N, ..." */
    /* the largest tube OD (m; the plan's minus a multiple of TG_FAB_FIX_OD_STEP) with none
     * at this scale; 0: none the parts allow */
    double tube_od;
    int od_other_errors;
    char od_other[TG_FAB_FIX_TEXT];
    /* hole clashes: the smallest tube OD (the plan's plus a multiple of TG_FAB_FIX_OD_STEP,
     * the wall as it is) with none, up to TG_FAB_FIX_MAX_OD times the plan's; 0: none */
    double tube_od_up;
    int up_other_errors;
    char up_other[TG_FAB_FIX_TEXT];
    /* buckling: the thinnest tube wall (m; the plan's plus a multiple of TG_FAB_FIX_OD_STEP,
     * the diameter as it is) with none, up to a solid tube; 0: none */
    double tube_wall;
    int wall_other_errors;
    char wall_other[TG_FAB_FIX_TEXT];
    /* design units: 2r + clearance over the scale, the strut axis distance a redesign should
     * keep (not checked) */
    double strut_distance;
    int plans; /* plans built by the search */
} tg_fab_fixes;

/* 1 when the search ran and found something to clear */
static inline int tg_fab_fixes_any(const tg_fab_fixes *f)
{
    return f->searched && (f->tube_tube || f->cable_tube || f->hole_clash || f->buckling);
}

typedef struct tg_fab_plan {
    tg_fab_parts parts;
    int certified; /* the caller's verdict */
    int n_struts, n_cables, n_holes, n_groups, n_hazards;
    tg_fab_strut *struts;
    tg_fab_cable *cables;
    tg_fab_hole *holes;    /* grouped by strut, end A then B, cables in index order */
    int *strut_first_hole; /* n_struts + 1 offsets into holes[] */
    tg_fab_group *groups;
    tg_fab_hazard *hazards; /* sorted: errors first, then by kind, then by index */
    tg_fab_bom bom;
    double tension_scale; /* N per (force density x metre) */
    tg_fab_fixes fixes;   /* zero until tg_fab_find_fixes */
} tg_fab_plan;

/* Build the plan and run every check. s must be valid and pure; stress has
 * tg_structure_n_members(s) values or is NULL (then every cable is slack); `certified`
 * is the caller's stability verdict (a hazard is recorded when it is 0). `out` is
 * overwritten; free it with tg_fab_plan_free even after a failure. TG_ERR_INVALID for an
 * impure design or bad parts; hazards are results, not failures. */
tg_status tg_fab_plan_build(const tg_structure *s, const double *stress, int certified,
                            const tg_fab_parts *parts, tg_fab_plan *out, tg_error *err);
/* The same with anchors: anchors[i] non-NULL names node i as a fixed attachment point off
 * the tubes (an object's, support.h), in no strut; a cable end there gets no hole: its
 * in-situ length runs to the point itself, its terminal allowance applies as at a hole.
 * Every other node must be the end of exactly one strut. NULL = no anchors (pure). */
tg_status tg_fab_plan_build_anchored(const tg_structure *s, const double *stress, int certified,
                                     const tg_fab_parts *parts, const char *const *anchors,
                                     tg_fab_plan *out, tg_error *err);
void tg_fab_plan_free(tg_fab_plan *p);

/* Fill plan->fixes for the plan built from s, stress, certified, anchors and plan->parts
 * (the same arguments as its tg_fab_plan_build_anchored): for contact errors a larger build
 * and thinner tubes, for hole clashes thicker tubes, for buckling a thicker wall, each the
 * least change on its grid that a new plan finds free of them. Nothing is searched for kinds the
 * plan does not have. Status: allocation failures of the plans built. */
tg_status tg_fab_find_fixes(const tg_structure *s, const double *stress, int certified,
                            const char *const *anchors, tg_fab_plan *plan, tg_error *err);

/* Number of hazards of severity error. */
int tg_fab_plan_errors(const tg_fab_plan *p);

/* ---- checks (checks.c; called by tg_fab_plan_build, exposed for tests) -------------- */

/* Shortest distance between segments p0-p1 and q0-q1. */
double tg_fab_segment_distance(const double p0[3], const double p1[3], const double q0[3],
                               const double q1[3]);

/* Append every hazard of the plan's geometry (everything but not-certified); sorts. */
tg_status tg_fab_run_checks(tg_fab_plan *p, tg_error *err);

/* ---- outputs (fab_write.c) --------------------------------------------------------- */

typedef struct tg_fab_source {
    const char *design_path; /* as given by the user */
    const char *design_name; /* meta name or file stem; may be NULL */
    const char *stability_class;
    int forced;
} tg_fab_source;

/* Each renders one output file as malloc'd NUL-terminated text (caller frees). */
tg_status tg_fab_render_json(const tg_fab_plan *p, const tg_fab_source *src, char **out,
                             tg_error *err);
tg_status tg_fab_render_struts_csv(const tg_fab_plan *p, char **out, tg_error *err);
tg_status tg_fab_render_cables_csv(const tg_fab_plan *p, char **out, tg_error *err);
tg_status tg_fab_render_holes_csv(const tg_fab_plan *p, char **out, tg_error *err);
tg_status tg_fab_render_bom_csv(const tg_fab_plan *p, char **out, tg_error *err);
tg_status tg_fab_render_report(const tg_fab_plan *p, const tg_fab_source *src, char **out,
                               tg_error *err);
/* The plan's fixes (tg_fab_find_fixes) as text lines, each started with lead ("" when
 * nothing was searched or there was nothing to clear). */
tg_status tg_fab_render_fixes(const tg_fab_plan *p, const char *lead, char **out, tg_error *err);
/* The same as fabrication.json's "fixes" object (malloc'd JSON text; NULL when there is
 * none, or out of memory). */
char *tg_fab_fixes_json(const tg_fab_plan *p);

struct tg_fab_print_options; /* print.h */

/* Write fabrication.json, struts.csv, cables.csv, holes.csv, bom.csv and report.txt (and,
 * when print is not NULL and enabled, cut-sheets.pdf, labels.pdf and preview.glb of
 * print.h) into a fresh temporary folder beside dir, then rename it to dir. An existing dir is
 * replaced only on success, and only when it is empty or a previous output (it holds
 * fabrication.json and no sub-folder); anything else is TG_ERR_INVALID, so a mistyped
 * -o never deletes a user's files. On failure nothing at dir changes and no temporary
 * remains. */
tg_status tg_fab_write_dir(const tg_fab_plan *p, const tg_fab_source *src, const char *dir,
                           const struct tg_fab_print_options *print, tg_error *err);

#endif
