/* quartic.h · the real roots of a x⁴ + b x³ + c x² + d x + e, two ways (stage 07)
 *
 * The torus (torus.c) meets a ray where a quartic in t vanishes.  Two
 * solvers, so the course can show where the textbook one fails:
 *
 *   quartic_solve(a, b, c, d, e, roots)
 *        the robust solver, by isolation on the derivative: the real roots of
 *        the derivative (found the same way, down to a linear polynomial) cut
 *        the line into intervals on which the polynomial is monotone, so each
 *        interval whose ends differ in sign holds exactly one root; it is
 *        found by safeguarded Newton (a Newton step when it stays inside the
 *        shrinking bracket and converges fast, else bisection), starting
 *        from the interval between Cauchy's bound ±(1 + max |coefficient /
 *        leading coefficient|), outside which no root lies.  A root of even
 *        multiplicity does not change sign (a ray touching the surface); it
 *        lies at a root of the derivative and is taken there when the
 *        polynomial's value is within its own rounding error of 0.
 *   quartic_solve_ferrari(a, b, c, d, e, roots)
 *        the closed form of the textbooks (Ferrari's method: depress the
 *        quartic, take one real root of the resolvent cubic by Cardano,
 *        split into two quadratics), with the absolute zero tolerance
 *        (1e-9) that Graphics Gems' solver uses.  Kept to be shown failing.
 *        With a = 0 it hands the lower degree to quartic_solve.
 *
 * Both write the real roots in ascending order to roots[0 .. n−1] and return
 * n (0 to 4); a double root is written twice, a triple root three times, so
 * n counts roots with their multiplicity.  a = 0 (or more leading zeros)
 * lowers the degree; the zero polynomial has no roots (returns 0).
 *
 * Why isolation: it cannot miss a root that changes sign (each sign change
 * of a monotone piece is bracketed, and bisection always converges), it
 * never invents one (every root returned is bracketed, or a critical point
 * where the value is rounding noise), and Newton polishes each simple root
 * until the step no longer moves it: the error left is the rounding error of
 * evaluating p there divided by |p'|, nothing of the method's own (≤ 4e-15 on
 * (x−1)(x−2)(x−3)(x−4); 2e-10 for roots 1e-6 apart, where p' is only
 * ~6e-6).  A double root (a tangent ray) is found at the derivative's simple
 * root, to full precision too, where a closed form loses half the digits
 * (√ε ≈ 1e-8).  Cost: a few dozen polynomial evaluations, against one square
 * root, cube roots and an arccos for Ferrari.
 *
 * The one assumption: the zero test at a critical point allows an absolute
 * error of 8ε Σ |coefficient| max(1, |x|)ⁱ, the rounding of coefficients
 * computed from data of order 1.  So scale x for the roots of interest to be
 * of order 1 (torus.c solves in units of the torus' size); a quartic whose
 * roots are all ~1e-6 should be rescaled first, or its critical points are
 * all taken for multiple roots.  Roots closer than about √(that error /
 * |p''|) (~5e-8 for O(1) data) merge into one double root.
 *
 * Ferrari's formulas subtract large, nearly equal terms (the depressed
 * coefficients when the roots spread over many magnitudes or lie far from 0
 * relative to their spacing; the discriminants, tested against the 1e-9
 * tolerance, when roots are close), so their error grows with the
 * conditioning of the input: ~1e-15 on (x−1)(x−2)(x−3)(x−4), but 0.00364 for
 * the root 2⁻¹⁰ of a quartic with roots up to 2²⁰, two roots 1e-6 apart
 * merged into one, and a torus 1e4 away from the ray's origin missed
 * altogether (quartic_test.c, torus_test.c).  For the torus the cure is
 * mostly the conditioning, not the solver: torus.c solves about the point of
 * the ray nearest the torus, in units of its size, which keeps the
 * coefficients of order 1; on the unconditioned coefficients even this
 * solver is 0.2 off.
 */
#ifndef RT_QUARTIC_H
#define RT_QUARTIC_H

int quartic_solve(double a, double b, double c, double d, double e, double roots[4]);
int quartic_solve_ferrari(double a, double b, double c, double d, double e, double roots[4]);

#endif
