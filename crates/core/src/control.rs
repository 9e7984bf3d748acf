//! Active and semi-active suspension control (docs/model.md §8): the control laws, one
//! implementation that the core's stepper, the closed-loop model and the
//! SuspensionController FMU all call.
//!
//! Per axle, v_b is the body's vertical velocity at the strut, v_w the wheel's and
//! v_r = v_b − v_w the rate of suspension extension. A law asks for a force F* (positive
//! extends the strut: up on the body, down on the wheel):
//! - passive: F* = 0;
//! - skyhook (Karnopp): F* = −c_sky·v_b;
//! - groundhook: F* = +c_gnd·v_w;
//! - hybrid: F* = −c_sky·v_b + c_gnd·v_w.
//!
//! An active actuator delivers F = F*: linear velocity feedback, so the closed loop is an
//! LTI system. A semi-active damper can only resist the relative motion: F = −c·v_r with
//! c = clamp(−F*/v_r, c_min, c_max) where v_r ≠ 0 and F = 0 where v_r = 0. With the
//! passive law there is no controller and F = 0, semi-active or not.

use std::fmt;

/// Which law the controller follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ControlLaw {
    /// No control force.
    Passive,
    /// A damper from the body to an inertial "sky": F* = −c_sky·v_b.
    Skyhook,
    /// A damper from the wheel to the ground: F* = +c_gnd·v_w.
    Groundhook,
    /// Both: F* = −c_sky·v_b + c_gnd·v_w.
    Hybrid,
}

impl ControlLaw {
    /// Every law, in the order of the vocabulary (and of the FMI enumeration, 1-based).
    pub const ALL: [ControlLaw; 4] = [
        ControlLaw::Passive,
        ControlLaw::Skyhook,
        ControlLaw::Groundhook,
        ControlLaw::Hybrid,
    ];

    /// The key used in files, on the command line and in the UI.
    pub fn key(self) -> &'static str {
        match self {
            ControlLaw::Passive => "passive",
            ControlLaw::Skyhook => "skyhook",
            ControlLaw::Groundhook => "groundhook",
            ControlLaw::Hybrid => "hybrid",
        }
    }

    /// The law with this key (case-insensitive).
    pub fn from_key(key: &str) -> Option<ControlLaw> {
        ControlLaw::ALL
            .into_iter()
            .find(|l| l.key().eq_ignore_ascii_case(key))
    }
}

impl fmt::Display for ControlLaw {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

/// The controller of both axles (the same law front and rear).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// The law.
    pub law: ControlLaw,
    /// Whether the actuator is a controllable damper (true) or a force actuator (false).
    pub semi_active: bool,
    /// Skyhook damping c_sky, N·s/m.
    pub skyhook_damping: f64,
    /// Groundhook damping c_gnd, N·s/m.
    pub groundhook_damping: f64,
    /// Smallest damping of the semi-active damper c_min, N·s/m.
    pub min_damping: f64,
    /// Largest damping of the semi-active damper c_max, N·s/m.
    pub max_damping: f64,
}

impl Default for Control {
    fn default() -> Self {
        Self {
            law: ControlLaw::Passive,
            semi_active: false,
            skyhook_damping: 2500.0,
            groundhook_damping: 1000.0,
            min_damping: 100.0,
            max_damping: 5000.0,
        }
    }
}

/// The velocities one axle's controller reads, m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleVelocities {
    /// Body vertical velocity at the strut, v_b.
    pub body: f64,
    /// Wheel vertical velocity, v_w.
    pub wheel: f64,
}

impl Control {
    /// The passive car: no controller.
    pub fn passive() -> Self {
        Self::default()
    }

    /// Whether the loop is linear: no controller, or an active one. A semi-active damper
    /// (with a law other than passive) makes the car nonlinear: time domain only.
    pub fn is_linear(&self) -> bool {
        self.law == ControlLaw::Passive || !self.semi_active
    }

    /// Whether a semi-active damper is in the loop (the nonlinear case).
    pub fn is_semi_active(&self) -> bool {
        !self.is_linear()
    }

    /// (c_sky, c_gnd) as the law uses them: zero for the terms the law does not have.
    pub fn gains(&self) -> (f64, f64) {
        match self.law {
            ControlLaw::Passive => (0.0, 0.0),
            ControlLaw::Skyhook => (self.skyhook_damping, 0.0),
            ControlLaw::Groundhook => (0.0, self.groundhook_damping),
            ControlLaw::Hybrid => (self.skyhook_damping, self.groundhook_damping),
        }
    }

    /// The force F* the law asks for, N.
    pub fn demand(&self, v: AxleVelocities) -> f64 {
        let (sky, ground) = self.gains();
        -sky * v.body + ground * v.wheel
    }

    /// The force the actuator applies, N: F* when active, the clamped damper force when
    /// semi-active, 0 with the passive law.
    pub fn force(&self, v: AxleVelocities) -> f64 {
        if self.law == ControlLaw::Passive {
            return 0.0;
        }
        let demand = self.demand(v);
        if self.semi_active {
            semi_active_force(demand, v.body - v.wheel, self.min_damping, self.max_damping)
        } else {
            demand
        }
    }

    /// ∂F/∂(v_b, v_w) of [`Control::force`] at `v`: the gains of the law when the loop is
    /// linear; for a semi-active damper the slope of the linear piece the force lies on (the
    /// demand itself where the damping is within its limits, −c·v_r at c_min or c_max). At
    /// a kink (a limit reached exactly, or the damper at rest, v_r = 0) it is the slope of
    /// one of the pieces that meet there: the demand's where it is one of them, else
    /// c_min's.
    pub fn force_gradient(&self, v: AxleVelocities) -> (f64, f64) {
        let (sky, ground) = self.gains();
        if self.is_linear() {
            return (-sky, ground);
        }
        let force = self.force(v);
        let relative = v.body - v.wheel;
        let pieces = [
            (self.demand(v), (-sky, ground)),
            (
                -self.min_damping * relative,
                (-self.min_damping, self.min_damping),
            ),
            (
                -self.max_damping * relative,
                (-self.max_damping, self.max_damping),
            ),
        ];
        let mut best = pieces[0];
        for piece in &pieces[1..] {
            if (piece.0 - force).abs() < (best.0 - force).abs() {
                best = *piece;
            }
        }
        best.1
    }
}

/// The force of a controllable damper that tries to deliver `demand` at the rate of
/// extension `relative_velocity`: F = −c·v_r with c = clamp(−F*/v_r, c_min, c_max); 0 when
/// v_r = 0 (a damper at rest exerts no force).
pub fn semi_active_force(
    demand: f64,
    relative_velocity: f64,
    min_damping: f64,
    max_damping: f64,
) -> f64 {
    if relative_velocity == 0.0 {
        return 0.0;
    }
    let wanted = -demand / relative_velocity;
    -wanted.clamp(min_damping, max_damping) * relative_velocity
}

#[cfg(test)]
mod tests {
    use super::*;

    fn skyhook(semi_active: bool) -> Control {
        Control {
            law: ControlLaw::Skyhook,
            semi_active,
            ..Control::default()
        }
    }

    #[test]
    fn laws_ask_for_the_forces_of_their_definitions() {
        let v = AxleVelocities {
            body: 0.2,
            wheel: -0.5,
        };
        let mut c = Control::default();
        assert_eq!(c.force(v), 0.0);
        c.law = ControlLaw::Skyhook;
        assert_eq!(c.demand(v), -2500.0 * 0.2);
        c.law = ControlLaw::Groundhook;
        assert_eq!(c.demand(v), 1000.0 * -0.5);
        c.law = ControlLaw::Hybrid;
        assert_eq!(c.demand(v), -2500.0 * 0.2 + 1000.0 * -0.5);
        assert_eq!(c.force(v), c.demand(v));
    }

    #[test]
    fn a_damper_at_rest_exerts_no_force() {
        assert_eq!(semi_active_force(-800.0, 0.0, 100.0, 5000.0), 0.0);
        assert_eq!(semi_active_force(0.0, 0.0, 100.0, 5000.0), 0.0);
        let v = AxleVelocities {
            body: 0.3,
            wheel: 0.3,
        };
        assert_eq!(skyhook(true).force(v), 0.0);
    }

    #[test]
    fn a_damper_only_resists_the_relative_motion() {
        // Extending (v_r > 0) the damper can only pull (F < 0); compressing, only push.
        for (demand, v_r) in [
            (500.0, 0.1),
            (-500.0, 0.1),
            (500.0, -0.1),
            (-500.0, -0.1),
            (0.0, 0.2),
        ] {
            let f = semi_active_force(demand, v_r, 100.0, 5000.0);
            assert!(f * v_r < 0.0, "F = {f} at v_r = {v_r}");
        }
    }

    #[test]
    fn the_damping_is_clamped_at_its_limits() {
        // Within the limits the damper delivers the demand exactly.
        assert_eq!(semi_active_force(-200.0, 0.1, 100.0, 5000.0), -200.0);
        // Demand of the wrong sign (it would need a push while extending): c_min.
        assert_eq!(semi_active_force(300.0, 0.1, 100.0, 5000.0), -100.0 * 0.1);
        // Demand beyond c_max·|v_r|: c_max.
        assert_eq!(semi_active_force(-900.0, 0.1, 100.0, 5000.0), -5000.0 * 0.1);
        // At exactly c_min and c_max the demand passes.
        assert_eq!(semi_active_force(-10.0, 0.1, 100.0, 5000.0), -10.0);
        assert_eq!(semi_active_force(-500.0, 0.1, 100.0, 5000.0), -500.0);
        // c_min = c_max: a plain damper.
        assert_eq!(semi_active_force(-1.0, -0.2, 700.0, 700.0), 700.0 * 0.2);
    }

    #[test]
    fn only_a_semi_active_controller_is_nonlinear() {
        assert!(Control::default().is_linear());
        assert!(
            Control {
                semi_active: true,
                ..Control::default()
            }
            .is_linear()
        );
        assert!(skyhook(false).is_linear());
        assert!(skyhook(true).is_semi_active());
    }

    #[test]
    fn keys_round_trip() {
        for law in ControlLaw::ALL {
            assert_eq!(ControlLaw::from_key(law.key()), Some(law));
        }
        assert_eq!(ControlLaw::from_key("SkyHook"), Some(ControlLaw::Skyhook));
        assert_eq!(ControlLaw::from_key("lqr"), None);
    }

    /// Away from the kinks the gradient is the force's own slope: central differences of
    /// `force` over a grid of velocities, for every law, active and semi-active.
    #[test]
    fn the_force_gradient_is_the_slope_of_the_force() {
        let h = 1e-7;
        for law in ControlLaw::ALL {
            for semi_active in [false, true] {
                let control = Control {
                    law,
                    semi_active,
                    ..Control::default()
                };
                for body in [-0.7, -0.2, -0.013, 0.04, 0.3, 0.9] {
                    for wheel in [-0.8, -0.05, 0.021, 0.25, 1.1] {
                        let v = AxleVelocities { body, wheel };
                        let at = |body, wheel| control.force(AxleVelocities { body, wheel });
                        let d_body = (at(body + h, wheel) - at(body - h, wheel)) / (2.0 * h);
                        let d_wheel = (at(body, wheel + h) - at(body, wheel - h)) / (2.0 * h);
                        let (g_body, g_wheel) = control.force_gradient(v);
                        for (numeric, analytic) in [(d_body, g_body), (d_wheel, g_wheel)] {
                            assert!(
                                (numeric - analytic).abs() < 1e-5 * (1.0 + analytic.abs()),
                                "{law} semi-active {semi_active} at {v:?}: \
                                 {analytic} vs {numeric}"
                            );
                        }
                    }
                }
            }
        }
    }

    /// On the clamped pieces the slopes are the limit dampings', and at the kinks the
    /// pieces named by the documentation.
    #[test]
    fn clamped_pieces_and_kinks_take_their_documented_slopes() {
        let control = skyhook(true);
        let v = |body, wheel| AxleVelocities { body, wheel };
        assert_eq!(control.force_gradient(v(0.01, -0.99)), (-100.0, 100.0));
        assert_eq!(control.force_gradient(v(0.2, 0.15)), (-5000.0, 5000.0));
        assert_eq!(control.force_gradient(v(-0.1, 0.0)), (-2500.0, 0.0));
        assert_eq!(control.force_gradient(v(0.3, 0.3)), (-100.0, 100.0));
        assert_eq!(control.force_gradient(v(0.0, 0.0)), (-2500.0, 0.0));
    }
}
