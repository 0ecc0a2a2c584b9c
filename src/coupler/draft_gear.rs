//! Longitudinal law of one coupler connection: the free slack of the coupler pair and two
//! hysteretic draft gears in series, with the car-body chassis stiffness past full stroke
//! (MODEL.md §3, the seed's Eq. 1–3).
//!
//! Convention: `x` is the connection's relative displacement, positive when stretched
//! (front vehicle ahead of its rest distance), `v = ẋ`; the force is positive in tension.

/// One draft gear: its loading curve (stroke → force, preload included) and its unloading curve.
#[derive(Debug, Clone, PartialEq)]
pub struct GearCurve {
    /// Full stroke [m].
    pub full_stroke: f64,
    stroke: Vec<f64>,
    loading: Vec<f64>,
    unloading_fraction: f64,
}

/// Linear interpolation in a table with increasing `xs`, clamped at both ends.
fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len();
    if x <= xs[0] {
        return ys[0];
    }
    if x >= xs[n - 1] {
        return ys[n - 1];
    }
    let k = xs.partition_point(|&p| p <= x).clamp(1, n - 1);
    let t = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
    ys[k - 1] + t * (ys[k] - ys[k - 1])
}

impl GearCurve {
    /// Checks and builds a gear from its tables: strokes strictly increasing from 0 to
    /// `full_stroke`, forces positive and strictly increasing, unloading fraction in (0, 1].
    // The negated comparisons are meant: a NaN must fail every check.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn new(
        full_stroke: f64,
        stroke: &[f64],
        loading: &[f64],
        unloading_fraction: f64,
    ) -> Result<GearCurve, String> {
        if stroke.len() < 2 || stroke.len() != loading.len() {
            return Err(format!(
                "loading.stroke and loading.force need the same number (≥ 2) of points, got {} and {}",
                stroke.len(),
                loading.len()
            ));
        }
        if stroke[0] != 0.0 {
            return Err(format!("loading.stroke must start at 0, got {}", stroke[0]));
        }
        for k in 1..stroke.len() {
            if !(stroke[k] > stroke[k - 1]) {
                return Err(format!(
                    "loading.stroke must increase strictly, but point {} ({}) follows {}",
                    k + 1,
                    stroke[k],
                    stroke[k - 1]
                ));
            }
            if !(loading[k] > loading[k - 1]) {
                return Err(format!(
                    "loading.force must increase strictly, but point {} ({}) follows {}",
                    k + 1,
                    loading[k],
                    loading[k - 1]
                ));
            }
        }
        if !(loading[0] > 0.0) || loading.iter().any(|f| !f.is_finite()) {
            return Err(format!(
                "loading.force must be positive and finite (a preload > 0 at zero stroke), got {}",
                loading[0]
            ));
        }
        if (stroke[stroke.len() - 1] - full_stroke).abs() > 1e-12 {
            return Err(format!(
                "the last loading.stroke point ({}) must equal the full stroke 'stroke' ({full_stroke})",
                stroke[stroke.len() - 1]
            ));
        }
        if !(unloading_fraction > 0.0 && unloading_fraction <= 1.0) {
            return Err(format!(
                "unloading.loading_fraction must be in (0, 1], got {unloading_fraction}"
            ));
        }
        Ok(GearCurve {
            full_stroke,
            stroke: stroke.to_vec(),
            loading: loading.to_vec(),
            unloading_fraction,
        })
    }

    /// Force on the loading curve at a stroke [N].
    pub fn loading_force(&self, s: f64) -> f64 {
        interpolate(&self.stroke, &self.loading, s)
    }

    /// Force on the unloading curve at a stroke [N].
    pub fn unloading_force(&self, s: f64) -> f64 {
        self.unloading_fraction * self.loading_force(s)
    }

    /// Force at full stroke on the loading curve [N].
    pub fn full_stroke_force(&self) -> f64 {
        self.loading[self.loading.len() - 1]
    }

    /// Stroke at which the gear carries `force` on the chosen curve: 0 below the preload,
    /// the full stroke above the curve's last point.
    fn stroke_at(&self, force: f64, unloading: bool) -> f64 {
        let scale = if unloading {
            self.unloading_fraction
        } else {
            1.0
        };
        let forces: Vec<f64> = self.loading.iter().map(|f| f * scale).collect();
        interpolate(&forces, &self.stroke, force)
    }

    fn curve_forces(&self, unloading: bool) -> impl Iterator<Item = f64> + '_ {
        let scale = if unloading {
            self.unloading_fraction
        } else {
            1.0
        };
        self.loading.iter().map(move |f| f * scale)
    }

    /// Energy stored on closing (area under the loading curve) [J].
    pub fn loading_energy(&self) -> f64 {
        trapezoid_area(&self.stroke, &self.loading)
    }
}

fn trapezoid_area(xs: &[f64], ys: &[f64]) -> f64 {
    xs.windows(2)
        .zip(ys.windows(2))
        .map(|(x, y)| 0.5 * (y[0] + y[1]) * (x[1] - x[0]))
        .sum()
}

/// The composite force law of a connection (gears in series), tabulated on the union of the
/// breakpoints of its loading and unloading curves, so that linear interpolation in it is exact.
/// Lookup is O(1): a uniform grid of cells says where to start in the segment list.
#[derive(Debug, Clone, PartialEq)]
pub struct ConnectionCurve {
    /// One segment per interval between breakpoints, ordered by deflection.
    segments: Vec<Segment>,
    /// First segment that overlaps each grid cell of width 1/`inverse_cell`.
    cell_segment: Vec<u16>,
    inverse_cell: f64,
    /// Deflection at which the weaker gear is home, f_e [m].
    pub full_stroke: f64,
    /// Loading force at full stroke, F_buf [N].
    pub full_stroke_force: f64,
    /// Loading force at zero deflection, the connection's preload [N].
    pub preload: f64,
}

/// F_m and F_d on one interval, as value at its start and slope.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    /// Gear deflection d = |x| − f_c where the segment starts [m].
    start: f64,
    /// Mean force F_m = (loading + unloading)/2 at `start` [N] and its slope [N/m].
    mean: f64,
    mean_slope: f64,
    /// Damping force F_d = (loading − unloading)/2 at `start` [N] and its slope [N/m].
    damping: f64,
    damping_slope: f64,
}

/// Number of lookup cells over the full stroke.
const LOOKUP_CELLS: usize = 64;

/// Points (deflection, force) of gears in series on one kind of curve: at every force each gear
/// sits at its own stroke for that force, and the connection's deflection is their sum.
fn series_curve(gears: &[GearCurve], unloading: bool, end_deflection: f64) -> (Vec<f64>, Vec<f64>) {
    let mut forces: Vec<f64> = gears
        .iter()
        .flat_map(|g| g.curve_forces(unloading))
        .collect();
    forces.sort_by(|a, b| a.partial_cmp(b).unwrap());
    forces.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * b.abs().max(1.0));
    let deflection_at =
        |f: f64| -> f64 { gears.iter().map(|g| g.stroke_at(f, unloading)).sum::<f64>() };
    let mut ds = vec![0.0];
    let mut fs = vec![forces[0]];
    for w in forces.windows(2) {
        let (f0, f1) = (w[0], w[1]);
        let (d0, d1) = (deflection_at(f0), deflection_at(f1));
        if d1 >= end_deflection {
            // The curve reaches full stroke inside this force interval: end it there.
            let t = if d1 > d0 {
                (end_deflection - d0) / (d1 - d0)
            } else {
                1.0
            };
            ds.push(end_deflection);
            fs.push(f0 + t * (f1 - f0));
            return (ds, fs);
        }
        if d1 > ds[ds.len() - 1] {
            ds.push(d1);
            fs.push(f1);
        }
    }
    (ds, fs)
}

impl ConnectionCurve {
    /// Composes gears in series (MODEL.md §3). Full stroke is reached when the weaker gear (the
    /// one whose full-stroke force is the lowest) is home; F_buf is the force there.
    pub fn in_series(gears: &[GearCurve]) -> ConnectionCurve {
        let full_stroke_force = gears
            .iter()
            .map(GearCurve::full_stroke_force)
            .fold(f64::INFINITY, f64::min);
        let full_stroke: f64 = gears
            .iter()
            .map(|g| g.stroke_at(full_stroke_force, false).min(g.full_stroke))
            .sum();
        let (dl, fl) = series_curve(gears, false, full_stroke);
        let (du, fu) = series_curve(gears, true, full_stroke);
        let mut deflection: Vec<f64> = dl.iter().chain(du.iter()).copied().collect();
        deflection.sort_by(|a, b| a.partial_cmp(b).unwrap());
        deflection.dedup_by(|a, b| (*a - *b).abs() <= 1e-12);
        let force_at = |d: f64| {
            let (l, u) = (interpolate(&dl, &fl, d), interpolate(&du, &fu, d));
            (0.5 * (l + u), 0.5 * (l - u))
        };
        let segments: Vec<Segment> = deflection
            .windows(2)
            .map(|w| {
                let ((m0, d0), (m1, d1)) = (force_at(w[0]), force_at(w[1]));
                let width = w[1] - w[0];
                Segment {
                    start: w[0],
                    mean: m0,
                    mean_slope: (m1 - m0) / width,
                    damping: d0,
                    damping_slope: (d1 - d0) / width,
                }
            })
            .collect();
        let inverse_cell = LOOKUP_CELLS as f64 / full_stroke;
        let preload = segments[0].mean + segments[0].damping;
        let cell_segment = (0..LOOKUP_CELLS)
            .map(|c| {
                let d = c as f64 / inverse_cell;
                segments.iter().rposition(|s| s.start <= d).unwrap_or(0) as u16
            })
            .collect();
        ConnectionCurve {
            segments,
            cell_segment,
            inverse_cell,
            full_stroke,
            full_stroke_force,
            preload,
        }
    }

    /// (F_m, F_d) at a gear deflection 0 ≤ d ≤ f_e.
    #[inline]
    pub fn mean_and_damping(&self, d: f64) -> (f64, f64) {
        let cell = ((d * self.inverse_cell) as usize).min(LOOKUP_CELLS - 1);
        let mut k = self.cell_segment[cell] as usize;
        while k + 1 < self.segments.len() && self.segments[k + 1].start <= d {
            k += 1;
        }
        let s = &self.segments[k];
        let x = d - s.start;
        (s.mean + x * s.mean_slope, s.damping + x * s.damping_slope)
    }

    /// (F_m, F_d) with the preload taken up rigidly: a preloaded gear does not move until its
    /// preload is exceeded, so from the slack edge the force rises with the chassis stiffness
    /// K_s until it meets the tabled curves, at δ = F_loading(0)/K_s (0.5 mm for the MT-2 at
    /// 10⁸ N/m); over [0, δ] both curves scale linearly from zero to their values at δ. Read
    /// literally, Eq. 2 would jump from 0 to the preload at the slack edge, where no contact
    /// force below the unloading preload could exist and lightly loaded couplers chatter.
    #[inline(always)]
    fn preloaded_mean_and_damping(&self, d: f64, k: &ConnectionLaw) -> (f64, f64) {
        let rigid = d * k.chassis_stiffness;
        if rigid >= self.preload {
            return self.mean_and_damping(d);
        }
        let delta = self.preload * k.inverse_chassis_stiffness;
        let (fm, fd) = self.mean_and_damping(delta);
        let scale = rigid / self.preload;
        (fm * scale, fd * scale)
    }

    /// The steepest slope of the loading and unloading curves [N/m].
    pub fn steepest_slope(&self) -> f64 {
        self.segments
            .iter()
            .map(|s| (s.mean_slope + s.damping_slope).max(s.mean_slope - s.damping_slope))
            .fold(0.0, f64::max)
    }

    /// Loading-curve force at deflection d [N].
    pub fn loading_force(&self, d: f64) -> f64 {
        let (m, c) = self.mean_and_damping(d);
        m + c
    }

    /// Unloading-curve force at deflection d [N].
    pub fn unloading_force(&self, d: f64) -> f64 {
        let (m, c) = self.mean_and_damping(d);
        m - c
    }

    /// The coupler force split for the integrator: `explicit + c·v` is the force, where `c` is
    /// the linear damping of the switching band (|v| < v_f) that the solver treats implicitly
    /// (it is stiff: F_d/v_f reaches 10⁸ N·s/m), and zero outside the band.
    #[inline(always)]
    pub fn force_split(&self, x: f64, v: f64, k: &ConnectionLaw) -> ForceSplit {
        let ax = x.abs();
        if ax <= k.slack {
            return ForceSplit::ZERO;
        }
        let s = if x > 0.0 { 1.0 } else { -1.0 };
        let d = ax - k.slack;
        if d > self.full_stroke {
            return ForceSplit {
                explicit: s
                    * (self.full_stroke_force + k.chassis_stiffness * (d - self.full_stroke)),
                damping: 0.0,
            };
        }
        let (fm, fd) = self.preloaded_mean_and_damping(d, k);
        let u = s * v;
        if u.abs() >= k.switching_speed {
            ForceSplit {
                explicit: s * (fm + fd.copysign(u)),
                damping: 0.0,
            }
        } else {
            // s·(F_m + F_d·u/v_f) = s·F_m + (F_d/v_f)·v, since s·s = 1.
            ForceSplit {
                explicit: s * fm,
                damping: fd * k.inverse_switching_speed,
            }
        }
    }

    /// The coupler force of Eq. 1–3 [N], tension positive.
    #[inline]
    pub fn force(&self, x: f64, v: f64, k: &ConnectionLaw) -> f64 {
        let f = self.force_split(x, v, k);
        f.explicit + f.damping * v
    }
}

/// The run-time constants of every connection's law (FMU parameters): slack f_c, switching
/// speed v_f and chassis stiffness K_s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConnectionLaw {
    /// f_c [m].
    pub slack: f64,
    /// v_f [m/s].
    pub switching_speed: f64,
    /// 1/v_f [s/m].
    pub inverse_switching_speed: f64,
    /// K_s [N/m].
    pub chassis_stiffness: f64,
    /// 1/K_s [m/N].
    pub inverse_chassis_stiffness: f64,
}

impl ConnectionLaw {
    pub fn new(slack: f64, switching_speed: f64, chassis_stiffness: f64) -> ConnectionLaw {
        ConnectionLaw {
            slack,
            switching_speed,
            inverse_switching_speed: 1.0 / switching_speed,
            chassis_stiffness,
            inverse_chassis_stiffness: 1.0 / chassis_stiffness,
        }
    }
}

/// A coupler force as `explicit + damping·v` (see [`ConnectionCurve::force_split`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceSplit {
    pub explicit: f64,
    pub damping: f64,
}

impl ForceSplit {
    pub const ZERO: ForceSplit = ForceSplit {
        explicit: 0.0,
        damping: 0.0,
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mt2() -> GearCurve {
        GearCurve::new(
            0.083,
            &[0.0, 0.020, 0.040, 0.060, 0.075, 0.083],
            &[50e3, 300e3, 500e3, 800e3, 1300e3, 2270e3],
            0.2,
        )
        .unwrap()
    }

    fn loco_gear() -> GearCurve {
        GearCurve::new(
            0.073,
            &[0.0, 0.020, 0.040, 0.060, 0.073],
            &[100e3, 500e3, 900e3, 1500e3, 2500e3],
            0.4,
        )
        .unwrap()
    }

    #[test]
    fn two_equal_gears_in_series_double_the_stroke_at_each_force() {
        let g = mt2();
        let c = ConnectionCurve::in_series(&[g.clone(), g.clone()]);
        assert!((c.full_stroke - 0.166).abs() < 1e-12);
        assert!((c.full_stroke_force - 2270e3).abs() < 1e-6);
        for s in [0.0, 0.01, 0.02, 0.033, 0.06, 0.08, 0.083] {
            let f_l = c.loading_force(2.0 * s);
            let f_u = c.unloading_force(2.0 * s);
            assert!((f_l - g.loading_force(s)).abs() < 1e-6, "loading at {s}");
            assert!(
                (f_u - g.unloading_force(s)).abs() < 1e-6,
                "unloading at {s}"
            );
        }
    }

    #[test]
    fn loco_wagon_connection_ends_when_the_weaker_gear_is_home() {
        let c = ConnectionCurve::in_series(&[loco_gear(), mt2()]);
        // MT-2 is the weaker gear (2270 kN < 2500 kN); the loco gear is then at
        // 60 + 13·(2270 − 1500)/(2500 − 1500) = 70.01 mm.
        let loco_stroke = 0.060 + 0.013 * 770.0 / 1000.0;
        assert!((c.full_stroke - (0.083 + loco_stroke)).abs() < 1e-12);
        assert!((c.full_stroke_force - 2270e3).abs() < 1e-6);
        // Between the two preloads (50 and 100 kN) only the MT-2 moves: at 100 kN it is at
        // 20·(100 − 50)/(300 − 50) = 4 mm.
        assert!((c.loading_force(0.004) - 100e3).abs() < 1e-6);
        // At 500 kN: MT-2 at 40 mm, loco gear at 20 mm.
        assert!((c.loading_force(0.060) - 500e3).abs() < 1e-6);
        // Unloading: at full stroke the MT-2 is home (its unloading force ≤ 454 kN there) and
        // the loco gear unloads from its own full-stroke point: 0.4 × 2270 kN = 908 kN.
        assert!((c.unloading_force(c.full_stroke) - 908e3).abs() < 1.0);
        for k in 0..=100 {
            let d = c.full_stroke * k as f64 / 100.0;
            assert!(c.unloading_force(d) <= c.loading_force(d) + 1e-6);
        }
    }

    #[test]
    fn force_law_regimes() {
        let c = ConnectionCurve::in_series(&[mt2(), mt2()]);
        let (fc, vf, ks) = (0.019, 0.01, 1e8);
        let k = ConnectionLaw::new(fc, vf, ks);
        // Eq. 1: free slack.
        assert_eq!(c.force(0.0189, 1.0, &k), 0.0);
        assert_eq!(c.force(-0.0189, -1.0, &k), 0.0);
        // Eq. 2: loading while closing, unloading while opening, in tension and compression.
        let x = fc + 0.04;
        assert!((c.force(x, 0.5, &k) - 300e3).abs() < 1e-6);
        assert!((c.force(x, -0.5, &k) - 60e3).abs() < 1e-6);
        assert!((c.force(-x, -0.5, &k) + 300e3).abs() < 1e-6);
        assert!((c.force(-x, 0.5, &k) + 60e3).abs() < 1e-6);
        // In the switching band the force moves linearly between the curves.
        assert!((c.force(x, 0.0, &k) - 180e3).abs() < 1e-6);
        assert!((c.force(x, 0.005, &k) - 240e3).abs() < 1e-6);
        assert!((c.force(-x, -0.005, &k) + 240e3).abs() < 1e-6);
        // Eq. 3: past full stroke, the chassis stiffness.
        let past = fc + 0.166 + 0.001;
        assert!((c.force(past, 0.0, &k) - (2270e3 + 1e5)).abs() < 1e-6);
        assert!((c.force(-past, 0.0, &k) + (2270e3 + 1e5)).abs() < 1e-6);
    }

    #[test]
    fn preload_is_taken_up_rigidly_from_the_slack_edge() {
        let c = ConnectionCurve::in_series(&[mt2(), mt2()]);
        let k = ConnectionLaw::new(0.019, 0.01, 1e8);
        // δ = 50 kN / 1e8 N/m = 0.5 mm. Halfway up the ramp, half the curve values at δ.
        let delta = 50e3 / 1e8;
        let at = |d: f64, v: f64| c.force(0.019 + d, v, &k);
        let (l, u) = (c.loading_force(delta), c.unloading_force(delta));
        assert!((at(0.5 * delta, 1.0) - 0.5 * l).abs() < 1e-6);
        assert!((at(0.5 * delta, -1.0) - 0.5 * u).abs() < 1e-6);
        // Continuous at the slack edge and at δ, in tension and compression.
        assert!(at(1e-12, 1.0).abs() < 1e-3);
        assert!((at(delta * (1.0 - 1e-12), 1.0) - at(delta * (1.0 + 1e-12), 1.0)).abs() < 1e-3);
        assert!((c.force(-0.019 - 0.5 * delta, -1.0, &k) + 0.5 * l).abs() < 1e-6);
        // The loading slope on the ramp is the chassis stiffness (the tabled curve barely moves
        // over 0.5 mm: 12.5 MN/m·0.5 mm = 6 kN, so the slope is K_s·(1 + 6/50) at most).
        let slope = (at(0.4 * delta, 1.0) - at(0.2 * delta, 1.0)) / (0.2 * delta);
        assert!(slope > 1e8 && slope < 1.13e8, "{slope}");
    }

    #[test]
    fn force_split_reassembles_the_force() {
        let c = ConnectionCurve::in_series(&[loco_gear(), mt2()]);
        for &x in &[-0.2, -0.1, -0.03, 0.0, 0.01, 0.05, 0.12, 0.2] {
            for &v in &[-0.3, -0.009, -0.001, 0.0, 0.002, 0.0099, 0.5] {
                let k = ConnectionLaw::new(0.019, 0.01, 1e8);
                let s = c.force_split(x, v, &k);
                let f = c.force(x, v, &k);
                assert!((s.explicit + s.damping * v - f).abs() < 1e-6);
                assert!(s.damping >= 0.0);
            }
        }
    }

    #[test]
    fn gear_tables_are_rejected_with_the_field_named() {
        let e = GearCurve::new(0.083, &[0.0, 0.04, 0.03], &[1.0, 2.0, 3.0], 0.2).unwrap_err();
        assert!(e.contains("loading.stroke"), "{e}");
        let e = GearCurve::new(0.083, &[0.0, 0.083], &[5.0, 4.0], 0.2).unwrap_err();
        assert!(e.contains("loading.force"), "{e}");
        let e = GearCurve::new(0.083, &[0.0, 0.083], &[4.0, 5.0], 1.5).unwrap_err();
        assert!(e.contains("loading_fraction"), "{e}");
    }
}
