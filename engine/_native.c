/* SeaSheet's compiled kernels, built ahead of time (issue 14): the same loops as the numba kernels of
 * engine/bem2d/green.py, influence.py and grid.py, engine/farfield/_matmul.py and engine/formulas/rao.py,
 * operation for operation, so that both give the same bits (tests/test_native.py compares them).
 *
 * Called through ctypes (engine/native.py) with C-contiguous float64 / complex128 (interleaved re, im)
 * buffers. Complex arithmetic is written out as numba does it: a product is CPython's (ac - bd) + i(ad + bc),
 * a real operand of a complex operation is first the complex (x, 0), a quotient is CPython's _Py_c_quot.
 * Built without fast-math and with -ffp-contract=off (setup.py): no operation is fused or reordered.
 * The threaded loops (OpenMP) write disjoint outputs, so a result never depends on the thread count.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

typedef struct { double re, im; } cplx;

/* four doubles in vector lanes (GCC's vector extension): each lane does the scalar operations, in the same order,
 * with no fused multiply-add (-ffp-contract=off), so a lane gives the bits of the one-value code */
#if defined(__GNUC__) || defined(__clang__)
#define HAVE_V4 1
typedef double v4 __attribute__((vector_size(32)));
#else  /* another compiler (MSVC): the one-value loops only, the same bits */
#define HAVE_V4 0
#endif

/* The hottest loops are also compiled for x86-64-v3 and picked at load time where the processor has it: the
 * same IEEE operations, with SSE4.1's rounding instructions for ceil and the VEX encoding (about 0.75 of the
 * assembly's time, benchmarks/profile.md "Round four"). Without the vectoriser: GCC 12 turns the complex
 * products it vectorises into fused multiply-adds (vfmaddsub) even under -ffp-contract=off, which changes the
 * last bits; scalar code keeps numba's (tests/test_native.py). */
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 11 && defined(__x86_64__) && defined(__linux__)
#define HOT __attribute__((target_clones("arch=x86-64-v3", "default"), optimize("no-tree-vectorize", "fp-contract=off")))
#else
#define HOT
#endif

static inline cplx C(double re, double im) { cplx z = {re, im}; return z; }
static inline cplx cmul(cplx z, cplx w) {
    double ac = z.re * w.re, bd = z.im * w.im, ad = z.re * w.im, bc = z.im * w.re;
    return C(ac - bd, ad + bc);
}
static inline cplx cadd(cplx a, cplx b) { return C(a.re + b.re, a.im + b.im); }
static inline cplx csub(cplx a, cplx b) { return C(a.re - b.re, a.im - b.im); }
static inline cplx rmul(double x, cplx z) { return cmul(C(x, 0.0), z); }     /* float * complex */
static inline cplx radd(double x, cplx z) { return cadd(C(x, 0.0), z); }     /* float + complex */
static inline cplx addr(cplx z, double x) { return cadd(z, C(x, 0.0)); }     /* complex + float */
static inline cplx cexp_nb(cplx z) {                                          /* numba's cmath.exp */
    if (isfinite(z.re) && isfinite(z.im)) {
        double c = cos(z.im), s = sin(z.im), r = exp(z.re);
        return C(r * c, r * s);
    }
    if (isfinite(z.re)) return C(NAN, NAN);
    if (isnan(z.re)) return z.im != 0.0 ? C(z.re, z.re) : z;
    if (z.re > 0.0) {
        if (!isfinite(z.im)) return C(z.re, NAN);
        double re = cos(z.im), im = sin(z.im);
        if (re != 0) re *= z.re;
        if (im != 0) im *= z.re;
        return C(re, im);
    }
    if (!isfinite(z.im)) return C(0.0, 0.0);
    return C(0.0 * cos(z.im), 0.0 * sin(z.im));
}

/* ---- e^u E1(u): engine/bem2d/green.py (_table_point, _rest_point, _point) -------------------------- */
#define LOG2Q 3
#define QQ 8
#define DEG 10
#define LMIN (-3)
#define LMAX 5
#define M_SMALL 0.125
#define M_ASYM 64.0
#define NSMALL 12
#define NASYM 10
#define EULER_GAMMA 0.5772156649015329

static inline int64_t f64_bits(double x) { int64_t b; memcpy(&b, &x, 8); return b; }
static inline double bits_f64(int64_t b) { double x; memcpy(&x, &b, 8); return x; }

/* the table cell of u = (x, y) and the offset h from its centre; returns 0 outside 1/8 <= m < 64 or for NaN */
static inline int table_index(double x, double y, int64_t *row, cplx *h) {
    double yl = -fabs(y), ax = fabs(x), ay = -yl;
    double m = ax > ay ? ax : ay;
    if (!(m >= M_SMALL && m < M_ASYM)) return 0;
    int64_t e = ((f64_bits(m) >> 52) & 0x7FF) - 1023;
    double s2 = bits_f64((e + 1024) << 52);
    double inv = bits_f64((1023 + LOG2Q - e) << 52);
    double d = bits_f64((1023 - LOG2Q + e) << 52);
    int64_t ix, iy;
    if (x < 0.0) ix = (int64_t)ceil((x + s2) * inv) - 1;
    else ix = (int64_t)((x + s2) * inv);
    iy = (int64_t)ceil((yl + s2) * inv) - 1;
    if (ix > 4 * QQ - 1) ix = 4 * QQ - 1;
    if (iy < 0) iy = 0;
    double hr = x + s2 - ((double)ix + 0.5) * d;
    double hi = yl + s2 - ((double)iy + 0.5) * d;
    *h = C(hr, hi);
    *row = ((e - LMIN) * 2 * QQ + iy) * 4 * QQ + ix;
    return 1;
}

/* the lower-side value at a cell's point, taken to the side of y (the conjugate above the cut, real on it) */
static inline cplx table_side(cplx r, double y) {
    double ri = r.im;
    if (y == 0.0) ri = 0.0;
    else if (y > 0.0) ri = -ri;
    return C(r.re, ri);
}

/* the Taylor sum of one cell's coefficients t at offset h, by Horner's rule */
static inline cplx horner(const cplx *t, cplx h) {
    cplx r = t[DEG];
    for (int n = DEG - 1; n >= 0; n--) r = cadd(cmul(r, h), t[n]);
    return r;
}

/* taylor: (n_cells, DEG+1) complex; returns 0 (and leaves *out) outside 1/8 <= m < 64 or for NaN */
static inline int table_point(double x, double y, const cplx *taylor, cplx *out) {
    int64_t row;
    cplx h;
    if (!table_index(x, y, &row, &h)) return 0;
    *out = table_side(horner(taylor + row * (DEG + 1), h), y);
    return 1;
}

static cplx rest_point(double x, double y, const double *small, const double *asym) {
    if (x != x || y != y) return C(NAN, NAN);
    int conj = y > 0.0;
    if (conj) y = -y;
    double ax = fabs(x), ay = fabs(y);
    double m = ax > ay ? ax : ay;
    double rr, ri;
    if (m < M_SMALL) {
        if (m == 0.0) return C(INFINITY, 0.0);
        double gr = small[NSMALL], gi = 0.0;
        for (int n = NSMALL - 1; n >= 0; n--) {
            double ngr = gr * x - gi * y + small[n];
            double ngi = gr * y + gi * x;
            gr = ngr; gi = ngi;
        }
        double ex = exp(x), er = ex * cos(y), ei = ex * sin(y);
        double lr = -EULER_GAMMA - log(hypot(x, y));
        double li = -atan2(y, x);
        rr = er * lr - ei * li + gr;
        ri = er * li + ei * lr + gi;
    } else if (m == INFINITY) {
        return C(0.0, 0.0);
    } else if (m >= M_ASYM) {
        double sc = 1.0 / m, xs = x * sc, ys = y * sc;
        double q = sc / (xs * xs + ys * ys);
        double wr = xs * q, wi = -ys * q;
        rr = asym[NASYM - 1]; ri = 0.0;
        for (int n = NASYM - 2; n >= 0; n--) {
            double nr = rr * wr - ri * wi + asym[n];
            double ni = rr * wi + ri * wr;
            rr = nr; ri = ni;
        }
        double nr = rr * wr - ri * wi, ni = rr * wi + ri * wr;
        rr = nr; ri = ni;
    } else {
        return C(NAN, NAN);
    }
    if (y == 0.0) ri = 0.0;
    if (conj) ri = -ri;
    return C(rr, ri);
}

static inline cplx point(double x, double y, const cplx *taylor, const double *small, const double *asym) {
    cplx v;
    if (table_point(x, y, taylor, &v)) return v;
    return rest_point(x, y, small, asym);
}

/* f(u_i) for n points: the table points' Horner sums four at a time (four independent chains the processor
 * overlaps; every point gets the operations of table_point), the others by rest_point. row, h: n work slots. */
static inline __attribute__((always_inline)) void points(const cplx *u, cplx *out, int64_t n, const cplx *taylor,
                                                          const double *small, const double *asym, int64_t *row,
                                                          cplx *h, int64_t *at) {
    int64_t m = 0;
    for (int64_t i = 0; i < n; i++) {
        if (table_index(u[i].re, u[i].im, &row[m], &h[m])) at[m++] = i;
        else out[i] = rest_point(u[i].re, u[i].im, small, asym);
    }
    int64_t q = 0;
#if HAVE_V4
    for (; q + 4 <= m; q += 4) {  /* four points in vector lanes: r = cadd(cmul(r, h), t[k]) in each */
        const cplx *t0 = taylor + row[q] * (DEG + 1), *t1 = taylor + row[q + 1] * (DEG + 1);
        const cplx *t2 = taylor + row[q + 2] * (DEG + 1), *t3 = taylor + row[q + 3] * (DEG + 1);
        v4 hr = {h[q].re, h[q + 1].re, h[q + 2].re, h[q + 3].re}, hi = {h[q].im, h[q + 1].im, h[q + 2].im, h[q + 3].im};
        v4 rr = {t0[DEG].re, t1[DEG].re, t2[DEG].re, t3[DEG].re}, ri = {t0[DEG].im, t1[DEG].im, t2[DEG].im, t3[DEG].im};
        for (int k = DEG - 1; k >= 0; k--) {
            v4 pr = rr * hr - ri * hi, pi = rr * hi + ri * hr;
            v4 tr = {t0[k].re, t1[k].re, t2[k].re, t3[k].re}, ti = {t0[k].im, t1[k].im, t2[k].im, t3[k].im};
            rr = pr + tr;
            ri = pi + ti;
        }
        for (int l = 0; l < 4; l++) out[at[q + l]] = table_side(C(rr[l], ri[l]), u[at[q + l]].im);
    }
#endif
    for (; q < m; q++) out[at[q]] = table_side(horner(taylor + row[q] * (DEG + 1), h[q]), u[at[q]].im);
}

static int n_threads(int64_t requested) {
#ifdef _OPENMP
    return requested > 1 ? (int)requested : 1;
#else
    (void)requested;
    return 1;
#endif
}

/* green._kernel_serial / _kernel_parallel: out[i] = f(u[i]) */
void seasheet_exp_e1(const cplx *u, cplx *out, int64_t n, const cplx *taylor, const double *small,
                     const double *asym, int64_t threads) {
    int nt = n_threads(threads);
    int64_t i;
#pragma omp parallel for schedule(static) num_threads(nt) if (nt > 1)
    for (i = 0; i < n; i++) out[i] = point(u[i].re, u[i].im, taylor, small, asym);
}

/* ---- the fused influence assembly: engine/bem2d/influence.py (_fcfs, _e_of, _assemble_item) -------- */
/* F_C and F_S (38)-(39) from W = e^u E1(u) at u = -K Z and E = e^{-KZ} */
static inline void fcfs(cplx W, double sg, cplx E, cplx *fc, cplx *fs) {
    *fc = C(W.re + M_PI * E.im, -M_PI * E.re);
    *fs = rmul(sg, C(W.im - M_PI * E.re, -M_PI * E.im));
}

typedef struct {  /* one thread's work buffers of the assembly */
    cplx *a, *b, *bc, *u, *W, *h;
    int64_t *row, *at;
} work_buffers;

static inline cplx e_of(cplx a, cplx b, double sg) {
    cplx v = cmul(a, b);
    return sg >= 0.0 ? v : C(v.re, -v.im);
}

typedef struct {
    const double *K; const cplx *Zs; const double *sgs; const cplx *Zm; const double *sgm; const cplx *Pf;
    const double *yn; const double *zn; const double *c; const double *s; const double *L0s; const double *L0m;
    const double *SRs; const double *DRs; const double *SRa; const double *DRa;
    const int64_t *rep; const int64_t *ptr; const int64_t *targets;
    cplx *Ss; cplx *Ds; cplx *Sa; cplx *Da;
    const cplx *taylor; const double *small; const double *asym;
    int64_t nk, nu, ns, P, N, nreg;
} assembly;

HOT static void assemble_item(const assembly *A, int64_t kk, const work_buffers *w) {
    int64_t nu = A->nu, P = A->P, N = A->N, N1 = N + 1;
    int64_t k = kk / nu, g = kk - k * nu;
    int64_t i = A->rep[g], t0 = A->ptr[g], t1 = A->ptr[g + 1];
    double Kk = A->K[k];
    double inv = 2.0 / Kk;
    const cplx *Pf = A->Pf + i * P;
    const double *yn = A->yn + i * N1, *zn = A->zn + i * N1;
    cplx *a = w->a, *b = w->b, *bc = w->bc, *u = w->u, *W = w->W;
    for (int64_t p = 0; p < P; p++) a[p] = cexp_nb(C(-Kk * Pf[p].im, -Kk * Pf[p].re));
    for (int64_t j = 0; j < N1; j++) {
        b[j] = cexp_nb(C(-Kk * zn[j], Kk * yn[j]));
        bc[j] = C(b[j].re, -b[j].im);
    }
    const double *cc = A->c + i * N, *ss = A->s + i * N;
    int64_t blk = (i * P) * N;  /* (ns, P, N) arrays at section i */
    int64_t nblk = (i * P) * N1;  /* (ns, P, N+1) arrays at section i */
    for (int64_t p = 0; p < P; p++) {
        cplx ap = a[p];
        const cplx *Zs = A->Zs + nblk + p * N1, *Zm = A->Zm + nblk + p * N1;
        const double *sgs = A->sgs + nblk + p * N1, *sgm = A->sgm + nblk + p * N1;
        /* the row's kernel values at once: the starboard nodes, then the mirrored ones */
        for (int64_t j = 0; j < N1; j++) {
            u[j] = rmul(-Kk, Zs[j]);
            u[N1 + j] = rmul(-Kk, Zm[j]);
        }
        points(u, W, 2 * N1, A->taylor, A->small, A->asym, w->row, w->h, w->at);
        cplx fcs0, fss0, fcm0, fsm0, fcs1, fss1, fcm1, fsm1;
        fcfs(W[0], sgs[0], e_of(ap, b[0], sgs[0]), &fcs0, &fss0);
        fcfs(W[N1], sgm[0], e_of(ap, bc[0], sgm[0]), &fcm0, &fsm0);
        for (int64_t j = 0; j < N; j++) {
            fcfs(W[j + 1], sgs[j + 1], e_of(ap, b[j + 1], sgs[j + 1]), &fcs1, &fss1);
            fcfs(W[N1 + j + 1], sgm[j + 1], e_of(ap, bc[j + 1], sgm[j + 1]), &fcm1, &fsm1);
            double cj = cc[j], sj = ss[j];
            int64_t q = blk + p * N + j;
            cplx sws = rmul(inv, addr(csub(rmul(sj, csub(fcs1, fcs0)), rmul(cj, csub(fss1, fss0))), A->L0s[q]));
            cplx swm = rmul(inv, addr(cadd(rmul(sj, csub(fcm1, fcm0)), rmul(cj, csub(fsm1, fsm0))), A->L0m[q]));
            cplx dws = rmul(2.0, csub(fss1, fss0));
            cplx dwm = rmul(-2.0, csub(fsm1, fsm0));
            cplx vss = cadd(radd(A->SRs[q], sws), swm);
            cplx vsa = csub(radd(A->SRa[q], sws), swm);
            cplx vds = cadd(radd(A->DRs[q], dws), dwm);
            cplx vda = csub(radd(A->DRa[q], dws), dwm);
            if (p == j && p < A->nreg) {
                vds = addr(vds, M_PI);
                vda = addr(vda, M_PI);
            }
            for (int64_t t = t0; t < t1; t++) {
                int64_t o = ((k * A->ns + A->targets[t]) * P + p) * N + j;
                A->Ss[o] = vss;
                A->Sa[o] = vsa;
                A->Ds[o] = vds;
                A->Da[o] = vda;
            }
            fcs0 = fcs1; fss0 = fss1; fcm0 = fcm1; fsm0 = fsm1;
        }
    }
}

int seasheet_assemble(const double *K, const cplx *Zs, const double *sgs, const cplx *Zm, const double *sgm,
                      const cplx *Pf, const double *yn, const double *zn, const double *c, const double *s,
                      const double *L0s, const double *L0m, const double *SRs, const double *DRs,
                      const double *SRa, const double *DRa, const int64_t *rep, const int64_t *ptr,
                      const int64_t *targets, cplx *Ss, cplx *Ds, cplx *Sa, cplx *Da, const cplx *taylor,
                      const double *small, const double *asym, int64_t nk, int64_t nu, int64_t ns, int64_t P,
                      int64_t N, int64_t nreg, int64_t threads) {
    assembly A = {K, Zs, sgs, Zm, sgm, Pf, yn, zn, c, s, L0s, L0m, SRs, DRs, SRa, DRa, rep, ptr, targets,
                  Ss, Ds, Sa, Da, taylor, small, asym, nk, nu, ns, P, N, nreg};
    int nt = n_threads(threads);
    int failed = 0;
#pragma omp parallel num_threads(nt) if (nt > 1)
    {
        int64_t n2 = 2 * (N + 1);
        cplx *buf = (cplx *)malloc(sizeof(cplx) * (size_t)(P + 5 * n2));
        int64_t *ibuf = (int64_t *)malloc(sizeof(int64_t) * (size_t)(2 * n2));
        if (buf == NULL || ibuf == NULL) {
#pragma omp atomic write
            failed = 1;
        }
        work_buffers w = {buf, buf + P, buf + P + N + 1, buf + P + n2, buf + P + 2 * n2, buf + P + 3 * n2, ibuf,
                          ibuf + n2};
        int64_t kk;
#pragma omp for schedule(dynamic, 1)
        for (kk = 0; kk < nk * nu; kk++) {
            if (buf != NULL && ibuf != NULL) assemble_item(&A, kk, &w);
        }
        free(buf);
        free(ibuf);
    }
    return failed;
}

/* ---- engine/farfield/_matmul.py: out[i] = a[i] @ b[i] ----------------------------------------------- */
void seasheet_stacked_matmul(const cplx *a, const cplx *b, cplx *out, int64_t n, int64_t R, int64_t B, int64_t K) {
    for (int64_t i = 0; i < n; i++) {
        cplx *o = out + i * R * K;
        for (int64_t r = 0; r < R; r++)
            for (int64_t q = 0; q < K; q++) o[r * K + q] = C(0.0, 0.0);
        for (int64_t j = 0; j < B; j++)
            for (int64_t r = 0; r < R; r++) {
                cplx arj = a[(i * R + r) * B + j];
                const cplx *bj = b + (i * B + j) * K;
                for (int64_t q = 0; q < K; q++) o[r * K + q] = cadd(o[r * K + q], cmul(arj, bj[q]));
            }
    }
}

/* ---- engine/farfield/kochin3d.py KochinEvaluator.evaluate: the panel-end form ----------------------
 * out[i, f, q] = ((G2 r - G1) r + G0) r, r = 1/(ik) = (0, -1/k), G_c[f] = sum_j Dt[i, cF + f, j] e^{ik b_j}
 * for k = k[i, q]; e^{ik b_j} from (cos, sin) of k b_0, then a running product by e^{ik d} when the b_j are
 * equally spaced (uniform = 1, d their spacing), else (cos, sin) of k b_j each. Dt (n, 3F, nb), k (n, nk),
 * out (n, F, nk); one thread (the far field's batches are its parallelism). */
#if HAVE_V4
/* four nodes at a time in vector lanes (v4), each lane the operations of the one-node loop below */

static inline __attribute__((always_inline)) void kochin_ends_4(const cplx *Di, const double *kq, const double *b, cplx *out, int64_t F, int64_t nb,
                          int64_t nk, int64_t uniform, double d, v4 *Er, v4 *Ei, v4 *Gr, v4 *Gi) {
    v4 kv = {kq[0], kq[1], kq[2], kq[3]};
    if (uniform) {
        v4 sr, si;
        for (int l = 0; l < 4; l++) {
            Er[0][l] = cos(kq[l] * b[0]);
            Ei[0][l] = sin(kq[l] * b[0]);
            sr[l] = cos(kq[l] * d);
            si[l] = sin(kq[l] * d);
        }
        for (int64_t j = 1; j < nb; j++) {  /* cmul(E[j-1], st) */
            Er[j] = Er[j - 1] * sr - Ei[j - 1] * si;
            Ei[j] = Er[j - 1] * si + Ei[j - 1] * sr;
        }
    } else {
        for (int64_t j = 0; j < nb; j++)
            for (int l = 0; l < 4; l++) {
                Er[j][l] = cos(kq[l] * b[j]);
                Ei[j][l] = sin(kq[l] * b[j]);
            }
    }
    for (int64_t r = 0; r < 3 * F; r++) {  /* cadd(acc, cmul(row[j], E[j])) */
        const cplx *row = Di + r * nb;
        v4 ar = {0.0, 0.0, 0.0, 0.0}, ai = {0.0, 0.0, 0.0, 0.0};
        for (int64_t j = 0; j < nb; j++) {
            double dr = row[j].re, di = row[j].im;
            ar = ar + (dr * Er[j] - di * Ei[j]);
            ai = ai + (dr * Ei[j] + di * Er[j]);
        }
        Gr[r] = ar;
        Gi[r] = ai;
    }
    v4 ri = -1.0 / kv;  /* rr = (0, -1/k) */
    for (int64_t f = 0; f < F; f++) {
        /* o = csub(cmul(G2, rr), G1); o = cmul(cadd(cmul(o, rr), G0), rr), cmul(z, rr) = (z.re*0 - z.im*ri, z.re*ri + z.im*0) */
        v4 g2r = Gr[2 * F + f], g2i = Gi[2 * F + f];
        v4 orr = (g2r * 0.0 - g2i * ri) - Gr[F + f], oi = (g2r * ri + g2i * 0.0) - Gi[F + f];
        v4 tr = (orr * 0.0 - oi * ri) + Gr[f], ti = (orr * ri + oi * 0.0) + Gi[f];
        v4 fr = tr * 0.0 - ti * ri, fi = tr * ri + ti * 0.0;
        for (int l = 0; l < 4; l++) out[f * nk + l] = C(fr[l], fi[l]);
    }
}

#endif

HOT int seasheet_kochin_ends(const cplx *Dt, const double *k, const double *b, cplx *out, int64_t n, int64_t F,
                         int64_t nb, int64_t nk, int64_t uniform, double d) {
    cplx *E = (cplx *)malloc((size_t)(nb + 3 * F) * sizeof(cplx));
    if (!E) return 1;
#if HAVE_V4
    v4 *V = (v4 *)aligned_alloc(32, (size_t)(2 * nb + 6 * F) * sizeof(v4));
    if (!V) {
        free(E);
        return 1;
    }
#endif
    cplx *G = E + nb;
    for (int64_t i = 0; i < n; i++) {
        const cplx *Di = Dt + i * 3 * F * nb;
        int64_t q = 0;
#if HAVE_V4
        for (; q + 4 <= nk; q += 4)
            kochin_ends_4(Di, k + i * nk + q, b, out + i * F * nk + q, F, nb, nk, uniform, d, V, V + nb, V + 2 * nb,
                          V + 2 * nb + 3 * F);
#endif
        for (; q < nk; q++) {
            double kk = k[i * nk + q];
            if (uniform) {
                E[0] = C(cos(kk * b[0]), sin(kk * b[0]));
                cplx st = C(cos(kk * d), sin(kk * d));
                for (int64_t j = 1; j < nb; j++) E[j] = cmul(E[j - 1], st);
            } else {
                for (int64_t j = 0; j < nb; j++) E[j] = C(cos(kk * b[j]), sin(kk * b[j]));
            }
            for (int64_t r = 0; r < 3 * F; r++) {
                cplx acc = C(0.0, 0.0);
                const cplx *row = Di + r * nb;
                for (int64_t j = 0; j < nb; j++) acc = cadd(acc, cmul(row[j], E[j]));
                G[r] = acc;
            }
            cplx rr = C(0.0, -1.0 / kk);
            for (int64_t f = 0; f < F; f++) {
                cplx o = csub(cmul(G[2 * F + f], rr), G[F + f]);
                o = cmul(cadd(cmul(o, rr), G[f]), rr);
                out[(i * F + f) * nk + q] = o;
            }
        }
    }
    free(E);
#if HAVE_V4
    free(V);
#endif
    return 0;
}

/* ---- engine/bem2d/grid.py: out[a] = Σ_q w[a, q] T[idx[a, q]] ---------------------------------------- */
void seasheet_weighted_sum(const cplx *T, const int64_t *idx, const double *w, cplx *out, int64_t m,
                           int64_t block) {
    for (int64_t a = 0; a < m; a++) {
        const cplx *t0 = T + idx[4 * a] * block, *t1 = T + idx[4 * a + 1] * block;
        const cplx *t2 = T + idx[4 * a + 2] * block, *t3 = T + idx[4 * a + 3] * block;
        double w0 = w[4 * a], w1 = w[4 * a + 1], w2 = w[4 * a + 2], w3 = w[4 * a + 3];
        cplx *o = out + a * block;
        for (int64_t e = 0; e < block; e++) {
            double re = w0 * t0[e].re + w1 * t1[e].re + w2 * t2[e].re + w3 * t3[e].re;
            double im = w0 * t0[e].im + w1 * t1[e].im + w2 * t2[e].im + w3 * t3[e].im;
            o[e] = C(re, im);
        }
    }
}

/* ---- engine/formulas/rao.py _solve2: the 2-DOF heave-pitch solve ------------------------------------ */
static inline int cdiv(cplx a, cplx b, cplx *out) {  /* CPython's _Py_c_quot as numba has it; 1: b == 0 */
    double abr = fabs(b.re), abi = fabs(b.im);
    if (abr >= abi) {
        if (abr == 0.0) return 1;
        double ratio = b.im / b.re, denom = b.re + b.im * ratio;
        *out = C((a.re + a.im * ratio) / denom, (a.im - a.re * ratio) / denom);
    } else if (abi >= abr) {
        double ratio = b.re / b.im, denom = b.re * ratio + b.im;
        *out = C((a.re * ratio + a.im) / denom, (a.im * ratio - a.re) / denom);
    } else {
        *out = C(NAN, NAN);
    }
    return 0;
}

/* returns -1 when every determinant is non-zero, else the first index where it is zero (numba raises there) */
int64_t seasheet_solve2(const double *w, double mass, double inertia, const double *A33, const double *A55,
                        const double *B33, const double *B55, const double *A35, const double *B35, double C33,
                        double C35, double C53, double C55, const cplx *E3, const cplx *E5, cplx *x3, cplx *x5,
                        int64_t n) {
    for (int64_t i = 0; i < n; i++) {
        double w2 = w[i] * w[i];
        cplx z33 = C(C33 - w2 * (mass + A33[i]), w[i] * B33[i]);
        cplx z55 = C(C55 - w2 * (inertia + A55[i]), w[i] * B55[i]);
        cplx r35 = C(-w2 * A35[i], w[i] * B35[i]);
        cplx z35 = radd(C35, r35);
        cplx z53 = radd(C53, r35);
        cplx det = csub(cmul(z33, z55), cmul(z35, z53));
        if (cdiv(csub(cmul(E3[i], z55), cmul(z35, E5[i])), det, &x3[i])) return i;
        if (cdiv(csub(cmul(z33, E5[i]), cmul(z53, E3[i])), det, &x5[i])) return i;
    }
    return -1;
}

int seasheet_has_openmp(void) {
#ifdef _OPENMP
    return 1;
#else
    return 0;
#endif
}

/* an importable module (setuptools builds this file as an extension); the functions are called by ctypes */
static struct PyModuleDef native_module = {PyModuleDef_HEAD_INIT, "_native",
                                           "SeaSheet's compiled kernels (called through engine/native.py).", -1,
                                           NULL, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__native(void) { return PyModule_Create(&native_module); }
