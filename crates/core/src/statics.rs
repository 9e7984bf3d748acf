//! Static equilibrium under gravity: axle loads, spring and tyre deflections, and where the
//! body settles relative to its unloaded position.

use std::fmt;

use crate::format::short_number;
use crate::params::{GRAVITY, Vehicle};

/// The static pitch past which the small-angle model is taken to fail: at 10° the tangent
/// and the angle differ by 1 %.
pub const SMALL_PITCH_LIMIT_RAD: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// The car at rest on a flat road. Deflections are positive in compression; displacements
/// are of the loaded car relative to the unloaded one (positive up, pitch nose-up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticEquilibrium {
    /// Share of the sprung weight on the front axle, m_v·g·l_t/(l_d + l_t), N.
    pub front_axle_load: f64,
    /// Share of the sprung weight on the rear axle, m_v·g·l_d/(l_d + l_t), N.
    pub rear_axle_load: f64,
    /// Front tyre load: front axle load plus the front unsprung weight, N.
    pub front_tire_load: f64,
    /// Rear tyre load: rear axle load plus the rear unsprung weight, N.
    pub rear_tire_load: f64,
    /// Front spring compression, m.
    pub front_spring_deflection: f64,
    /// Rear spring compression, m.
    pub rear_spring_deflection: f64,
    /// Front tyre compression, m.
    pub front_tire_deflection: f64,
    /// Rear tyre compression, m.
    pub rear_tire_deflection: f64,
    /// Body displacement at C from the unloaded position, m (negative: it sinks).
    pub body_bounce: f64,
    /// Body pitch from the unloaded position, rad, positive nose-up.
    pub body_pitch: f64,
    /// Front wheel displacement from the unloaded position, m.
    pub front_wheel_displacement: f64,
    /// Rear wheel displacement from the unloaded position, m.
    pub rear_wheel_displacement: f64,
}

impl StaticEquilibrium {
    /// Static equilibrium of `vehicle` under gravity [`GRAVITY`].
    pub fn new(vehicle: &Vehicle) -> Self {
        let wheelbase = vehicle.wheelbase();
        let weight = vehicle.body_mass * GRAVITY;
        // The body is a beam on two supports: moments about each axle give the loads.
        let front_axle_load = weight * vehicle.rear_distance / wheelbase;
        let rear_axle_load = weight * vehicle.front_distance / wheelbase;
        let front_tire_load = front_axle_load + vehicle.front_unsprung_mass * GRAVITY;
        let rear_tire_load = rear_axle_load + vehicle.rear_unsprung_mass * GRAVITY;
        let front_spring_deflection = front_axle_load / vehicle.front_spring_stiffness;
        let rear_spring_deflection = rear_axle_load / vehicle.rear_spring_stiffness;
        let front_tire_deflection = front_tire_load / vehicle.front_tire_stiffness;
        let rear_tire_deflection = rear_tire_load / vehicle.rear_tire_stiffness;
        let front_wheel_displacement = -front_tire_deflection;
        let rear_wheel_displacement = -rear_tire_deflection;
        let front_body = front_wheel_displacement - front_spring_deflection;
        let rear_body = rear_wheel_displacement - rear_spring_deflection;
        Self {
            front_axle_load,
            rear_axle_load,
            front_tire_load,
            rear_tire_load,
            front_spring_deflection,
            rear_spring_deflection,
            front_tire_deflection,
            rear_tire_deflection,
            body_bounce: (vehicle.rear_distance * front_body + vehicle.front_distance * rear_body)
                / wheelbase,
            body_pitch: (front_body - rear_body) / wheelbase,
            front_wheel_displacement,
            rear_wheel_displacement,
        }
    }
}

impl StaticEquilibrium {
    /// Where this equilibrium leaves the range of the linear model, if it does: a pitch past
    /// [`SMALL_PITCH_LIMIT_RAD`], or a spring or tyre compressed (or the body settled) by
    /// more than the wheelbase. Every parameter may lie within its own limits and the
    /// combination still give such a state (a tyre of 1 N/m under a car's weight), which
    /// the linear equations compute without complaint: the front ends warn with this.
    pub fn beyond_linear_range(&self, vehicle: &Vehicle) -> Option<BeyondLinearRange> {
        let wheelbase = vehicle.wheelbase();
        let pitch = (self.body_pitch.abs() > SMALL_PITCH_LIMIT_RAD).then_some(self.body_pitch);
        let lengths: Vec<(&'static str, f64)> = [
            ("front spring deflection", self.front_spring_deflection),
            ("rear spring deflection", self.rear_spring_deflection),
            ("front tyre deflection", self.front_tire_deflection),
            ("rear tyre deflection", self.rear_tire_deflection),
            ("body settling at C", self.body_bounce),
        ]
        .into_iter()
        .filter(|(_, length)| length.abs() > wheelbase)
        .collect();
        (pitch.is_some() || !lengths.is_empty()).then_some(BeyondLinearRange {
            pitch,
            lengths,
            wheelbase,
        })
    }
}

/// A static equilibrium the linear half car computes but no car reaches (see
/// [`StaticEquilibrium::beyond_linear_range`]). The model has no bump stops and no
/// geometry beyond small angles, so its results for such a car follow the equations and
/// describe nothing real.
#[derive(Debug, Clone, PartialEq)]
pub struct BeyondLinearRange {
    /// The pitch, rad, when past [`SMALL_PITCH_LIMIT_RAD`].
    pub pitch: Option<f64>,
    /// What moves further than the wheelbase, with its length, m.
    pub lengths: Vec<(&'static str, f64)>,
    /// The wheelbase, m.
    pub wheelbase: f64,
}

impl fmt::Display for BeyondLinearRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // A reading to `decimals` places while it is of a size a person reads (18.2 deg,
        // 3.20 m), in short form outside that (9.68565e6 m, 0.004 m).
        let reading = |x: f64, decimals: usize| {
            if (0.1..1e4).contains(&x.abs()) {
                format!("{x:.decimals$}")
            } else {
                short_number(x)
            }
        };
        let mut parts = Vec::new();
        if let Some(pitch) = self.pitch {
            parts.push(format!(
                "a pitch of {} deg, past the {} deg of the small-angle model",
                reading(pitch.to_degrees(), 1),
                SMALL_PITCH_LIMIT_RAD.to_degrees().round()
            ));
        }
        for (what, length) in &self.lengths {
            parts.push(format!(
                "a {what} of {} m, more than the {} m wheelbase",
                reading(*length, 2),
                short_number(self.wheelbase)
            ));
        }
        write!(
            f,
            "the car at rest leaves the range of the linear model ({}): its results follow \
             the equations but describe no real car; check the stiffnesses and masses",
            parts.join("; ")
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::HalfCarModel;
    use nalgebra::SVector;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs().max(1e-12)
    }

    #[test]
    fn deflections_are_axle_loads_over_stiffnesses() {
        let v = Vehicle::default();
        let s = StaticEquilibrium::new(&v);
        let front_load = 1500.0 * 9.81 * 1.68 / 2.84;
        assert!(close(s.front_axle_load, front_load));
        assert!(close(s.front_axle_load + s.rear_axle_load, 1500.0 * 9.81));
        assert!(close(s.front_spring_deflection, front_load / 30_000.0));
        assert!(close(
            s.front_tire_deflection,
            (front_load + 981.0) / 300_000.0
        ));
    }

    /// The default car is well inside the linear range; a tyre of 1 mN/m (within its own
    /// limits) sinks the front by thousands of kilometres and pitches the body past any
    /// angle, and soft rear springs alone pitch it past 10° and no further.
    #[test]
    fn a_car_at_rest_beyond_the_linear_model_is_named() {
        let default = Vehicle::default();
        assert_eq!(
            StaticEquilibrium::new(&default).beyond_linear_range(&default),
            None
        );

        let soft_tyre = Vehicle {
            front_tire_stiffness: 1e-3,
            ..Vehicle::default()
        };
        let s = StaticEquilibrium::new(&soft_tyre);
        let found = s.beyond_linear_range(&soft_tyre).expect("far beyond");
        // 8,704.6 N of axle load and 981 N of wheel on 1 mN/m: 9.686e6 m.
        let tyre = (1500.0 * 9.81 * 1.68 / 2.84 + 981.0) / 1e-3;
        assert!(close(found.lengths[0].1, tyre), "{found:?}");
        assert_eq!(found.lengths[0].0, "front tyre deflection");
        assert_eq!(found.lengths[1].0, "body settling at C");
        assert_eq!(found.pitch, Some(s.body_pitch));
        let message = found.to_string();
        assert!(
            message
                .contains("a front tyre deflection of 9.68565e6 m, more than the 2.84 m wheelbase"),
            "{message}"
        );
        assert!(
            message.contains("past the 10 deg of the small-angle model"),
            "{message}"
        );
        assert!(message.contains("a pitch of -1.95404e8 deg"), "{message}");

        // k_st = 5 kN/m: the rear spring takes 1.20 m, the front 0.29 m; the body pitches
        // by about 18.2° nose-up, and nothing is longer than the wheelbase.
        let soft_rear = Vehicle {
            rear_spring_stiffness: 5_000.0,
            ..Vehicle::default()
        };
        let s = StaticEquilibrium::new(&soft_rear);
        let found = s.beyond_linear_range(&soft_rear).expect("pitched");
        assert!(found.lengths.is_empty(), "{found:?}");
        let degrees = found.pitch.unwrap().to_degrees();
        assert!((18.0..18.5).contains(&degrees), "{degrees}");
        let message = found.to_string();
        assert!(
            message.contains(&format!("a pitch of {degrees:.1} deg,")),
            "{message}"
        );
        // Stiffer (k_st = 10 kN/m, about 6.1°) stays within the limit.
        let firmer = Vehicle {
            rear_spring_stiffness: 10_000.0,
            ..Vehicle::default()
        };
        assert_eq!(
            StaticEquilibrium::new(&firmer).beyond_linear_range(&firmer),
            None
        );
    }

    /// Independent path: solve K·q = gravity loads with the model's stiffness matrix.
    #[test]
    fn displacements_solve_the_stiffness_equations() {
        let v = Vehicle {
            front_distance: 1.3,
            rear_distance: 1.4,
            front_spring_stiffness: 25_000.0,
            rear_tire_stiffness: 260_000.0,
            ..Vehicle::default()
        };
        let s = StaticEquilibrium::new(&v);
        let model = HalfCarModel::passive(&v);
        let gravity_loads = -SVector::<f64, 4>::from([
            v.body_mass,
            0.0,
            v.front_unsprung_mass,
            v.rear_unsprung_mass,
        ]) * GRAVITY;
        let q = model.stiffness.lu().solve(&gravity_loads).unwrap();
        for (got, want) in [
            (s.body_bounce, q[0]),
            (s.body_pitch, q[1]),
            (s.front_wheel_displacement, q[2]),
            (s.rear_wheel_displacement, q[3]),
        ] {
            assert!(close(got, want), "{got} vs {want}");
        }
    }
}
