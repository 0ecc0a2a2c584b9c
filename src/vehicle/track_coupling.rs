//! One wheelset on elastic track (MODEL.md §8, issue 4): the wheelset of [`super::wheelset`]
//! running over two vertical ballasted rails ([`crate::track::VerticalTrack`], left and right),
//! coupled through the wheel–rail normal contact. The rigid-track model stays the plain
//! [`Wheelset`]; this one wraps it and adds the rails.
//!
//! # Coupling
//!
//! The wheelset rolls at the forward speed V along the rails' window: its track position x
//! advances by V·h per step, and both wheels sit at x (the contact lead of a yawed wheelset,
//! a few mm, is neglected along the track). Per step h:
//!
//! 1. the rail displacement w_i(x) and velocity ẇ_i(x) under each wheel (downward, from the rail
//!    modes) are read from the two tracks;
//! 2. the wheelset takes one RK4 step with the rails moving as w_i + ẇ_i·τ through the step: the
//!    normal approach drops by w_i cos δ_i (the rail's vertical displacement projected on the
//!    contact normal) and the lateral slip gains ẇ_i sin δ_i
//!    ([`super::contact::WheelRailContact::contact_state_on_rails`]);
//! 3. each rail takes one symplectic-Euler step under its wheel's load P_i, held through the
//!    step at the step's mid position x + V·h/2. P_i is the RK4-weighted mean of the four stage
//!    loads, so the rail receives exactly the vertical impulse the wheelset received from it:
//!    the coupling conserves vertical momentum step by step.
//!
//! Zhai's Hertz spring has no damping, so only the approach (not its rate) enters the normal
//! force; the rail velocity enters the lateral slip.
//!
//! # Step
//!
//! The scheme is explicit and staggered (wheelset first, rails with its loads), so one common
//! step must resolve (a) the rails' highest modes ([`VerticalTrack::stable_step`]), (b) the
//! creep damping of the wheelset ([`Wheelset::creep_damping_rate`], h·rate ≤ 1.5), and (c) the
//! contact mode of the Hertz spring between the wheelset and the rail's local modal mass,
//! ω_c² = k_H·(1/m_w + Σ_k Z_k(x)²), k_H = 3N/(2δ) at the static wheel load, Σ_k Z_k² ≤
//! 2n/(m L); ω_c ≈ 1.3×10⁴ rad/s for the C80 on the 75 kg/m track, ω_c h = 0.13 at 10⁻⁵ s,
//! required ≤ 0.5. [`WheelsetOnTrack::new`] asserts all three. The step allocates nothing.

use super::contact::{RailMotion, LEFT, RIGHT};
use super::wheelset::{Wheelset, WheelsetInputs, WheelsetState};
use crate::track::{PointLoad, TrackParams, VerticalTrack};
use crate::wheel_rail::{Result, WheelRailError};

/// Largest accepted ω_c·h of the wheel–rail contact mode.
pub const CONTACT_MODE_LIMIT: f64 = 0.5;
/// Largest accepted h × creep-damping rate (RK4 on the real axis: 2.78, with margin).
pub const CREEP_DAMPING_LIMIT: f64 = 1.5;

/// A wheelset on two elastic vertical rails (see the module documentation).
#[derive(Debug, Clone)]
pub struct WheelsetOnTrack {
    wheelset: Wheelset,
    /// [left, right] rails.
    rails: [VerticalTrack; 2],
    /// Track position of the wheelset along the window [m].
    position: f64,
    step: f64,
    /// Wheel loads of the last step, P [N] (left, right; downward on the rails).
    loads: [f64; 2],
}

impl WheelsetOnTrack {
    /// The wheelset (with its current state) at track position `position` [m] on two rails of
    /// `track`, at rest, integrated at the step `step` [s]. Panics if the step is not within
    /// the stable steps of the rails, of the creep damping and of the contact mode (see the
    /// module documentation), or if `position` is outside the window.
    pub fn new(wheelset: Wheelset, track: &TrackParams, position: f64, step: f64) -> Self {
        let rail = VerticalTrack::new(track);
        assert!(
            position > 0.0 && position < rail.length(),
            "wheelset position {position} m outside the track window (0, {}) m",
            rail.length()
        );
        let track_step = rail.stable_step();
        assert!(
            step > 0.0 && step <= track_step,
            "step {step:e} s above the track's stable step {track_step:e} s"
        );
        let contact_mode = Self::contact_mode_frequency(&wheelset, track, rail.modes());
        assert!(
            contact_mode * step <= CONTACT_MODE_LIMIT,
            "step {step:e} s: contact mode ω_c h = {:.3} > {CONTACT_MODE_LIMIT}",
            contact_mode * step
        );
        let mut probe = wheelset.clone();
        if let Ok(rest) = probe.rest_state(probe.state().pose.y) {
            probe.set_state(rest);
        }
        let creep_rate = probe
            .creep_damping_rate(&WheelsetInputs::default())
            .unwrap_or(0.0);
        assert!(
            creep_rate * step <= CREEP_DAMPING_LIMIT,
            "step {step:e} s: creep damping h·rate = {:.3} > {CREEP_DAMPING_LIMIT}",
            creep_rate * step
        );
        Self {
            wheelset,
            rails: [rail.clone(), rail],
            position,
            step,
            loads: [0.0; 2],
        }
    }

    /// Upper bound of the contact-mode angular frequency ω_c [rad/s] at the static wheel load:
    /// the Hertz tangent stiffness between half the wheelset mass and the rail's local modal
    /// mass (bound 2n/(m L) on Σ_k Z_k(x)²).
    pub fn contact_mode_frequency(wheelset: &Wheelset, track: &TrackParams, modes: usize) -> f64 {
        let load = 0.5 * wheelset.params().axle_load();
        let hertz = wheelset.contact().params().hertz;
        let stiffness = 1.5 * load / hertz.approach(load);
        let length = (track.window.sleepers + 1) as f64 * track.sleeper.spacing;
        let rail_inverse_mass = 2.0 * modes as f64 / (track.rail.mass_per_length * length);
        (stiffness * (2.0 / wheelset.params().mass + rail_inverse_mass)).sqrt()
    }

    pub fn wheelset(&self) -> &Wheelset {
        &self.wheelset
    }

    /// The rails [left, right].
    pub fn rails(&self) -> &[VerticalTrack; 2] {
        &self.rails
    }

    /// Track position of the wheelset along the window [m].
    pub fn position(&self) -> f64 {
        self.position
    }

    /// The integration step [s].
    pub fn step_size(&self) -> f64 {
        self.step
    }

    /// Time integrated so far [s] (the wheelset's clock).
    pub fn time(&self) -> f64 {
        self.wheelset.time()
    }

    /// Wheel loads P [N] (left, right; downward on the rails) of the last step, the RK4 mean
    /// over the step; zero before the first step.
    pub fn wheel_loads(&self) -> [f64; 2] {
        self.loads
    }

    /// Rail displacement and velocity under each wheel at the current state (downward).
    pub fn rail_motion(&self) -> RailMotion {
        let x = self.position;
        RailMotion {
            displacement: [
                self.rails[LEFT].rail_displacement(x),
                self.rails[RIGHT].rail_displacement(x),
            ],
            velocity: [
                self.rails[LEFT].rail_velocity(x),
                self.rails[RIGHT].rail_velocity(x),
            ],
            compliance: [0.0; 2],
            gauge_widening: 0.0,
            // The vertical track has no lateral motion.
            lateral_velocity: [0.0; 2],
        }
    }

    /// Sets the wheelset's state (the rails keep theirs).
    pub fn set_wheelset_state(&mut self, state: WheelsetState) {
        self.wheelset.set_state(state);
    }

    /// Static equilibrium of wheelset and rails at rest at lateral position `y` [m]: the rigid
    /// track's rest state gives the wheel loads (the vertical and roll balance do not depend on
    /// the rails' deflection to first order); both rails are put into static equilibrium under
    /// them ([`VerticalTrack::set_static`], which allocates: not for the time loop), and the
    /// wheelset is lowered and rolled until each wheel's approach, measured from its deflected
    /// rail, is the rigid one again (Newton on z and φ, two or three iterations).
    pub fn set_static(&mut self, y: f64) -> Result<()> {
        let rest = self.wheelset.rest_state(y)?;
        self.wheelset.set_state(rest);
        let inputs = WheelsetInputs::default();
        let rigid = self.wheelset.forces(&inputs)?;
        let contact = self.wheelset.contact().clone();
        let rates = Default::default();
        let target = contact.contact_state(&rest.pose, &rates)?;
        for (i, rail) in self.rails.iter_mut().enumerate() {
            rail.set_static(&[PointLoad {
                x: self.position,
                force: rigid.wheels[i].vertical,
            }]);
        }
        let motion = self.rail_motion();
        let mut pose = rest.pose;
        for _ in 0..20 {
            let state = contact.contact_state_on_rails(&pose, &rates, &motion)?;
            let r: [f64; 2] =
                std::array::from_fn(|i| state.wheels[i].approach - target.wheels[i].approach);
            if r.iter().all(|r| r.abs() < 1e-15) {
                break;
            }
            // ∂δ_i/∂z = −n_z, ∂δ_i/∂φ = −(p_y n_z − p_z n_y) (d = (0, −p_z Δφ, Δz + p_y Δφ)).
            let j: [[f64; 2]; 2] = std::array::from_fn(|i| {
                let w = &state.wheels[i];
                [
                    -w.normal[2],
                    -(w.position[1] * w.normal[2] - w.position[2] * w.normal[1]),
                ]
            });
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            pose.z -= (r[0] * j[1][1] - r[1] * j[0][1]) / det;
            pose.roll -= (j[0][0] * r[1] - j[1][0] * r[0]) / det;
        }
        self.wheelset.set_state(WheelsetState {
            pose,
            rates: [0.0; 4],
        });
        self.loads = [rigid.wheels[LEFT].vertical, rigid.wheels[RIGHT].vertical];
        Ok(())
    }

    /// Advances wheelset and rails by one step (see the module documentation) with the
    /// inputs held. Errs, with the state unchanged, if the wheelset leaves its contact table
    /// or the step would carry it out of the track window.
    pub fn advance(&mut self, inputs: &WheelsetInputs) -> Result<()> {
        let h = self.step;
        let x_end = self.position + inputs.speed * h;
        let length = self.rails[LEFT].length();
        if !(x_end > 0.0 && x_end < length) {
            return Err(WheelRailError::Contact {
                y: self.wheelset.state().pose.y,
                message: format!(
                    "the wheelset at x = {x_end:.3} m has left the track window (0, {length:.1}) m"
                ),
            });
        }
        let motion = self.rail_motion();
        self.loads = self.wheelset.step_on_rails(h, inputs, &motion)?;
        let x_mid = self.position + 0.5 * inputs.speed * h;
        for (rail, &force) in self.rails.iter_mut().zip(&self.loads) {
            rail.step(h, &[PointLoad { x: x_mid, force }]);
        }
        self.position = x_end;
        Ok(())
    }
}
