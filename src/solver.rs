//! The fixed-step integrator of the longitudinal train: semi-implicit Euler in which
//!
//! 1. the elastic and out-of-band hysteresis forces of the couplers, gravity and traction are
//!    explicit (symplectic Euler: velocities first, positions with the new velocities);
//! 2. the linear damping of the draft gears' switching band (F_d/v_f, up to 10⁸ N·s/m, far
//!    stiffer than anything else in the chain) is implicit: one tridiagonal solve per run of
//!    couplers in the band, which keeps the step free of the 1/(F_d/v_f·2/m) limit;
//! 3. brakes, running resistance and dynamic brake are Coulomb-like forces applied last as a
//!    projection: they slow a vehicle down to rest and hold it there up to their capacity, and
//!    never drive it backwards.
//!
//! The step allocates nothing: every work array lives in [`Scratch`].

use crate::brake::HeldBrake;
use crate::coupler::ConnectionLaw;
use crate::profile::VerticalProfile;
use crate::train::{Train, TrainState, GRAVITY};

/// Where the gradient under each vehicle comes from during a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GradientSource<'a> {
    /// Gradient force of each vehicle, m g sin(arctan i), held through the step [N].
    Held(&'a [f64]),
    /// The built-in vertical profile, evaluated at each vehicle's centre at every step.
    Profile(&'a VerticalProfile),
}

/// Everything a step needs besides the state: held inputs and the connection constants.
#[derive(Debug, Clone, Copy)]
pub struct StepInputs<'a> {
    pub brakes: &'a [HeldBrake],
    /// Forward (traction) force of each vehicle [N] (zero for wagons).
    pub traction: &'a [f64],
    /// Dynamic-brake force magnitude of each vehicle [N].
    pub dynamic_brake: &'a [f64],
    pub gradient: GradientSource<'a>,
    /// Slack, switching speed and chassis stiffness of the connections.
    pub law: ConnectionLaw,
}

/// Work arrays of the step, and what the last step did (for outputs and balance checks).
#[derive(Debug, Clone)]
pub struct Scratch {
    explicit: Vec<f64>,
    damping: Vec<f64>,
    c_prime: Vec<f64>,
    d_prime: Vec<f64>,
    /// Each vehicle's friction impulse per unit mass h·F/m_eff, its capacity in the step [m/s].
    friction_capacity: Vec<f64>,
    /// The part of it the projection of the explicit step used, signed [m/s].
    friction_used: Vec<f64>,
    /// Sum of the external forces on each vehicle in the last step, the retarding forces as
    /// realised by the projection (so Σ m_eff·Δv/h equals their sum exactly) [N].
    pub external_force: Vec<f64>,
    /// Retarding force (brake + resistance + dynamic brake) realised in the last step [N].
    pub retarding_force: Vec<f64>,
    /// Share of the brake in each vehicle's retarding capacity in the last step [-].
    pub brake_share: Vec<f64>,
    /// Acceleration of each vehicle over the last step [m/s²].
    pub acceleration: Vec<f64>,
    /// `Some(law)` while `explicit` and `damping` hold the coupler force split of the state
    /// the train has (under `law`), computed by [`coupler_forces`]: the next step then
    /// starts from it instead of evaluating the same forces again.
    split_law: Option<ConnectionLaw>,
}

impl Scratch {
    pub fn new(vehicles: usize) -> Scratch {
        let couplers = vehicles.saturating_sub(1);
        Scratch {
            explicit: vec![0.0; couplers],
            damping: vec![0.0; couplers],
            c_prime: vec![0.0; vehicles],
            d_prime: vec![0.0; vehicles],
            friction_capacity: vec![0.0; vehicles],
            friction_used: vec![0.0; vehicles],
            external_force: vec![0.0; vehicles],
            retarding_force: vec![0.0; vehicles],
            brake_share: vec![0.0; vehicles],
            acceleration: vec![0.0; vehicles],
            split_law: None,
        }
    }

    /// Says that the train's state changed outside [`step`] (or that the forces computed by
    /// [`coupler_forces`] were not taken): the next step evaluates its coupler forces.
    pub fn forget_coupler_split(&mut self) {
        self.split_law = None;
    }
}

/// Running maxima of every coupler's force over all step points [N] (compression positive).
#[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CouplerPeaks {
    pub tension: Vec<f64>,
    pub compression: Vec<f64>,
}

/// Clone by hand for `clone_from`: the model backs this up at the start of every step, and the
/// derived `clone_from` would allocate new vectors each time instead of reusing the backup's.
impl Clone for CouplerPeaks {
    fn clone(&self) -> CouplerPeaks {
        CouplerPeaks {
            tension: self.tension.clone(),
            compression: self.compression.clone(),
        }
    }

    fn clone_from(&mut self, source: &CouplerPeaks) {
        self.tension.clone_from(&source.tension);
        self.compression.clone_from(&source.compression);
    }
}

impl CouplerPeaks {
    pub fn new(couplers: usize) -> CouplerPeaks {
        CouplerPeaks {
            tension: vec![0.0; couplers],
            compression: vec![0.0; couplers],
        }
    }

    /// Keeps the larger values.
    #[inline]
    pub fn record(&mut self, j: usize, force: f64) {
        self.tension[j] = max(force, self.tension[j]);
        self.compression[j] = max(-force, self.compression[j]);
    }
}

/// Gravity force along the track, m g sin(arctan i) [N]. sin(arctan i) = i/√(1+i²) is
/// evaluated by its series i·(1 − i²/2 + 3i⁴/8), whose relative error 5i⁶/16 stays below 5e-9
/// for |i| ≤ 50 ‰ (no square root or division in the hot loop).
#[inline]
pub fn gradient_force(mass: f64, gradient: f64) -> f64 {
    let i2 = gradient * gradient;
    mass * GRAVITY * gradient * (1.0 - i2 * (0.5 - 0.375 * i2))
}

/// Coulomb friction as a projection: reduce |v| by `impulse` (= h·F/m ≥ 0), stopping at zero
/// (exactly zero when |v| ≤ impulse). Branch-free: v minus v clamped to ±impulse.
#[inline(always)]
pub fn apply_friction(v: f64, impulse: f64) -> f64 {
    v - min(max(v, -impulse), impulse)
}

/// max and min of finite numbers as single instructions (`f64::max` carries a NaN rule that
/// costs extra instructions in the hot loop; nothing here is NaN).
#[inline(always)]
fn max(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

#[inline(always)]
fn min(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// Advances the train by one internal step `h`. With `record`, the step also fills the
/// per-vehicle records of `scratch` (external and retarding forces, accelerations); the model
/// asks for them on the last internal step of a communication step only.
///
/// Returns whether the state changed. A step that changes nothing is a fixed point of the step
/// map for the held inputs (a train at rest, held by its brakes), so the caller may skip the
/// identical steps that would follow: the result is bit-for-bit the same.
pub fn step(
    train: &Train,
    inputs: &StepInputs<'_>,
    state: &mut TrainState,
    peaks: &mut CouplerPeaks,
    scratch: &mut Scratch,
    h: f64,
    record: bool,
) -> bool {
    if record {
        step_impl::<true>(train, inputs, state, peaks, scratch, h)
    } else {
        step_impl::<false>(train, inputs, state, peaks, scratch, h)
    }
}

/// [`step`], compiled once with and once without the records.
#[inline(always)]
fn step_impl<const RECORD: bool>(
    train: &Train,
    inputs: &StepInputs<'_>,
    state: &mut TrainState,
    peaks: &mut CouplerPeaks,
    scratch: &mut Scratch,
    h: f64,
) -> bool {
    let record = RECORD;
    let n = train.vehicle_count();
    // The split coupler_forces left is that of this state, and its forces are in the
    // maxima already (the caller recorded them).
    if scratch.split_law != Some(inputs.law) {
        evaluate_couplers(train, inputs, state, peaks, scratch);
    }
    scratch.split_law = None;
    // Explicit forces, v* = v + h·F/m_eff, then the retarding forces as a friction projection of
    // v*, before the band damping: the damping then sees the braked velocities, as the
    // continuous equations do. (Projecting after the damping solve made every band coupler
    // carry h·c·Δa too much force, where Δa is the difference of its neighbours' braking
    // decelerations: a first-order error in h of 1 % per millisecond on the level run's
    // quasi-static tension.) What the friction has left of its capacity then takes up what the
    // damping solve gives a vehicle held at rest, or one it would turn back.
    for i in 0..n {
        let pull_front = if i > 0 { scratch.explicit[i - 1] } else { 0.0 };
        let pull_rear = if i + 1 < n { scratch.explicit[i] } else { 0.0 };
        let gravity = match inputs.gradient {
            GradientSource::Held(f) => f[i],
            GradientSource::Profile(p) => {
                let s = train.initial_position[i] + state.displacement[i];
                gradient_force(train.mass[i], p.gradient(s))
            }
        };
        let external = inputs.traction[i] - gravity;
        let v_old = state.velocity[i];
        let v_star = v_old + h * (pull_front - pull_rear + external) * train.inverse_inertia[i];
        let brake = inputs.brakes[i].force(v_old);
        let moving_only = if v_old != 0.0 {
            train.resistance[i].force(v_old) + inputs.dynamic_brake[i]
        } else {
            0.0
        };
        let capacity = brake + moving_only;
        let impulse = h * capacity * train.inverse_inertia[i];
        let v = apply_friction(v_star, impulse);
        scratch.d_prime[i] = v;
        scratch.friction_capacity[i] = impulse;
        scratch.friction_used[i] = v_star - v;
        if record {
            scratch.external_force[i] = external;
            scratch.retarding_force[i] = (v_star - v) * train.inertia[i] / h;
            scratch.brake_share[i] = if capacity > 0.0 {
                brake / capacity
            } else {
                0.0
            };
        }
    }
    solve_band_damping(train, scratch, h);
    // The friction impulse in all, r + r₂, stays within ±capacity: r₂ brings the damped
    // velocity as near to rest as that allows. Then positions with the new velocities.
    let mut changed = false;
    for i in 0..n {
        let v_old = state.velocity[i];
        let v_damped = scratch.d_prime[i];
        let (capacity, used) = (scratch.friction_capacity[i], scratch.friction_used[i]);
        let v = v_damped - min(max(v_damped, -capacity - used), capacity - used);
        if record {
            let retarding = scratch.retarding_force[i] + (v_damped - v) * train.inertia[i] / h;
            scratch.retarding_force[i] = retarding.abs();
            scratch.external_force[i] -= retarding;
            scratch.acceleration[i] = (v - v_old) / h;
        }
        let u = state.displacement[i] + h * v;
        changed |= (v != v_old) | (u != state.displacement[i]);
        state.velocity[i] = v;
        state.displacement[i] = u;
    }
    changed
}

/// Splits every coupler force into its explicit part and band damping, and records the full
/// force at the step's start point in the running maxima.
#[inline]
fn evaluate_couplers(
    train: &Train,
    inputs: &StepInputs<'_>,
    state: &TrainState,
    peaks: &mut CouplerPeaks,
    scratch: &mut Scratch,
) {
    let n = train.coupler_count();
    // Equal-length slices let the compiler drop the bounds checks in the loop.
    let (u, vel) = (&state.displacement[..n + 1], &state.velocity[..n + 1]);
    let of = &train.connection_of[..n];
    let (explicit, damping) = (&mut scratch.explicit[..n], &mut scratch.damping[..n]);
    let (tension, compression) = (&mut peaks.tension[..n], &mut peaks.compression[..n]);
    let curves = &train.connection_curves;
    for j in 0..n {
        let x = u[j] - u[j + 1];
        let v = vel[j] - vel[j + 1];
        let f = curves[of[j] as usize].force_split(x, v, &inputs.law);
        explicit[j] = f.explicit;
        damping[j] = f.damping;
        let full = f.explicit + f.damping * v;
        tension[j] = if full > tension[j] { full } else { tension[j] };
        compression[j] = if -full > compression[j] {
            -full
        } else {
            compression[j]
        };
    }
}

/// The coupler forces of the train's state [N] (tension positive; the state a step ended in, or
/// one set from outside), into `force` (one per coupler), their split kept in `scratch` for the
/// next step (which would evaluate the same forces at its start). The caller records them in
/// the maxima, or, if it does not take them, calls [`Scratch::forget_coupler_split`].
pub fn coupler_forces(
    train: &Train,
    law: &ConnectionLaw,
    state: &TrainState,
    scratch: &mut Scratch,
    force: &mut [f64],
) {
    let n = train.coupler_count();
    let (u, vel) = (&state.displacement[..n + 1], &state.velocity[..n + 1]);
    let (of, force) = (&train.connection_of[..n], &mut force[..n]);
    let (explicit, damping) = (&mut scratch.explicit[..n], &mut scratch.damping[..n]);
    let curves = &train.connection_curves;
    for j in 0..n {
        let v = vel[j] - vel[j + 1];
        let f = curves[of[j] as usize].force_split(u[j] - u[j + 1], v, law);
        explicit[j] = f.explicit;
        damping[j] = f.damping;
        force[j] = f.explicit + f.damping * v;
    }
    scratch.split_law = Some(*law);
}

/// Implicit band damping: (M + h·Bᵀ C B)·v = M·v* for each run of consecutive couplers whose
/// damping c_j > 0 (Thomas algorithm; the matrix is symmetric and diagonally dominant).
/// Vehicles outside every run keep v*. Solved in place in `scratch.d_prime`.
// The negated comparison is meant: see the comment in the loop.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn solve_band_damping(train: &Train, scratch: &mut Scratch, h: f64) {
    let couplers = train.coupler_count();
    let mut j = 0;
    while j < couplers {
        // `!(c > 0)` rather than `c == 0`: a NaN damping (a diverged state, caught after the
        // step) must end the block, not stall the scan.
        if !(scratch.damping[j] > 0.0) {
            j += 1;
            continue;
        }
        let first = j;
        while j < couplers && scratch.damping[j] > 0.0 {
            j += 1;
        }
        // Couplers first..j-1 are in the band: vehicles first..=j.
        solve_block(train, scratch, h, first, j);
    }
}

/// One block by twisted factorisation ("burn at both ends"): elimination runs from both ends
/// towards the middle row at once, then substitution runs outwards. The two halves are
/// independent chains, which halves the latency of the division-bound sweep.
fn solve_block(train: &Train, scratch: &mut Scratch, h: f64, first: usize, last: usize) {
    let c = &scratch.damping;
    let q = &mut scratch.c_prime; // γ_i (upper half) or ε_i (lower half)
    let r = &mut scratch.d_prime; // v*_i in, δ_i / ζ_i, then v_i out
    let m = &train.inertia;
    // hc(i) = h·c_i couples vehicles i and i+1. Row i:
    //   −hc(i−1)·v_{i−1} + (m_i + hc(i−1) + hc(i))·v_i − hc(i)·v_{i+1} = m_i·v*_i.
    let hc = |i: usize| h * c[i];
    let middle = first + (last - first) / 2;
    // Forward rows first..middle−1: v_i + γ_i·v_{i+1} = δ_i.
    // Backward rows last..middle+1: v_i + ε_i·v_{i−1} = ζ_i.
    let (mut gamma, mut delta, mut hc_in) = (0.0, 0.0, 0.0);
    let (mut eps, mut zeta, mut hc_back) = (0.0, 0.0, 0.0);
    let (mut i, mut k) = (first, last);
    while i < middle || k > middle {
        if i < middle {
            let hc_out = hc(i);
            let inv = 1.0 / (m[i] + hc_in + hc_out + hc_in * gamma);
            delta = (m[i] * r[i] + hc_in * delta) * inv;
            gamma = -hc_out * inv;
            q[i] = gamma;
            r[i] = delta;
            hc_in = hc_out;
            i += 1;
        }
        if k > middle {
            let hc_out = hc(k - 1);
            let inv = 1.0 / (m[k] + hc_back + hc_out + hc_back * eps);
            zeta = (m[k] * r[k] + hc_back * zeta) * inv;
            eps = -hc_out * inv;
            q[k] = eps;
            r[k] = zeta;
            hc_back = hc_out;
            k -= 1;
        }
    }
    // Middle row with both neighbours eliminated (hc_in = hc(middle−1), hc_back = hc(middle)).
    let diag = m[middle] + hc_in + hc_back + hc_in * gamma + hc_back * eps;
    let v_mid = (m[middle] * r[middle] + hc_in * delta + hc_back * zeta) / diag;
    r[middle] = v_mid;
    // Substitution outwards.
    let (mut below, mut above) = (v_mid, v_mid);
    let (mut i, mut k) = (middle, middle);
    while i > first || k < last {
        if i > first {
            i -= 1;
            below = r[i] - q[i] * below;
            r[i] = below;
        }
        if k < last {
            k += 1;
            above = r[k] - q[k] * above;
            r[k] = above;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The twisted solve against a dense Gaussian elimination of the same tridiagonal system.
    #[test]
    #[allow(clippy::needless_range_loop)] // index loops read as the textbook elimination
    fn band_damping_solve_matches_dense_elimination() {
        use crate::config::TrainConfig;
        let config = TrainConfig::load_default().unwrap();
        let train = Train::new(&config);
        let n = train.vehicle_count();
        let h = 1e-3;
        for (first, last) in [(0, 1), (3, 5), (10, 17), (0, n - 1), (50, 53)] {
            let mut scratch = Scratch::new(n);
            for j in first..last {
                scratch.damping[j] =
                    1e6 * (1.0 + (j % 7) as f64) * if j % 3 == 0 { 50.0 } else { 1.0 };
            }
            for i in 0..n {
                scratch.d_prime[i] = ((i * 37 % 11) as f64 - 5.0) * 0.01;
            }
            let v_star = scratch.d_prime.clone();
            solve_block(&train, &mut scratch, h, first, last);
            // Dense system of the block.
            let size = last - first + 1;
            let mut a = vec![vec![0.0; size + 1]; size];
            for r in 0..size {
                let i = first + r;
                a[r][r] = train.inertia[i];
                a[r][size] = train.inertia[i] * v_star[i];
                if i > first {
                    let hc = h * scratch.damping[i - 1];
                    a[r][r] += hc;
                    a[r][r - 1] = -hc;
                }
                if i < last {
                    let hc = h * scratch.damping[i];
                    a[r][r] += hc;
                    a[r][r + 1] = -hc;
                }
            }
            for p in 0..size {
                for r in p + 1..size {
                    let f = a[r][p] / a[p][p];
                    for col in p..=size {
                        a[r][col] -= f * a[p][col];
                    }
                }
            }
            let mut x = vec![0.0; size];
            for r in (0..size).rev() {
                let s: f64 = (r + 1..size).map(|col| a[r][col] * x[col]).sum();
                x[r] = (a[r][size] - s) / a[r][r];
            }
            for r in 0..size {
                let got = scratch.d_prime[first + r];
                assert!(
                    (got - x[r]).abs() < 1e-12,
                    "block {first}..={last} row {r}: {got} vs {}",
                    x[r]
                );
            }
            // Momentum is conserved by the damping.
            let before: f64 = (first..=last).map(|i| train.inertia[i] * v_star[i]).sum();
            let after: f64 = (first..=last)
                .map(|i| train.inertia[i] * scratch.d_prime[i])
                .sum();
            assert!((before - after).abs() < 1e-9 * before.abs().max(1.0));
        }
    }

    #[test]
    fn friction_projection_stops_and_holds() {
        assert_eq!(apply_friction(1.0, 0.25), 0.75);
        assert_eq!(apply_friction(-1.0, 0.25), -0.75);
        assert_eq!(apply_friction(0.1, 0.25), 0.0);
        assert_eq!(apply_friction(-0.1, 0.25), 0.0);
        assert_eq!(apply_friction(0.0, 0.0), 0.0);
    }

    #[test]
    fn gradient_force_is_weight_times_sine_of_the_slope_angle() {
        for i in [0.0f64, 0.001, 0.004, 0.012, 0.03, 0.05] {
            let exact = 1000.0 * GRAVITY * i.atan().sin();
            let f = gradient_force(1000.0, i);
            assert!(
                (f - exact).abs() <= 5e-9 * exact.abs(),
                "i = {i}: {f} vs {exact}"
            );
        }
        assert!(gradient_force(1000.0, -0.012) < 0.0);
    }
}
