//! The longitudinal train: every vehicle a single mass on the track, joined by coupler
//! connections (MODEL.md §2). This module holds the per-vehicle constants in flat arrays (the
//! solver's hot loop walks them in order) and the state that the solver advances.

mod resistance;

pub use resistance::RunningResistance;

use serde::{Deserialize, Serialize};

use crate::config::{BrakeRigging, TrainConfig, VehicleKind};
use crate::coupler::ConnectionCurve;

/// Standard gravity [m/s²].
pub const GRAVITY: f64 = 9.80665;

/// The train's constants, one entry per vehicle (index 0 = head) or per coupler.
#[derive(Debug, Clone)]
pub struct Train {
    /// Mass m_i [kg] (gravity and resistance act on it).
    pub mass: Vec<f64>,
    /// m_i·(1 + rotating-mass fraction) [kg]: the inertia term.
    pub inertia: Vec<f64>,
    /// 1 / inertia [1/kg].
    pub inverse_inertia: Vec<f64>,
    /// Running resistance of each vehicle.
    pub resistance: Vec<RunningResistance>,
    /// Brake rigging of each vehicle (here, beside the masses, because the model turns every
    /// vehicle's pressure into its brake at every communication step).
    pub brake: Vec<BrakeRigging>,
    /// Track position of each vehicle's centre at t = 0 [m] (head front at 0, train along −s).
    pub initial_position: Vec<f64>,
    /// Distinct connection force laws, and which one each coupler uses.
    pub connection_curves: Vec<ConnectionCurve>,
    pub connection_of: Vec<u16>,
    /// Indices of the locomotives.
    pub locomotives: Vec<usize>,
    /// The steepest slope of any connection's force curves [N/m] (the chassis stiffness,
    /// a parameter, comes on top in [`Train::stable_step`]).
    steepest_curve: f64,
    /// The smallest inertia of any vehicle [kg].
    lightest: f64,
}

impl Train {
    pub fn new(config: &TrainConfig) -> Train {
        let mass = config.vehicles.iter().map(|v| v.mass).collect();
        let inertia: Vec<f64> = config
            .vehicles
            .iter()
            .map(|v| v.mass * (1.0 + v.rotating_mass_fraction))
            .collect();
        let inverse_inertia = inertia.iter().map(|m| 1.0 / m).collect();
        let brake = config.vehicles.iter().map(|v| v.brake).collect();
        let resistance = config
            .vehicles
            .iter()
            .map(|v| RunningResistance::new(&v.resistance, v.mass))
            .collect();
        let mut front = 0.0;
        let initial_position = config
            .vehicles
            .iter()
            .map(|v| {
                let centre = front - 0.5 * v.length;
                front -= v.length;
                centre
            })
            .collect();
        let mut connection_curves: Vec<ConnectionCurve> = Vec::new();
        let mut connection_of = Vec::with_capacity(config.connections.len());
        // Connections with equal force laws share one curve (two for the default train), so the
        // hot loop reads a few cache lines of curve data, not one per coupler.
        for curve in &config.connections {
            let k = match connection_curves.iter().position(|c| c == curve) {
                Some(k) => k,
                None => {
                    connection_curves.push(curve.clone());
                    connection_curves.len() - 1
                }
            };
            connection_of.push(k as u16);
        }
        let locomotives = config
            .vehicles
            .iter()
            .enumerate()
            .filter(|(_, v)| v.kind == VehicleKind::Locomotive)
            .map(|(i, _)| i)
            .collect();
        let steepest_curve = connection_curves
            .iter()
            .map(ConnectionCurve::steepest_slope)
            .fold(0.0, f64::max);
        let lightest = inertia.iter().copied().fold(f64::INFINITY, f64::min);
        Train {
            steepest_curve,
            lightest,
            mass,
            inertia,
            inverse_inertia,
            resistance,
            brake,
            initial_position,
            connection_curves,
            connection_of,
            locomotives,
        }
    }

    pub fn vehicle_count(&self) -> usize {
        self.mass.len()
    }

    pub fn coupler_count(&self) -> usize {
        self.connection_of.len()
    }

    /// Half the stability limit of the explicit coupler stiffness [s]. Symplectic Euler on a
    /// chain of masses is stable for h·ω_max < 2; Gershgorin's bound on M⁻¹K gives
    /// ω_max² ≤ 4·k_max/m_min, with k_max the steepest of the curves and the chassis stiffness
    /// `chassis_stiffness` (which is also the slope of the preload ramp) [N/m]. The band
    /// damping is implicit and sets no limit. Half the limit, 1/ω_max, keeps a margin for the
    /// curves' breakpoints: the default train (K_s = 10⁸ N/m, 100 t) gets 15.8 ms.
    pub fn stable_step(&self, chassis_stiffness: f64) -> f64 {
        let stiffest = self.steepest_curve.max(chassis_stiffness);
        (self.lightest / (4.0 * stiffest)).sqrt()
    }

    /// The force law of coupler j.
    #[inline]
    pub fn curve(&self, j: usize) -> &ConnectionCurve {
        &self.connection_curves[self.connection_of[j] as usize]
    }
}

/// The train's dynamic state: displacement from the initial position and speed of each vehicle.
/// Coupler strokes are differences of displacements, so they keep full precision however far
/// the train runs.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainState {
    /// Displacement u_i along the track since t = 0 [m].
    pub displacement: Vec<f64>,
    /// Speed v_i [m/s], positive in the running direction.
    pub velocity: Vec<f64>,
}

/// Clone by hand for `clone_from`: the model backs this up at the start of every step, and the
/// derived `clone_from` would allocate new vectors each time instead of reusing the backup's.
impl Clone for TrainState {
    fn clone(&self) -> TrainState {
        TrainState {
            displacement: self.displacement.clone(),
            velocity: self.velocity.clone(),
        }
    }

    fn clone_from(&mut self, source: &TrainState) {
        self.displacement.clone_from(&source.displacement);
        self.velocity.clone_from(&source.velocity);
    }
}

impl TrainState {
    /// Every vehicle at speed `v0`, every coupler at the centre of its slack.
    pub fn uniform(vehicles: usize, v0: f64) -> TrainState {
        TrainState {
            displacement: vec![0.0; vehicles],
            velocity: vec![v0; vehicles],
        }
    }

    /// Relative displacement of coupler j, positive stretched [m].
    #[inline]
    pub fn stroke(&self, j: usize) -> f64 {
        self.displacement[j] - self.displacement[j + 1]
    }

    /// Rate of the relative displacement of coupler j [m/s].
    #[inline]
    pub fn stroke_rate(&self, j: usize) -> f64 {
        self.velocity[j] - self.velocity[j + 1]
    }
}
