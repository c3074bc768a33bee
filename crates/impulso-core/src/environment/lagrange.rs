//! Lagrange interpolation on uniformly spaced nodes: the tables the Python layer computes at
//! compile time (precession-nutation, Earth orientation parameters) and the core evaluates at
//! any instant of the run, with no allocation.

/// Nodes in each interpolating polynomial (degree 7). On 0.5-day nodes the IAU 2006/2000A CIP
/// coordinates are reproduced to 1e-5 mas (docs/models.md, "Time and Earth orientation").
pub const POINTS: usize = 8;

/// `1 / ∏_{b≠a} (a − b)` for the nodes 0..POINTS: the barycentric denominators on unit spacing.
const fn inverse_denominators() -> [f64; POINTS] {
    let mut out = [0.0; POINTS];
    let mut a = 0;
    while a < POINTS {
        let mut d = 1.0;
        let mut b = 0;
        while b < POINTS {
            if a != b {
                d *= a as f64 - b as f64;
            }
            b += 1;
        }
        out[a] = 1.0 / d;
        a += 1;
    }
    out
}

const INV_DENOMINATORS: [f64; POINTS] = inverse_denominators();

/// Where `t` falls in a table of `len` nodes starting at `t_first`, `step` apart: the first
/// node of its stencil and the interpolation weights of the value and of its time derivative.
/// The stencil is centred on `t` and kept inside the table (so near the ends it leans inward).
#[derive(Debug, Clone, Copy)]
pub struct Stencil {
    pub first: usize,
    pub value: [f64; POINTS],
    /// Weights of d/dt, 1/s.
    pub rate: [f64; POINTS],
}

impl Stencil {
    pub fn at(t: f64, t_first: f64, step: f64, len: usize) -> Stencil {
        debug_assert!(len >= POINTS);
        let x = (t - t_first) / step;
        let centre = x.floor() - (POINTS / 2 - 1) as f64;
        let first = centre.clamp(0.0, (len - POINTS) as f64) as usize;
        let u = x - first as f64; // position within the stencil, in steps
                                  // ℓ_a(u) = ∏_{b≠a} (u − b) / (a − b) from prefix and suffix products (with their
                                  // derivatives, by the product rule): no division by u − a, so exact at the nodes.
        let mut before = [(1.0, 0.0); POINTS]; // ∏_{b<a} (u − b) and its derivative
        for a in 1..POINTS {
            let (p, dp) = before[a - 1];
            let f = u - (a - 1) as f64;
            before[a] = (p * f, dp * f + p);
        }
        let mut value = [0.0; POINTS];
        let mut rate = [0.0; POINTS];
        let (mut q, mut dq) = (1.0, 0.0); // ∏_{b>a} (u − b) and its derivative
        for a in (0..POINTS).rev() {
            let (p, dp) = before[a];
            value[a] = p * q * INV_DENOMINATORS[a];
            rate[a] = (dp * q + p * dq) * INV_DENOMINATORS[a] / step;
            let f = u - a as f64;
            dq = dq * f + q;
            q *= f;
        }
        Stencil { first, value, rate }
    }

    /// The interpolated value of column `column` of `rows`.
    pub fn value_of<const C: usize>(&self, rows: &[[f64; C]], column: usize) -> f64 {
        let mut sum = 0.0;
        for (w, row) in self
            .value
            .iter()
            .zip(&rows[self.first..self.first + POINTS])
        {
            sum += w * row[column];
        }
        sum
    }

    /// The interpolated time derivative of column `column` of `rows`, per second.
    pub fn rate_of<const C: usize>(&self, rows: &[[f64; C]], column: usize) -> f64 {
        let mut sum = 0.0;
        for (w, row) in self.rate.iter().zip(&rows[self.first..self.first + POINTS]) {
            sum += w * row[column];
        }
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_polynomial_of_degree_seven_and_its_derivative() {
        let f = |t: f64| {
            1.0 + t
                * (0.5
                    + t * (-0.25 + t * (1e-2 + t * (1e-3 + t * (-1e-4 + t * (1e-5 + t * 1e-6))))))
        };
        let df = |t: f64| {
            0.5 + t * (-0.5 + t * (3e-2 + t * (4e-3 + t * (-5e-4 + t * (6e-5 + t * 7e-6)))))
        };
        let (t_first, step) = (-2.0, 0.5);
        let rows: Vec<[f64; 1]> = (0..20).map(|k| [f(t_first + k as f64 * step)]).collect();
        for &t in &[-2.0, -1.3, 0.0, 0.25, 3.3, 7.49, 7.5] {
            let s = Stencil::at(t, t_first, step, rows.len());
            assert!(
                (s.value_of(&rows, 0) - f(t)).abs() < 1e-12 * f(t).abs().max(1.0),
                "{t}"
            );
            assert!(
                (s.rate_of(&rows, 0) - df(t)).abs() < 1e-10 * df(t).abs().max(1.0),
                "{t}"
            );
        }
    }

    #[test]
    fn the_stencil_stays_inside_the_table() {
        for &t in &[-100.0, 0.0, 3.9, 1e9] {
            let s = Stencil::at(t, 0.0, 1.0, 10);
            assert!(s.first + POINTS <= 10);
        }
        assert_eq!(Stencil::at(4.5, 0.0, 1.0, 10).first, 1);
    }
}
