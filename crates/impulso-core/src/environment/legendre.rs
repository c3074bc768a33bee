//! A fully normalised spherical-harmonic series `S(r) = Σₙ Σₘ (C̄ₙₘ V̄ₙₘ + S̄ₙₘ W̄ₙₘ)` and its
//! gradient, in Cartesian coordinates: the gravity field (`gravity_field`) and the geomagnetic
//! field (`magnetic`) are both one of these, scaled.
//!
//! `Vₙₘ + i Wₙₘ = (R/r)ⁿ⁺¹ Pₙₘ(z/r) e^{imλ}` are built by Cunningham's recursions in x, y, z
//! (Montenbruck & Gill, *Satellite Orbits*, 2000, §3.2.4–3.2.5, eqs. 3.29–3.33), which have no
//! singularity at the poles. They are carried here in fully normalised form, `V̄ₙₘ = Nₙₘ Vₙₘ`,
//! `Nₙₘ = √((2 − δₘ₀)(2n + 1)(n − m)!/(n + m)!)`, so that nothing grows like (2m − 1)!! and the
//! sums stay in range to degree 120 and well beyond (the unnormalised Vₘₘ carry (2m − 1)!!,
//! past 1e300 at m = 148). Every ratio of normalisations the recursions and the gradient need is precomputed per
//! series, so an evaluation is multiplications and additions only.
//!
//! The gradient is M&G eq. 3.33: `∇S = (1/R) Σ (ẍ, ÿ, z̈)ₙₘ`, with the normalised V̄, W̄ of
//! degree n + 1 and orders m − 1, m, m + 1, each scaled by the ratio `Nₙₘ/Nₙ₊₁,ₘ±₁` (folded
//! into `Term`). The columns of one order are computed in turn (the forward column method,
//! as in Holmes & Featherstone 2002), four at a time on the stack: no allocation per call.
//!
//! Coefficient arrays are triangular, degree-major: `(n, m)` is at `tri(n, m) = n(n+1)/2 + m`.

use nalgebra::Vector3;

/// The highest degree a series may have (the degree of the shipped gravity field): it sizes
/// the stack scratch of an evaluation.
pub const MAX_DEGREE: usize = 120;

/// Columns kept at once in an evaluation: m − 1, m, m + 1 for the sums of order m, and m + 2.
const SLOTS: usize = 4;

/// The slots of columns m − 1, m, m + 1 (to read) and m + 2 (to fill).
#[inline(always)]
fn slots<T>(a: &mut [T; SLOTS], m: usize) -> (&T, &T, &T, &mut T) {
    let [s0, s1, s2, s3] = a;
    match m % SLOTS {
        0 => (s3, s0, s1, s2),
        1 => (s0, s1, s2, s3),
        2 => (s1, s2, s3, s0),
        _ => (s2, s3, s0, s1),
    }
}

/// Index of `(n, m)` in a triangular, degree-major coefficient array.
#[inline]
pub const fn tri(n: usize, m: usize) -> usize {
    n * (n + 1) / 2 + m
}

/// One term `(n, m)` of the gradient: C̄ₙₘ and S̄ₙₘ times the factors of the order-(m+1)
/// functions (`p`, ½ folded in for m > 0), the order-(m−1) ones (`m`, ½ folded in; unused for
/// m = 0) and the order-m ones in z (`z`).
#[derive(Debug, Clone, Copy)]
struct Term {
    cp: f64,
    sp: f64,
    cm: f64,
    sm: f64,
    cz: f64,
    sz: f64,
}

/// A truncated series with its precomputed recursion factors.
#[derive(Debug, Clone)]
pub struct Series {
    degree: usize,
    order: usize,
    /// Terms column by column: order m holds n = m..=degree.
    terms: Vec<Term>,
    /// (C̄ₙₘ, S̄ₙₘ) in the order of `terms`.
    cs: Vec<[f64; 2]>,
    /// Start of column m in `terms`, m = 0..=order+1.
    col_term: Vec<usize>,
    /// (a, b) of the vertical recursion `V̄ₙₘ = a (z R/r²) V̄ₙ₋₁,ₘ − b (R/r)² V̄ₙ₋₂,ₘ` for
    /// n = m+1..=degree+1 of each column m = 0..=order+1.
    rec: Vec<[f64; 2]>,
    /// Start of column m in `rec`, m = 0..=order+2.
    col_rec: Vec<usize>,
    /// `V̄ₘₘ = f (x V̄ₘ₋₁,ₘ₋₁ − y W̄ₘ₋₁,ₘ₋₁) R/r²`: f for m = 0..=order+1 (f₀ unused).
    sectoral: Vec<f64>,
}

impl Series {
    /// The series of degree `degree` and order `order` (`order ≤ degree ≤ MAX_DEGREE`, checked
    /// by the callers, which name the field) from triangular `c`, `s` of at least
    /// `tri(degree, degree) + 1` entries.
    pub fn new(degree: usize, order: usize, c: &[f64], s: &[f64]) -> Series {
        debug_assert!(order <= degree && degree <= MAX_DEGREE);
        let (mut terms, mut cs) = (Vec::new(), Vec::new());
        let mut col_term = Vec::with_capacity(order + 2);
        for m in 0..=order {
            col_term.push(terms.len());
            for n in m..=degree {
                let (nf, mf) = (n as f64, m as f64);
                let k = (2.0 * nf + 1.0) / (2.0 * nf + 3.0);
                let fz = (k * (nf + mf + 1.0) * (nf - mf + 1.0)).sqrt();
                let (fp, fm) = if m == 0 {
                    ((k * (nf + 1.0) * (nf + 2.0) * 0.5).sqrt(), 0.0)
                } else {
                    let fp = 0.5 * (k * (nf + mf + 1.0) * (nf + mf + 2.0)).sqrt();
                    let fm = 0.5
                        * (k * (nf - mf + 1.0) * (nf - mf + 2.0) * if m == 1 { 2.0 } else { 1.0 })
                            .sqrt();
                    (fp, fm)
                };
                let (c, s) = (c[tri(n, m)], s[tri(n, m)]);
                terms.push(Term {
                    cp: c * fp,
                    sp: s * fp,
                    cm: c * fm,
                    sm: s * fm,
                    cz: c * fz,
                    sz: s * fz,
                });
                cs.push([c, s]);
            }
        }
        col_term.push(terms.len());
        let mut rec = Vec::new();
        let mut col_rec = Vec::with_capacity(order + 3);
        for m in 0..=order + 1 {
            col_rec.push(rec.len());
            for n in m + 1..=degree + 1 {
                let (nf, mf) = (n as f64, m as f64);
                let a = ((2.0 * nf - 1.0) * (2.0 * nf + 1.0) / ((nf - mf) * (nf + mf))).sqrt();
                let b = if n >= m + 2 {
                    ((2.0 * nf + 1.0) * (nf + mf - 1.0) * (nf - mf - 1.0)
                        / ((2.0 * nf - 3.0) * (nf - mf) * (nf + mf)))
                        .sqrt()
                } else {
                    0.0
                };
                rec.push([a, b]);
            }
        }
        col_rec.push(rec.len());
        let sectoral = (0..=order + 1)
            .map(|m| match m {
                0 => 0.0,
                1 => 3f64.sqrt(),
                _ => ((2.0 * m as f64 + 1.0) / (2.0 * m as f64)).sqrt(),
            })
            .collect();
        Series {
            degree,
            order,
            terms,
            cs,
            col_term,
            rec,
            col_rec,
            sectoral,
        }
    }

    pub fn degree(&self) -> usize {
        self.degree
    }

    pub fn order(&self) -> usize {
        self.order
    }

    /// (C̄ₙₘ, S̄ₙₘ); zero beyond the truncation.
    pub fn coefficient(&self, n: usize, m: usize) -> (f64, f64) {
        if m > n || n > self.degree || m > self.order {
            return (0.0, 0.0);
        }
        let [c, s] = self.cs[self.col_term[m] + n - m];
        (c, s)
    }

    /// `∇S(r)`, 1/m, R the series' reference radius, with the leading terms of order 0 left
    /// out up to degree `skip` − 1 (3 leaves out the central term and C̄₂₀).
    #[inline]
    pub fn gradient(&self, radius: f64, r: &Vector3<f64>, skip: usize) -> Vector3<f64> {
        // The scratch's length must exceed degree + 1; the smallest that fits is used, so that
        // a low degree does not clear (or touch) the stack of the highest.
        if self.degree < 30 {
            self.gradient_with::<32>(radius, r, skip)
        } else if self.degree < 70 {
            self.gradient_with::<72>(radius, r, skip)
        } else {
            self.gradient_with::<{ MAX_DEGREE + 2 }>(radius, r, skip)
        }
    }

    /// `S(r)`, dimensionless.
    pub fn value(&self, radius: f64, r: &Vector3<f64>) -> f64 {
        // The central term is added last: summed into it, the ~N²/2 small terms would each round
        // at ε of it (a random walk to ~50 ε at degree 120).
        let (mut central, mut sum) = (0.0, 0.0);
        self.sweep::<{ MAX_DEGREE + 2 }>(radius, r, |m, _, v0, _, _, w0, _| {
            let cs = &self.cs[self.col_term[m]..self.col_term[m + 1]];
            let first = if m == 0 { 1 } else { 0 };
            if m == 0 {
                central = cs[0][0] * v0[0];
            }
            for ([c, s], (v, w)) in cs[first..]
                .iter()
                .zip(v0[m + first..].iter().zip(&w0[m + first..]))
            {
                sum += c * v + s * w;
            }
        });
        sum + central
    }

    fn gradient_with<const L: usize>(
        &self,
        radius: f64,
        r: &Vector3<f64>,
        skip: usize,
    ) -> Vector3<f64> {
        let (mut v, mut w) = ([[0.0; L]; SLOTS], [[0.0; L]; SLOTS]);
        let [x, y, z, rr] = self.start(radius, r, &mut v, &mut w);
        // Order 0; row n uses the functions of degree n + 1. The central term is added last
        // (see `value`).
        let terms = &self.terms[self.col_term[0]..self.col_term[1]];
        let (v0, vp, wp) = (&v[0], &v[1], &w[1]);
        let central = if skip == 0 {
            Vector3::new(
                -terms[0].cp * vp[1],
                -terms[0].cp * wp[1],
                -terms[0].cz * v0[1],
            )
        } else {
            Vector3::zeros()
        };
        let (mut ax, mut ay, mut az) = (0.0, 0.0, 0.0);
        let first = skip.max(1).min(terms.len());
        for (t, ((v0, vp), wp)) in terms[first..].iter().zip(
            v0[first + 1..]
                .iter()
                .zip(&vp[first + 1..])
                .zip(&wp[first + 1..]),
        ) {
            ax -= t.cp * vp;
            ay -= t.cp * wp;
            az -= t.cz * v0;
        }
        // Orders m ≥ 1, each with the vertical recursion of column m + 2 in the same loop: its
        // chain of dependent multiplications then runs beside the sums, which do not read it.
        for m in 1..=self.order {
            let (vm, v0, vp, vn) = slots(&mut v, m);
            let (wm, w0, wp, wn) = slots(&mut w, m);
            let terms = &self.terms[self.col_term[m]..self.col_term[m + 1]];
            let mut done = 0;
            if m < self.order {
                let q = m + 2;
                let f = self.sectoral[q];
                let (a, b) = (vp[q - 1], wp[q - 1]);
                let (mut v1, mut w1) = (f * (x * a - y * b), f * (x * b + y * a));
                vn[q] = v1;
                wn[q] = w1;
                let (mut v2, mut w2) = (0.0, 0.0);
                let rec = &self.rec[self.col_rec[q]..self.col_rec[q + 1]];
                // Rows q+1..=degree+1 of column q beside the rows m..=degree−2 of order m.
                let k = rec.len();
                let (tvn, twn) = (&mut vn[q + 1..q + 1 + k], &mut wn[q + 1..q + 1 + k]);
                let rows = m + 1..m + 1 + k;
                let (t, v0, w0, vp, wp, vm, wm) = (
                    &terms[..k],
                    &v0[rows.clone()],
                    &w0[rows.clone()],
                    &vp[rows.clone()],
                    &wp[rows.clone()],
                    &vm[rows.clone()],
                    &wm[rows],
                );
                for i in 0..k {
                    let [ra, rb] = rec[i];
                    let (za, rrb) = (ra * z, rb * rr);
                    let vv = za * v1 - rrb * v2;
                    let ww = za * w1 - rrb * w2;
                    tvn[i] = vv;
                    twn[i] = ww;
                    (v2, w2, v1, w1) = (v1, w1, vv, ww);
                    let t = &t[i];
                    ax += t.cm * vm[i] + t.sm * wm[i] - t.cp * vp[i] - t.sp * wp[i];
                    ay += t.sp * vp[i] + t.sm * vm[i] - t.cp * wp[i] - t.cm * wm[i];
                    az -= t.cz * v0[i] + t.sz * w0[i];
                }
                done = k;
            }
            let rows = terms[done..]
                .iter()
                .zip(v0[m + 1 + done..].iter().zip(&w0[m + 1 + done..]))
                .zip(vp[m + 1 + done..].iter().zip(&wp[m + 1 + done..]))
                .zip(vm[m + 1 + done..].iter().zip(&wm[m + 1 + done..]));
            for (((t, (v0, w0)), (vp, wp)), (vm, wm)) in rows {
                ax += t.cm * vm + t.sm * wm - t.cp * vp - t.sp * wp;
                ay += t.sp * vp + t.sm * vm - t.cp * wp - t.cm * wm;
                az -= t.cz * v0 + t.sz * w0;
            }
        }
        (Vector3::new(ax, ay, az) + central) * (1.0 / radius)
    }

    /// Computes the columns of V̄, W̄ (rows up to degree + 1) order by order and hands
    /// `visit(m, V̄ₘ₋₁, V̄ₘ, V̄ₘ₊₁, W̄ₘ₋₁, W̄ₘ, W̄ₘ₊₁)` each, the columns indexed by degree (for
    /// m = 0 the first of each three is no column: not to be read).
    #[inline(always)]
    #[allow(clippy::type_complexity)]
    fn sweep<const L: usize>(
        &self,
        radius: f64,
        r: &Vector3<f64>,
        mut visit: impl FnMut(usize, &[f64; L], &[f64; L], &[f64; L], &[f64; L], &[f64; L], &[f64; L]),
    ) {
        let (mut v, mut w) = ([[0.0; L]; SLOTS], [[0.0; L]; SLOTS]);
        let [x, y, z, rr] = self.start(radius, r, &mut v, &mut w);
        for m in 0..=self.order {
            // Column m + 2 takes the slot of m − 2, no longer needed (column 2 is there already).
            if m >= 1 && m < self.order {
                self.next_column(m + 2, x, y, z, rr, &mut v, &mut w);
            }
            let (a, b, c) = ((m + SLOTS - 1) % SLOTS, m % SLOTS, (m + 1) % SLOTS);
            visit(m, &v[a], &v[b], &v[c], &w[a], &w[b], &w[c]);
        }
    }

    /// Fills columns 0, 1 and (order ≥ 1) 2 of the scratch for an evaluation at r; returns
    /// the scaled coordinates x R/r², y R/r², z R/r² and (R/r)².
    #[inline(always)]
    fn start<const L: usize>(
        &self,
        radius: f64,
        r: &Vector3<f64>,
        v: &mut [[f64; L]; SLOTS],
        w: &mut [[f64; L]; SLOTS],
    ) -> [f64; 4] {
        let inv_r2 = 1.0 / r.norm_squared();
        let rho = radius * inv_r2;
        let (x, y, z) = (r.x * rho, r.y * rho, r.z * rho);
        let rr = radius * rho;
        // V̄₀₀ = R/r, W̄₀₀ = 0, then the vertical recursion of column 0.
        self.column(0, radius * inv_r2.sqrt(), 0.0, z, rr, &mut v[0], &mut w[0]);
        self.next_column(1, x, y, z, rr, v, w);
        if self.order >= 1 {
            self.next_column(2, x, y, z, rr, v, w);
        }
        [x, y, z, rr]
    }

    /// Column m (≥ 1) from the sectoral term of column m − 1, into slot m % SLOTS.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn next_column<const L: usize>(
        &self,
        m: usize,
        x: f64,
        y: f64,
        z: f64,
        rr: f64,
        v: &mut [[f64; L]; SLOTS],
        w: &mut [[f64; L]; SLOTS],
    ) {
        let prev = (m - 1) % SLOTS;
        let (vp, wp) = (v[prev][m - 1], w[prev][m - 1]);
        let f = self.sectoral[m];
        let slot = m % SLOTS;
        self.column(
            m,
            f * (x * vp - y * wp),
            f * (x * wp + y * vp),
            z,
            rr,
            &mut v[slot],
            &mut w[slot],
        );
    }

    /// Fills rows m..=degree+1 of column m from its sectoral V̄ₘₘ, W̄ₘₘ.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn column<const L: usize>(
        &self,
        m: usize,
        vmm: f64,
        wmm: f64,
        z: f64,
        rr: f64,
        v: &mut [f64; L],
        w: &mut [f64; L],
    ) {
        v[m] = vmm;
        w[m] = wmm;
        let (mut v1, mut w1, mut v2, mut w2) = (vmm, wmm, 0.0, 0.0);
        let rec = &self.rec[self.col_rec[m]..self.col_rec[m + 1]];
        for (ab, (vn, wn)) in rec
            .iter()
            .zip(v[m + 1..].iter_mut().zip(w[m + 1..].iter_mut()))
        {
            let (az, brr) = (ab[0] * z, ab[1] * rr);
            let vv = az * v1 - brr * v2;
            let ww = az * w1 - brr * w2;
            *vn = vv;
            *wn = ww;
            (v2, w2, v1, w1) = (v1, w1, vv, ww);
        }
    }
}
