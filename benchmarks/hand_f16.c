/* hand_f16.c -- the F-16 of NASA TM-2003-212145 written by hand, straight from the equations:
   section V (aero build-up, engine: tgear, pdot/rtau, thrust blend) and section II (equations
   (1), (4)-(12), flat Earth, the 89.99/90.01 deg theta rule), with the classic RK4 step.
   It is the physical-limit baseline for the generated C in benchmarks/run.py.

   Tables, mass and geometry come from f16_tables.h, which benchmarks/run.py writes from the
   same acdef/data/aircraft/f16.yaml data the generated code uses.  All F-16 grids are uniform, so
   look-ups compute the interval directly (Stevens & Lewis style) and extrapolate linearly. */
#include <math.h>
#include <stddef.h>

#include "f16_tables.h"

#define HALF_PI 1.5707963267948966

typedef struct {
    double x0, h;
    int n;
} grid;

static const grid G_ALPHA = {-10.0, 5.0, 12}, G_DE = {-24.0, 12.0, 5}, G_ABETA = {0.0, 5.0, 7},
                  G_BETA = {-30.0, 10.0, 7}, G_H = {0.0, 10000.0, 6}, G_MACH = {0.0, 0.2, 6};

/* interval i (clipped to the table) and fraction t (unclipped: linear extrapolation) */
static inline int look(const grid *g, double x, double *t)
{
    double s = (x - g->x0) / g->h, c = s;
    int i;
    if (!(c > 0.0))
        c = 0.0; /* also NaN */
    else if (c > g->n - 2)
        c = g->n - 2;
    i = (int)c;
    *t = s - i;
    return i;
}

static inline double lin1(const double *v, int i, double t)
{
    return v[i] + t * (v[i + 1] - v[i]);
}

static inline double lin2(const double *v, int ncol, int i, double ti, int j, double tj)
{
    const double *r0 = v + i * ncol + j, *r1 = r0 + ncol;
    const double a = r0[0] + tj * (r0[1] - r0[0]), b = r1[0] + tj * (r1[1] - r1[0]);
    return a + ti * (b - a);
}

static double rtau(double dp)
{
    return dp <= 25.0 ? 1.0 : (dp >= 50.0 ? 0.1 : 1.9 - 0.036 * dp);
}

void hand_f16_deriv(const double *x, const double *u, double *xd)
{
    const double vt = x[0], alpha = x[1], beta = x[2], phi = x[3], psi = x[5];
    const double p = x[6], q = x[7], r = x[8], h = x[11], pow3 = x[12];
    const double thtl = u[0], de = u[1], da = u[2], dr = u[3];
    const double mass = F16_WEIGHT / F16_G, g = F16_G;
    double th = x[4], ta, tde, tab, tbs, th_, tm, p1, p2, tinv, thrust;
    int ia, ide, iab, ib, ih, im;
    /* atmosphere, eq. (12) */
    const double tfac = 1.0 - 0.703e-5 * h;
    const double rho = 0.002377 * pow(tfac, 4.14);
    const double mach = vt / (h >= 35000.0 ? sqrt(1.4 * 1716.3 * 390.0) : sqrt(1.4 * 1716.3 * 519.0 * tfac));
    const double qbar = 0.5 * rho * vt * vt;
    /* engine: throttle gearing, power lag, thrust blend (section V) */
    p1 = thtl <= 0.77 ? 64.94 * thtl : 217.38 * thtl - 117.38;
    if (p1 >= 50.0) {
        p2 = pow3 >= 50.0 ? p1 : 60.0;
        tinv = pow3 >= 50.0 ? 5.0 : rtau(p2 - pow3);
    } else {
        p2 = pow3 >= 50.0 ? 40.0 : p1;
        tinv = pow3 >= 50.0 ? 5.0 : rtau(p2 - pow3);
    }
    ih = look(&G_H, h, &th_);
    im = look(&G_MACH, mach, &tm);
    {
        const double tidl = lin2(T_IDLE, 6, ih, th_, im, tm), tmil = lin2(T_MIL, 6, ih, th_, im, tm);
        if (pow3 < 50.0)
            thrust = tidl + (tmil - tidl) * pow3 / 50.0;
        else
            thrust = tmil + (lin2(T_MAX, 6, ih, th_, im, tm) - tmil) * (pow3 - 50.0) / 50.0;
    }
    /* aerodynamics (section V build-up) */
    {
        const double adeg = alpha * F16_RTD, bdeg = beta * F16_RTD, sgn = beta < 0.0 ? -1.0 : 1.0;
        const double b2v = F16_B / (2.0 * vt), cq2v = F16_CBAR / (2.0 * vt);
        double cx, cy, cz, cl, cm, cn;
        ia = look(&G_ALPHA, adeg, &ta);
        ide = look(&G_DE, de, &tde);
        iab = look(&G_ABETA, fabs(bdeg), &tab);
        ib = look(&G_BETA, bdeg, &tbs);
        cx = lin2(CX0, 5, ia, ta, ide, tde) + cq2v * q * lin1(CXq, ia, ta);
        cy = -0.02 * bdeg + 0.021 * (da / 20.0) + 0.086 * (dr / 30.0)
             + b2v * (lin1(CYp, ia, ta) * p + lin1(CYr, ia, ta) * r);
        cz = lin1(CZ0, ia, ta) * (1.0 - (beta * beta)) - 0.19 * (de / 25.0) + cq2v * q * lin1(CZq, ia, ta);
        cl = lin2(Cl0, 7, ia, ta, iab, tab) * sgn + lin2(dlda, 7, ia, ta, ib, tbs) * (da / 20.0)
             + lin2(dldr, 7, ia, ta, ib, tbs) * (dr / 30.0) + b2v * (lin1(Clp, ia, ta) * p + lin1(Clr, ia, ta) * r);
        cm = lin2(Cm0, 5, ia, ta, ide, tde) + cq2v * q * lin1(Cmq, ia, ta) + (F16_XCG_REF - F16_XCG) * cz;
        cn = lin2(Cn0, 7, ia, ta, iab, tab) * sgn + lin2(dnda, 7, ia, ta, ib, tbs) * (da / 20.0)
             + lin2(dndr, 7, ia, ta, ib, tbs) * (dr / 30.0) + b2v * (lin1(Cnp, ia, ta) * p + lin1(Cnr, ia, ta) * r)
             - (F16_CBAR / F16_B) * (F16_XCG_REF - F16_XCG) * cy;
        /* rigid body, eqs. (1), (4)-(9) */
        {
            const double gam = F16_IX * F16_IZ - F16_IXZ * F16_IXZ;
            const double c1 = ((F16_IY - F16_IZ) * F16_IZ - F16_IXZ * F16_IXZ) / gam;
            const double c2 = (F16_IX - F16_IY + F16_IZ) * F16_IXZ / gam, c3 = F16_IZ / gam, c4 = F16_IXZ / gam;
            const double c5 = (F16_IZ - F16_IX) / F16_IY, c6 = F16_IXZ / F16_IY, c7 = 1.0 / F16_IY;
            /* c8 with + Ixz^2 (Stevens & Lewis; the report's eq. (7) prints a minus sign) */
            const double c8 = ((F16_IX - F16_IY) * F16_IX + F16_IXZ * F16_IXZ) / gam, c9 = F16_IX / gam;
            const double ca = cos(alpha), sa = sin(alpha), cb = cos(beta);
            const double uu = vt * ca * cb, vv = vt * sin(beta), ww = vt * sa * cb;
            double sth, cth, sph, cph, sps, cps, ud, vd, wd, qs, qsb;
            if (fabs(fabs(th) - HALF_PI) < F16_THETA_GAP) /* 89.99 / 90.01 deg rule */
                th = (th < 0.0 ? -1.0 : 1.0) * (fabs(th) < HALF_PI ? HALF_PI - F16_THETA_GAP : HALF_PI + F16_THETA_GAP);
            sth = sin(th), cth = cos(th), sph = sin(phi), cph = cos(phi), sps = sin(psi), cps = cos(psi);
            qs = qbar * F16_S;
            qsb = qs * F16_B;
            ud = r * vv - q * ww - g * sth + (qs * cx + thrust) / mass;
            vd = p * ww - r * uu + g * cth * sph + qs * cy / mass;
            wd = q * uu - p * vv + g * cth * cph + qs * cz / mass;
            xd[0] = (uu * ud + vv * vd + ww * wd) / vt;
            xd[1] = (uu * wd - ww * ud) / (uu * uu + ww * ww);
            xd[2] = (vt * vd - vv * xd[0]) / (vt * vt * sqrt(1.0 - (vv / vt) * (vv / vt)));
            xd[3] = p + tan(th) * (q * sph + r * cph);
            xd[4] = q * cph - r * sph;
            xd[5] = (q * sph + r * cph) / cth;
            xd[6] = (c1 * r + c2 * p + c4 * F16_HENG) * q + qsb * (c3 * cl + c4 * cn);
            xd[7] = (c5 * p - c7 * F16_HENG) * r - c6 * (p * p - r * r) + qs * F16_CBAR * c7 * cm;
            xd[8] = (c8 * p - c2 * r + c9 * F16_HENG) * q + qsb * (c4 * cl + c9 * cn);
            xd[9] = uu * cps * cth + vv * (cps * sth * sph - sps * cph) + ww * (cps * sth * cph + sps * sph);
            xd[10] = uu * sps * cth + vv * (sps * sth * sph + cps * cph) + ww * (sps * sth * cph - cps * sph);
            xd[11] = uu * sth - vv * cth * sph - ww * cth * cph;
            xd[12] = tinv * (p2 - pow3);
        }
    }
}

static void sat(const double *in, double *out)
{
    static const double lo[4] = {0.0, -25.0, -21.5, -30.0}, hi[4] = {1.0, 25.0, 21.5, 30.0};
    int j;
    for (j = 0; j < 4; j++)
        out[j] = in[j] < lo[j] ? lo[j] : (in[j] > hi[j] ? hi[j] : in[j]);
}

/* classic RK4 over the times t[K]; controls U[K][4] saturated, linear in between */
void hand_f16_rk4(size_t K, const double *t, const double *U, const double *x0, double *X)
{
    double k1[13], k2[13], k3[13], k4[13], xs[13], u0[4], um[4], u1[4], mid[4];
    size_t k;
    int i;
    for (i = 0; i < 13; i++)
        X[i] = x0[i];
    for (k = 0; k + 1 < K; k++) {
        const double *x = X + 13 * k, dt = t[k + 1] - t[k];
        double *xn = X + 13 * (k + 1);
        sat(U + 4 * k, u0);
        sat(U + 4 * (k + 1), u1);
        for (i = 0; i < 4; i++)
            mid[i] = 0.5 * (u0[i] + u1[i]);
        sat(mid, um);
        hand_f16_deriv(x, u0, k1);
        for (i = 0; i < 13; i++)
            xs[i] = x[i] + 0.5 * dt * k1[i];
        hand_f16_deriv(xs, um, k2);
        for (i = 0; i < 13; i++)
            xs[i] = x[i] + 0.5 * dt * k2[i];
        hand_f16_deriv(xs, um, k3);
        for (i = 0; i < 13; i++)
            xs[i] = x[i] + dt * k3[i];
        hand_f16_deriv(xs, u1, k4);
        for (i = 0; i < 13; i++)
            xn[i] = x[i] + dt / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    }
}
