/* gloss.h · glossy reflection and translucency (stage 11)
 *
 * The slide "Gloss/Translucency": blurry reflections and transmissions come
 * from perturbing the reflected and transmitted rays at random about their
 * perfect directions.  How they are spread is a lobe around the perfect
 * direction a: Phong's cos^g of the angle α between a ray and a, normalised
 * so that it integrates to 1 over the directions (Lafortune & Willems,
 * "Using the Modified Phong Reflectance Model for Physically Based
 * Rendering", 1994):
 *
 *     lobe(ω) = (g + 1) / (2π) · max(0, cos α)^g
 *
 * g = 0 spreads rays evenly over the hemisphere around a; the larger g, the
 * sharper the reflection (a perfect mirror is the limit, and g = 0 in a
 * scene file means exactly that: no perturbation).  A ray drawn with
 * probability density lobe(ω) carries the weight lobe(ω) / pdf(ω) = 1: the
 * lobe neither creates nor destroys light, except that a ray perturbed to
 * the wrong side of the surface carries nothing (the caller's check).
 *
 *   gloss_lobe(a, g, w)           lobe(w) about unit axis a, per steradian
 *   gloss_perturb(a, g, u, v, &w) a unit direction w drawn from the lobe for
 *                                 (u, v) in [0, 1)²; returns its probability
 *                                 density (per steradian)
 *   gloss_frame(a, &b1, &b2)      two unit vectors that make a right-handed
 *                                 orthonormal basis with unit a (Duff et al.,
 *                                 "Building an Orthonormal Basis, Revisited",
 *                                 JCGT 2017: no branch on a near an axis)
 */
#ifndef RT_GLOSS_H
#define RT_GLOSS_H

#include "vec3.h"

double gloss_lobe(vec3 a, double g, vec3 w);
double gloss_perturb(vec3 a, double g, double u, double v, vec3 *w);
void gloss_frame(vec3 a, vec3 *b1, vec3 *b2);

#endif
