//! Tread brakes: shoe force from the brake cylinder pressure and the friction coefficient of the
//! high-friction composite shoe (MODEL.md §2). The holding at standstill (static friction that
//! never drives a vehicle backwards) is the solver's job: see `solver::apply_friction`.
//!
//! [`air`] is the train's air brake, which computes the BC pressures from the brake handles.

pub mod air;

use crate::config::BrakeRigging;

/// Total shoe force K = p·A_cyl·n_rig·η of one vehicle [N] at brake cylinder pressure `p` [Pa].
#[inline]
pub fn total_shoe_force(rigging: &BrakeRigging, p: f64) -> f64 {
    p * rigging.cylinder_area * rigging.rigging_ratio
}

/// The pressure-dependent factor of the shoe friction coefficient, 0.41·(K+200)/(4K+200), with
/// K the force per shoe in kN [E: Chinese traction-calculation practice].
#[inline]
pub fn shoe_force_factor(force_per_shoe: f64) -> f64 {
    let k = force_per_shoe * 1e-3;
    0.41 * (k + 200.0) / (4.0 * k + 200.0)
}

/// [`shoe_force_factor`] at the force per shoe of a total K on `shoes` shoes, with one division
/// (this runs for every vehicle at every communication step).
#[inline]
fn shoe_force_factor_of_total(total: f64, shoes: u32) -> f64 {
    let k = total * 1e-3;
    let n = f64::from(shoes.max(1));
    0.41 * (k + 200.0 * n) / (4.0 * k + 200.0 * n)
}

/// The speed-dependent factor (v+150)/(2v+150), v in km/h.
#[inline]
pub fn speed_factor(speed: f64) -> f64 {
    let v = speed.abs() * 3.6;
    (v + 150.0) / (2.0 * v + 150.0)
}

/// Friction coefficient φ_k of the composite shoe at a shoe force [N] and speed [m/s].
#[inline]
pub fn shoe_friction(force_per_shoe: f64, speed: f64) -> f64 {
    shoe_force_factor(force_per_shoe) * speed_factor(speed)
}

/// The brake of one vehicle during a communication step, in which the pressure is held:
/// `brake_force(v) = coefficient · speed_factor(v)`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct HeldBrake {
    /// φ_K·K [N]: the brake force at standstill, which is also the holding force.
    pub coefficient: f64,
}

impl HeldBrake {
    /// The brake at pressure `p` [Pa], the friction coefficient scaled by `friction_scale`.
    pub fn at_pressure(rigging: &BrakeRigging, p: f64, friction_scale: f64) -> HeldBrake {
        let k = total_shoe_force(rigging, p);
        if k <= 0.0 {
            return HeldBrake::default();
        }
        HeldBrake {
            coefficient: friction_scale * shoe_force_factor_of_total(k, rigging.shoes) * k,
        }
    }

    /// Brake force magnitude [N] at speed `v` [m/s].
    #[inline]
    pub fn force(&self, v: f64) -> f64 {
        self.coefficient * speed_factor(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const C80: BrakeRigging = BrakeRigging {
        cylinder_area: 0.0507,
        rigging_ratio: 7.3,
        shoes: 8,
    };

    #[test]
    fn c80_shoe_force_at_420_kpa_matches_the_spec() {
        // MODEL.md §2: at 420 kPa K ≈ 155 kN, braking ratio ≈ 0.16 for 100 t.
        let k = total_shoe_force(&C80, 420e3);
        assert!((k - 155.4e3).abs() < 0.5e3, "{k}");
        let ratio = k / (100e3 * 9.81);
        assert!((ratio - 0.16).abs() < 0.005, "{ratio}");
    }

    #[test]
    fn friction_coefficient_follows_the_formula() {
        // 19.4 kN per shoe at standstill: 0.41·219.4/277.6.
        let phi0 = shoe_friction(19.4e3, 0.0);
        assert!((phi0 - 0.41 * 219.4 / 277.6).abs() < 1e-12);
        // At 80 km/h the speed factor is 230/310.
        assert!((speed_factor(80.0 / 3.6) - 230.0 / 310.0).abs() < 1e-12);
        // The coefficient falls with speed and with shoe force.
        assert!(shoe_friction(19.4e3, 10.0) < phi0);
        assert!(shoe_friction(30e3, 0.0) < phi0);
        // Direction does not matter.
        assert_eq!(speed_factor(-5.0), speed_factor(5.0));
    }

    #[test]
    fn the_factor_of_a_total_is_the_factor_per_shoe() {
        for k in [1e3, 19.4e3 * 8.0, 155.4e3, 400e3] {
            let direct = shoe_force_factor(k / 8.0);
            let folded = shoe_force_factor_of_total(k, 8);
            assert!((direct - folded).abs() < 1e-15, "{direct} {folded}");
        }
    }

    #[test]
    fn released_brake_has_no_force() {
        assert_eq!(HeldBrake::at_pressure(&C80, 0.0, 1.0).force(3.0), 0.0);
        let b = HeldBrake::at_pressure(&C80, 420e3, 1.0);
        let k = total_shoe_force(&C80, 420e3);
        assert!((b.force(0.0) - shoe_friction(k / 8.0, 0.0) * k).abs() < 1e-6);
    }
}
