/* tree_dump.h · one pixel's ray tree as text, Graphviz DOT, JSON and SVG (stage 06)
 *
 * Every format shows every ray (node) of the tree with the same facts, and
 * numbers the nodes the same way (preorder, reflection before
 * transmission, the eye ray #0): its kind (eye, reflect, transmit), depth,
 * origin and direction, what it hit (primitive index, kind and the scene
 * file's line, or "miss"), the distance t, the local colour, the factor and
 * the distance attenuation it is scaled by on the way up to its parent, the
 * accumulated weight from the eye, its value, total internal reflection,
 * and whether it enters or leaves a transmitting object.
 *
 *   tree_write_text(fp, v)   an indented tree, one block of lines per ray
 *   tree_write_dot(fp, v)    a Graphviz digraph: the reflection is always
 *                            the left child and the transmission the right
 *                            one (a missing child leaves an invisible
 *                            placeholder), edges labelled with the factor
 *   tree_write_json(fp, v)   one object: the pixel, the settings, "value"
 *                            (the root's, = the pixel) and "root", each node
 *                            with "reflect" and "transmit" children or null;
 *                            numbers with 17 digits (they read back exactly)
 *   tree_dump(v, prefix, quiet, program)
 *        writes PREFIX.txt, PREFIX.dot and PREFIX.json (atomically), prints
 *        the text to stdout, and runs Graphviz's `dot` to make PREFIX.svg;
 *        without `dot` it says so on stderr and goes on.  Returns 0, or 1
 *        after printing what failed.
 *   tree_dump_pixel(tr, c, quiet, program)
 *        records the tree of pixel (c->x, c->y) through its centre (with
 *        --spd: through its top-left corner, the ray SPD traces, which it
 *        says on stderr) and dumps it to c->out as above.  0, or 1.
 */
#ifndef RT_TREE_DUMP_H
#define RT_TREE_DUMP_H

#include <stdbool.h>
#include <stdio.h>

#include "06_ray_tree/tree.h"

typedef struct {
    const trace_node *root;
    const tracer *tr;  /* what it was traced with: the scene and the stop rules */
    int x, y;          /* the pixel */
    double px, py;     /* the film position of the eye ray */
} tree_view;

void tree_write_text(FILE *fp, const tree_view *v);
void tree_write_dot(FILE *fp, const tree_view *v);
void tree_write_json(FILE *fp, const tree_view *v);
int tree_dump(const tree_view *v, const char *prefix, bool quiet, const char *program);
int tree_dump_pixel(const tracer *tr, const tree_cli *c, bool quiet, const char *program);

#endif
