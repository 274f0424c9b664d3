/* Stage 07 · Surfaces: the real roots of a quartic
 *
 * Teaches:   a closed form is not a robust method: isolating the roots
 *            between the derivative's roots and polishing each by
 *            safeguarded Newton finds every root as precisely as the
 *            coefficients allow, where Ferrari's formulas lose digits (or
 *            whole roots) to cancellation
 * Slides:    "History of Intersection Algorithms" (tori; solving the quartic is
 *            not in the lecture)
 * Builds on: nothing
 * New:       quartic_solve(), quartic_solve_ferrari()
 */
#include "quartic.h"

#include <assert.h>
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#define MAX_DEGREE 4
#define MAX_ITERATIONS 200 /* bisection alone halves a bracket of Cauchy's bound to one ulp in ~1100 steps
                            * at worst, but Newton takes over near the root: ~10 steps in practice */

/* ------------------------------------------------------------ the robust solver */

/* p(x) = p[0] + p[1] x + … + p[n] xⁿ by Horner's rule; also its derivative
 * and size = Σ |p[i]| max(1, |x|)ⁱ, the scale of p's rounding error at x. */
static double eval(const double *p, int n, double x, double *dp, double *size)
{
    double f = p[n], df = 0, sum = fabs(p[n]), ax = fmax(1, fabs(x));
    for (int i = n - 1; i >= 0; i--) {
        df = df * x + f;
        f = f * x + p[i];
        sum = sum * ax + fabs(p[i]);
    }
    if (dp)
        *dp = df;
    if (size)
        *size = sum;
    return f;
}

/* The one root of p in (lo, hi), where p(lo) and p(hi) differ in sign and p
 * is monotone: Newton's step when it lands inside the bracket and at least
 * halves the step before last, else bisection (rtsafe's rule, Numerical
 * Recipes §9.4).  Stops when the step no longer moves x. */
static double refine(const double *p, int n, double lo, double hi)
{
    bool rising = eval(p, n, lo, NULL, NULL) < 0;
    double x = 0.5 * (lo + hi), step = hi - lo, step_before = step;
    for (int i = 0; i < MAX_ITERATIONS; i++) {
        double df, f = eval(p, n, x, &df, NULL);
        if (f == 0)
            return x;
        if ((f < 0) == rising)
            lo = x;
        else
            hi = x;
        double next = x - f / df;
        bool newton_ok = next > lo && next < hi && fabs(2 * f) < fabs(step_before * df);
        step_before = step;
        if (!newton_ok)
            next = lo + 0.5 * (hi - lo);
        step = next - x;
        if (next == x || next <= lo || next >= hi)
            return x; /* the bracket is down to adjacent doubles, or Newton has converged */
        x = next;
    }
    return x;
}

/* The real roots of p (degree ≤ n) in ascending order, each multiple root
 * repeated; returns how many (at most n). */
static int solve(const double *p, int n, double *roots)
{
    while (n > 0 && p[n] == 0)
        n--;
    if (n == 0)
        return 0;
    if (n == 1) {
        roots[0] = -p[0] / p[1];
        return 1;
    }

    /* The derivative's roots (with multiplicity) cut the line into pieces on
     * which p is monotone. */
    double dp[MAX_DEGREE] = {0}, crit[MAX_DEGREE];
    for (int i = 1; i <= n; i++)
        dp[i - 1] = i * p[i];
    int n_crit = solve(dp, n - 1, crit);

    /* Cauchy's bound: every root has |x| < 1 + max |p[i] / p[n]|. */
    double bound = 0;
    for (int i = 0; i < n; i++)
        bound = fmax(bound, fabs(p[i] / p[n]));
    bound += 1;

    /* Walk the ends of the pieces: −bound, the distinct critical points,
     * +bound.  A piece whose ends differ in sign holds one simple root.  A
     * critical point where p is within its rounding error of 0 is a multiple
     * root, of multiplicity one more than the derivative's root there; a run
     * of such points with no sign change between them is one cluster, one
     * multiple root (taken where |p| is least), so the count never exceeds n. */
    int count = 0, cluster_mult = 0;
    double cluster_x = 0, cluster_f = 0;
    double x_prev = -bound, f_prev = eval(p, n, -bound, NULL, NULL);
    for (int i = 0; i <= n_crit;) {
        double x = bound;
        int mult = 0;
        if (i < n_crit) {
            x = crit[i];
            while (i < n_crit && crit[i] == x) { /* a multiple root of the derivative */
                mult++;
                i++;
            }
            if (!(x > x_prev && x < bound))
                continue; /* rounding put it outside the bound: p is monotone there */
        } else {
            i++; /* the last end, +bound */
        }
        double size, f = eval(p, n, x, NULL, &size);
        /* Horner's rounding error is at most 2n u Σ|p[i]||x|ⁱ, u = ε/2
         * (Higham, Accuracy and Stability of Numerical Algorithms, §5.1).
         * Coefficients computed from data of order 1 (quartic.h) carry
         * absolute errors of a few ε too, seen even at x = 0 where the sum
         * would be |p[0]| alone: hence max(1, |x|), and twice Horner's bound. */
        if (mult > 0 && fabs(f) <= 2 * n * DBL_EPSILON * size) {
            if (cluster_mult == 0 || fabs(f) < cluster_f) {
                cluster_x = x;
                cluster_f = fabs(f);
            }
            cluster_mult += mult;
            f = 0;
        } else {
            if (cluster_mult > 0) { /* the cluster ended: a root of multiplicity Σ mult + 1 */
                for (int k = 0; k <= cluster_mult; k++)
                    roots[count++] = cluster_x;
                cluster_mult = 0;
            } else if ((f < 0) != (f_prev < 0)) {
                roots[count++] = refine(p, n, x_prev, x);
            }
        }
        x_prev = x;
        f_prev = f;
    }
    assert(count <= n && cluster_mult == 0); /* p(±bound) ≠ 0 closes every cluster */
    return count;
}

int quartic_solve(double a, double b, double c, double d, double e, double roots[4])
{
    double p[5] = {e, d, c, b, a};
    return solve(p, 4, roots);
}

/* ------------------------------------------------------------ Ferrari, as the textbooks have it */

/* The absolute tolerance below which the textbook solvers call a number 0
 * (EQN_EPS in Graphics Gems I, "Cubic and Quartic Roots", Schwarze 1990). */
#define FERRARI_EPS 1e-9
#define PI 3.14159265358979323846

static bool is_zero(double x) { return x > -FERRARI_EPS && x < FERRARI_EPS; }

/* x² + p x + q = 0 by the schoolbook formula; a double root twice. */
static int naive_quadratic(double p, double q, double *x)
{
    double disc = p * p / 4 - q;
    if (is_zero(disc)) {
        x[0] = x[1] = -p / 2;
        return 2;
    }
    if (disc < 0)
        return 0;
    double root = sqrt(disc);
    x[0] = -p / 2 - root;
    x[1] = -p / 2 + root;
    return 2;
}

/* x³ + a x² + b x + c = 0 by Cardano's formula (all real roots). */
static int cardano(double a, double b, double c, double *x)
{
    /* Depress with x = y − a/3: y³ + 3P y + 2Q = 0. */
    double P = (3 * b - a * a) / 9;
    double Q = (2 * a * a * a - 9 * a * b + 27 * c) / 54;
    double disc = Q * Q + P * P * P;
    int n;
    if (is_zero(disc)) {
        if (is_zero(Q)) {
            x[0] = 0;
            n = 1;
        } else {
            double u = cbrt(-Q);
            x[0] = 2 * u;
            x[1] = -u;
            n = 2;
        }
    } else if (disc < 0) { /* three real roots: the trigonometric form */
        double phi = acos(-Q / sqrt(-P * P * P)) / 3;
        double m = 2 * sqrt(-P);
        x[0] = m * cos(phi);
        x[1] = -m * cos(phi + PI / 3);
        x[2] = -m * cos(phi - PI / 3);
        n = 3;
    } else {
        double root = sqrt(disc);
        x[0] = cbrt(root - Q) - cbrt(root + Q);
        n = 1;
    }
    for (int i = 0; i < n; i++)
        x[i] -= a / 3;
    return n;
}

int quartic_solve_ferrari(double a, double b, double c, double d, double e, double roots[4])
{
    if (a == 0) {
        /* Not the case this solver is kept for; defer to the robust one. */
        return quartic_solve(a, b, c, d, e, roots);
    }
    double A = b / a, B = c / a, C = d / a, D = e / a;

    /* Depress with x = y − A/4: y⁴ + p y² + q y + r = 0. */
    double A2 = A * A;
    double p = B - 3 * A2 / 8;
    double q = C - A * B / 2 + A2 * A / 8;
    double r = D - A * C / 4 + A2 * B / 16 - 3 * A2 * A2 / 256;
    int n = 0;
    if (is_zero(r)) {
        /* y (y³ + p y + q) = 0 */
        roots[n++] = 0;
        n += cardano(0, p, q, roots + n);
    } else {
        /* y⁴ + p y² + q y + r = (y² + z)² − ((2z − p) y² − q y + z² − r): the
         * bracket is a perfect square (v y − u)² when z is a root of the
         * resolvent cubic z³ − (p/2) z² − r z + (r p/2 − q²/8) = 0; then
         * y² + z = ±(v y − u) are two quadratics. */
        double z[3];
        cardano(-p / 2, -r, r * p / 2 - q * q / 8, z);
        double u2 = z[0] * z[0] - r, v2 = 2 * z[0] - p;
        double u = is_zero(u2) ? 0 : u2 > 0 ? sqrt(u2) : NAN;
        double v = is_zero(v2) ? 0 : v2 > 0 ? sqrt(v2) : NAN;
        if (isnan(u) || isnan(v))
            return 0;
        if (q < 0)
            v = -v; /* so that 2 u v = q */
        n += naive_quadratic(-v, z[0] + u, roots + n);
        n += naive_quadratic(v, z[0] - u, roots + n);
    }

    /* Undo the depression and sort (insertion sort of at most 4). */
    for (int i = 0; i < n; i++)
        roots[i] -= A / 4;
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && roots[j - 1] > roots[j]; j--) {
            double tmp = roots[j];
            roots[j] = roots[j - 1];
            roots[j - 1] = tmp;
        }
    return n;
}
