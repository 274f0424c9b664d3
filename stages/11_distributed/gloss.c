/* Stage 11 · Gloss and translucency
 *
 * Teaches:   a blurry reflection is a mirror reflection perturbed at random
 *            by a lobe around the mirror direction; sampling the lobe by its
 *            own density gives every ray the weight 1
 * Slides:    "Gloss/Translucency", "Other Visual Effects"
 * Sources:   Cook, Porter & Carpenter, Distributed Ray Tracing, 1984;
 *            Lafortune & Willems, the modified Phong model, 1994;
 *            Duff et al., Building an Orthonormal Basis, Revisited, 2017
 * Builds on: 05_recursive (optics_reflect, optics_refract: the axis)
 * New:       gloss_lobe(), gloss_perturb(), gloss_frame()
 */
#include "gloss.h"

#include <math.h>

void gloss_frame(vec3 a, vec3 *b1, vec3 *b2)
{
    double sign = copysign(1.0, a.z);
    double p = -1 / (sign + a.z);
    double q = a.x * a.y * p;
    *b1 = v3(1 + sign * a.x * a.x * p, sign * q, -sign * a.x);
    *b2 = v3(q, sign + a.y * a.y * p, -a.y);
}

double gloss_lobe(vec3 a, double g, vec3 w)
{
    double c = v3_dot(a, w);
    if (c <= 0)
        return 0;
    /* BEGIN SOLUTION 11.4: the lobe, normalised to integrate to 1 over the sphere */
    return (g + 1) / (2 * RT_PI) * pow(c, g);
    /* END SOLUTION, stub: return 1 / (2 * RT_PI); */
}

double gloss_perturb(vec3 a, double g, double u, double v, vec3 *w)
{
    double cos_a = 1, phi = 0, pdf = 1;
    /* BEGIN SOLUTION 11.5: draw the angle from the axis by the lobe's density, the turn around it evenly */
    /* The density of cos α is (g + 1) cos^g α on [0, 1], whose cumulative
     * distribution is cos^(g+1) α: inverting it, cos α = u^(1/(g+1)).  The
     * turn φ about the axis is uniform. */
    cos_a = pow(1 - u, 1 / (g + 1)); /* 1 - u in (0, 1]: never the horizon */
    phi = 2 * RT_PI * v;
    /* Per steradian: the density of cos α spread over the turn's 2π. */
    pdf = (g + 1) / (2 * RT_PI) * pow(cos_a, g);
    /* END SOLUTION, stub: (void)u; (void)v; */
    double sin_a = sqrt(fmax(0, 1 - cos_a * cos_a));
    vec3 b1, b2;
    gloss_frame(a, &b1, &b2);
    *w = v3_add(v3_scale(a, cos_a), v3_add(v3_scale(b1, sin_a * cos(phi)), v3_scale(b2, sin_a * sin(phi))));
    return pdf;
}
