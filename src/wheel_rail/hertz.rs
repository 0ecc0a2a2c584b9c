//! Normal contact between wheel and rail: the nonlinear Hertz spring that the vehicle model uses
//! for the wheel load (MODEL.md §7, after Zhai) and the Hertz contact ellipse from the principal
//! relative curvatures, whose semi-axes feed Kalker's creep coefficients.

use std::f64::consts::PI;

/// Zhai's Hertz spring P = (δ/G)^{3/2}: δ the normal approach [m], P the normal force [N].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzSpring {
    /// Contact constant G [m/N^(2/3)].
    pub constant: f64,
}

impl HertzSpring {
    /// Conical (new) tread of radius `r` [m]: G = 4.57·R^−0.149 × 10⁻⁸ (Zhai).
    pub fn conical_tread(r: f64) -> HertzSpring {
        HertzSpring {
            constant: 4.57e-8 * r.powf(-0.149),
        }
    }

    /// Worn-type (LM, JM3) tread of radius `r` [m]: G = 3.86·R^−0.115 × 10⁻⁸ (Zhai).
    pub fn worn_tread(r: f64) -> HertzSpring {
        HertzSpring {
            constant: 3.86e-8 * r.powf(-0.115),
        }
    }

    /// Normal force at approach δ [N]; zero when the wheel has left the rail (δ ≤ 0).
    #[inline]
    pub fn force(&self, approach: f64) -> f64 {
        if approach <= 0.0 {
            return 0.0;
        }
        let x = approach / self.constant;
        x * x.sqrt()
    }

    /// [`force`](Self::force) and its cube root N^{1/3} (which scales the contact patch), the
    /// latter as √(δ/G): no cube root to take.
    #[inline]
    pub fn force_and_cube_root(&self, approach: f64) -> (f64, f64) {
        if approach <= 0.0 {
            return (0.0, 0.0);
        }
        let root = (approach / self.constant).sqrt();
        (root * root * root, root)
    }

    /// Normal force of the Hertz spring in series with a linear compliance c [m/N] (the rail's
    /// immediate response to the force within one implicit step), and its cube root: the
    /// P ≥ 0 with G P^{2/3} + c P = δ.
    ///
    /// In s = P^{1/3} = s_H t, s_H = √(δ/G) the Hertz-only root, the equation is
    /// t² + κ t³ = 1 with the one parameter κ = c s_H / G (≈ 0.4 on the default track), so
    /// t(κ) is tabulated once ([`SERIES_ROOT`], error < 10⁻⁴ for κ ≤ 2.5) and Newton's method
    /// polishes it. Its residual is convex in s > 0 and its error after a step is about the
    /// square of that step's relative size (the ratio f''/2f' is ≈ 1 in t), so it stops after
    /// a step below 10⁻⁷ of s, at an error below 10⁻¹³: two steps where the Hertz-only start
    /// took five or six, each on the critical path of a wheel's contact (a tenth of a focused
    /// vehicle's step).
    pub fn force_in_series(&self, approach: f64, compliance: f64) -> (f64, f64) {
        if approach <= 0.0 {
            return (0.0, 0.0);
        }
        if compliance <= 0.0 {
            return self.force_and_cube_root(approach);
        }
        let g = self.constant;
        let hertz_root = (approach / g).sqrt();
        let kappa = compliance * hertz_root / g;
        let mut s = hertz_root * series_root_estimate(kappa);
        for _ in 0..30 {
            let residual = g * s * s + compliance * s * s * s - approach;
            let step = residual / (2.0 * g * s + 3.0 * compliance * s * s);
            s -= step;
            if step.abs() <= 1e-7 * s {
                break;
            }
        }
        (s * s * s, s)
    }

    /// Static approach under a force, δ = G·P^(2/3) [m].
    pub fn approach(&self, force: f64) -> f64 {
        self.constant * force.max(0.0).powf(2.0 / 3.0)
    }
}

/// Complete elliptic integrals K(m) and E(m) of parameter m = k² (0 ≤ m < 1), by the
/// arithmetic–geometric mean.
pub fn elliptic_integrals(m: f64) -> (f64, f64) {
    let (mut a, mut b) = (1.0, (1.0 - m).sqrt());
    let mut c = m.sqrt();
    let mut sum = 0.5 * c * c; // Σ 2^(n−1)·c_n², n = 0
    let mut weight = 0.5;
    for _ in 0..40 {
        if c.abs() < 1e-17 {
            break;
        }
        let a_next = 0.5 * (a + b);
        c = 0.5 * (a - b);
        b = (a * b).sqrt();
        a = a_next;
        weight *= 2.0;
        sum += weight * c * c;
    }
    let k = PI / (2.0 * a);
    (k, k * (1.0 - sum))
}

/// Kalker's ratio function: for the elliptic modulus k of a contact ellipse, the ratio
/// min/max of the principal relative curvatures that produces it, (E − B)/B with
/// B = K − D and D = (K − E)/k² (Kalker 1990, App. E). 1 at k = 0 (circle), → 0 as k → 1.
fn curvature_ratio(k: f64) -> f64 {
    let m = k * k;
    let (big_k, big_e) = elliptic_integrals(m);
    let d = if m < 1e-4 {
        PI / 4.0 * (1.0 + 0.375 * m)
    } else {
        (big_k - big_e) / m
    };
    let b = big_k - d;
    (big_e - b) / b
}

/// The shape of the contact ellipse of two surfaces with principal relative curvatures A
/// (rolling direction) and B (lateral), h(x, y) = A·x² + B·y²: its size scales with P^(1/3),
/// its shape depends on A/B only, so a vehicle model computes the shape once per contact
/// position and only the cube root in its step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EllipseShape {
    /// √g, g = min/max of the semi-axes.
    sqrt_g: f64,
    /// Effective radius ρ = 2/(A + B) [m].
    rho: f64,
    big_k: f64,
    big_e: f64,
    /// Whether the rolling-direction semi-axis is the shorter one (A ≥ B).
    rolling_shorter: bool,
}

/// Semi-axes and approach of a Hertz contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactEllipse {
    /// Semi-axis in the rolling direction a [m].
    pub a: f64,
    /// Semi-axis in the lateral direction b [m].
    pub b: f64,
    /// Normal approach δ [m].
    pub approach: f64,
}

impl EllipseShape {
    /// The shape for curvatures A, B > 0 [1/m] (A = ½(1/R_wheel,x + 1/R_rail,x), etc.).
    pub fn new(a_curvature: f64, b_curvature: f64) -> EllipseShape {
        let (lo, hi) = if a_curvature <= b_curvature {
            (a_curvature, b_curvature)
        } else {
            (b_curvature, a_curvature)
        };
        let ratio = lo / hi;
        // curvature_ratio falls monotonically from 1 (k = 0) to 0 (k → 1): bisection.
        let (mut k_lo, mut k_hi) = (0.0, 1.0 - 1e-15);
        for _ in 0..60 {
            let k = 0.5 * (k_lo + k_hi);
            if curvature_ratio(k) > ratio {
                k_lo = k;
            } else {
                k_hi = k;
            }
        }
        let k = 0.5 * (k_lo + k_hi);
        let (big_k, big_e) = elliptic_integrals(k * k);
        EllipseShape {
            sqrt_g: (1.0 - k * k).max(1e-40).sqrt().sqrt(),
            rho: 2.0 / (a_curvature + b_curvature),
            big_k,
            big_e,
            rolling_shorter: b_curvature <= a_curvature,
        }
    }

    /// Semi-axes and approach under normal force P [N], with E* = G/(1 − ν) for two bodies of
    /// the same steel (= E/(2(1 − ν²))) [Pa].
    pub fn ellipse(&self, force: f64, e_star: f64) -> ContactEllipse {
        let c = (3.0 * force.max(0.0) * self.rho * self.big_e / (4.0 * PI * e_star * self.sqrt_g))
            .cbrt();
        let approach = 2.0 * (c * self.sqrt_g).powi(2) * self.big_k / (self.rho * self.big_e);
        let (short, long) = (c * self.sqrt_g, c / self.sqrt_g);
        let (a, b) = if self.rolling_shorter {
            (short, long)
        } else {
            (long, short)
        };
        ContactEllipse { a, b, approach }
    }
}

/// Intervals of the table of the series root t(κ) of t² + κ t³ = 1, over u = κ/(1 + κ) ∈ [0, 1].
const SERIES_INTERVALS: usize = 128;

/// t(κ) at u = k / [`SERIES_INTERVALS`] ([`HertzSpring::force_in_series`]), computed at compile
/// time.
const SERIES_ROOT: [f64; SERIES_INTERVALS + 1] = series_root_table();

const fn series_root_table() -> [f64; SERIES_INTERVALS + 1] {
    let mut table = [0.0; SERIES_INTERVALS + 1];
    let mut k = 0;
    // At u = 1 (κ → ∞) the root is 0, the table's initial value.
    while k < SERIES_INTERVALS {
        let u = k as f64 / SERIES_INTERVALS as f64;
        let kappa = u / (1.0 - u);
        // Newton from t = 1, above the root of a convex residual: a monotone descent.
        let mut t = 1.0;
        let mut i = 0;
        while i < 100 {
            let residual = t * t + kappa * t * t * t - 1.0;
            t -= residual / (2.0 * t + 3.0 * kappa * t * t);
            i += 1;
        }
        table[k] = t;
        k += 1;
    }
    table
}

/// t(κ) interpolated in [`SERIES_ROOT`].
#[inline]
fn series_root_estimate(kappa: f64) -> f64 {
    let at = kappa / (1.0 + kappa) * SERIES_INTERVALS as f64;
    let i = (at as usize).min(SERIES_INTERVALS - 1);
    let f = at - i as f64;
    SERIES_ROOT[i] + f * (SERIES_ROOT[i + 1] - SERIES_ROOT[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn force_in_series_solves_the_series_spring() {
        let h = HertzSpring::worn_tread(0.42);
        let (p, c) = (120e3, 2.5e-10);
        let delta = h.approach(p) + c * p;
        let (force, root) = h.force_in_series(delta, c);
        assert!((force / p - 1.0).abs() < 1e-12 && (root / p.cbrt() - 1.0).abs() < 1e-12);
        assert_eq!(h.force_in_series(delta, 0.0).0, h.force(delta));
        let (plain, plain_root) = h.force_and_cube_root(delta);
        assert!((plain_root / plain.cbrt() - 1.0).abs() < 1e-14);
        assert_eq!(h.force_in_series(-1e-6, c), (0.0, 0.0));
    }

    /// Over compliances from a thousandth of the Hertz spring's to a thousand times it, the
    /// tabulated start and its Newton polish solve G P^{2/3} + c P = δ to 10⁻¹³.
    #[test]
    fn the_series_spring_is_solved_over_all_compliance_ratios() {
        let h = HertzSpring::worn_tread(0.42);
        for p in [1e3, 5e4, 1.2e5, 4e5] {
            // The Hertz spring's own compliance at P: δ_H / P.
            let own = h.approach(p) / p;
            for ratio in [1e-3, 0.1, 0.5, 1.0, 3.0, 30.0, 1e3] {
                let c = ratio * own;
                let delta = h.approach(p) + c * p;
                let (force, root) = h.force_in_series(delta, c);
                assert!(
                    (force / p - 1.0).abs() < 1e-13 && (root / p.cbrt() - 1.0).abs() < 1e-13,
                    "P = {p}, c = {ratio} δ_H/P: {force}"
                );
            }
        }
    }

    #[test]
    fn the_series_root_table_solves_its_equation() {
        for (k, &t) in SERIES_ROOT.iter().enumerate().take(SERIES_INTERVALS) {
            let u = k as f64 / SERIES_INTERVALS as f64;
            let kappa = u / (1.0 - u);
            assert!((t * t + kappa * t * t * t - 1.0).abs() < 1e-15, "k = {k}");
        }
        assert_eq!(SERIES_ROOT[SERIES_INTERVALS], 0.0);
        // Where the wheels run (κ ≈ 0.4 on the default track: c ≈ 3×10⁻¹⁰ m/N within the
        // step), and well beyond, the interpolation is within 10⁻⁴.
        for kappa in [0.01, 0.3, 0.4, 1.0, 2.5] {
            let t = series_root_estimate(kappa);
            assert!(
                (t * t + kappa * t * t * t - 1.0).abs() < 1e-4,
                "κ = {kappa}"
            );
        }
    }

    #[test]
    fn elliptic_integrals_match_tabulated_values() {
        let (k0, e0) = elliptic_integrals(0.0);
        assert!((k0 - PI / 2.0).abs() < 1e-15 && (e0 - PI / 2.0).abs() < 1e-15);
        // Abramowitz & Stegun, Table 17.1: m = 0.5.
        let (k, e) = elliptic_integrals(0.5);
        assert!((k - 1.854_074_677_301_372).abs() < 1e-13, "{k}");
        assert!((e - 1.350_643_881_047_675).abs() < 1e-13, "{e}");
        let (k, e) = elliptic_integrals(0.9);
        assert!((k - 2.578_092_113_348_173).abs() < 1e-12, "{k}");
        assert!((e - 1.104_774_732_704_073).abs() < 1e-12, "{e}");
    }

    /// Zhai's spring: the static approach under a C80 wheel load (12.26 t on a worn-type tread
    /// of 0.42 m), and force(approach(P)) = P.
    #[test]
    fn hertz_spring_static_deflection() {
        let s = HertzSpring::worn_tread(0.42);
        let p = 100e3 * 9.80665 / 8.0;
        let d = s.approach(p);
        let expected = 3.86e-8 * 0.42f64.powf(-0.115) * p.powf(2.0 / 3.0);
        assert!((d - expected).abs() < 1e-18);
        assert!((d - 1.05e-4).abs() < 0.01e-4, "{d}");
        assert!((s.force(d) - p).abs() < 1e-6 * p);
        assert_eq!(s.force(-1e-6), 0.0);
        assert!(HertzSpring::conical_tread(0.42).constant > s.constant);
    }

    /// Equal curvatures: the circle of classical Hertz theory, a = (3PR/(4E*))^(1/3),
    /// δ = a²/R, for a sphere of radius R on a plane (A = B = 1/(2R)).
    #[test]
    fn equal_curvatures_give_the_hertz_circle() {
        let (r, p, e_star) = (0.45, 100e3, 8.0e10 / (1.0 - 0.28));
        let shape = EllipseShape::new(0.5 / r, 0.5 / r);
        let c = shape.ellipse(p, e_star);
        let a = (3.0 * p * r / (4.0 * e_star)).cbrt();
        assert!(
            (c.a - a).abs() < 1e-9 * a && (c.b - a).abs() < 1e-9 * a,
            "{c:?} vs {a}"
        );
        assert!((c.approach - a * a / r).abs() < 1e-9 * c.approach);
    }

    /// A wheel of radius 0.42 m on a rail head of radius 0.3 m (crossed cylinders): the ellipse
    /// is elongated along the lesser curvature, its size scales with P^(1/3), and swapping the
    /// curvatures swaps the axes.
    #[test]
    fn ellipse_shape_follows_the_curvatures() {
        let e_star = 8.0e10 / (1.0 - 0.28);
        let (a_c, b_c) = (0.5 / 0.42, 0.5 / 0.3);
        let s = EllipseShape::new(a_c, b_c);
        let e1 = s.ellipse(100e3, e_star);
        assert!(e1.a > e1.b, "the rolling curvature is the smaller: a > b");
        let e8 = s.ellipse(800e3, e_star);
        assert!((e8.a / e1.a - 2.0).abs() < 1e-12 && (e8.b / e1.b - 2.0).abs() < 1e-12);
        let swapped = EllipseShape::new(b_c, a_c).ellipse(100e3, e_star);
        assert!((swapped.a - e1.b).abs() < 1e-12 && (swapped.b - e1.a).abs() < 1e-12);
        // The force follows from the approach by the Hertz law P ∝ δ^(3/2).
        assert!((e8.approach / e1.approach - 4.0).abs() < 1e-9);
    }
}
