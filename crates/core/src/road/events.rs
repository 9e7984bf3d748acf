//! Discrete road events on an otherwise flat road: a bump, a pothole, a step.

use std::f64::consts::PI;

use crate::params::{EventShape, RoadParameters, RoadSource};

/// What the event is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// Rises by the height and comes back down over the length.
    Bump,
    /// Falls by the height and comes back up over the length.
    Pothole,
    /// Rises by the height over the length and stays there.
    Step,
}

/// One event on a flat road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventRoad {
    /// What it is.
    pub kind: EventKind,
    /// Bump height, pothole depth or step rise, m.
    pub height: f64,
    /// Length of the bump or pothole, or of the rise of the step, m.
    pub length: f64,
    /// Where the event starts, m.
    pub position: f64,
    /// Profile shape of a bump or pothole (a step always rises as a half cosine).
    pub shape: EventShape,
}

impl EventRoad {
    /// The event `params` describe (source bump, pothole or step).
    pub fn from_parameters(params: &RoadParameters) -> Self {
        let kind = match params.source {
            RoadSource::Pothole => EventKind::Pothole,
            RoadSource::Step => EventKind::Step,
            _ => EventKind::Bump,
        };
        Self {
            kind,
            height: params.event_height,
            length: params.event_length,
            position: params.event_position,
            shape: params.event_shape,
        }
    }

    /// Elevation at distance `x`, m.
    pub fn elevation(&self, x: f64) -> f64 {
        let s = (x - self.position) / self.length;
        match self.kind {
            EventKind::Step => {
                if s <= 0.0 {
                    0.0
                } else if s >= 1.0 {
                    self.height
                } else {
                    self.height * (1.0 - (PI * s).cos()) / 2.0
                }
            }
            EventKind::Bump | EventKind::Pothole => {
                if !(0.0..=1.0).contains(&s) {
                    return 0.0;
                }
                let unit = match self.shape {
                    EventShape::HalfSine => (PI * s).sin(),
                    EventShape::Cosine => (1.0 - (2.0 * PI * s).cos()) / 2.0,
                };
                let sign = if self.kind == EventKind::Pothole {
                    -1.0
                } else {
                    1.0
                };
                sign * self.height * unit
            }
        }
    }

    /// Distance that shows the event and the car settling after it: from the start of the
    /// road to 20 m past the event's end, m.
    pub fn natural_length(&self) -> f64 {
        self.position + self.length + 20.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn event(kind: EventKind, shape: EventShape) -> EventRoad {
        EventRoad {
            kind,
            height: 0.05,
            length: 0.5,
            position: 2.0,
            shape,
        }
    }

    #[test]
    fn shapes_reach_their_height_at_the_middle_and_vanish_outside() {
        for shape in EventShape::ALL {
            let bump = event(EventKind::Bump, shape);
            assert!((bump.elevation(2.25) - 0.05).abs() < 1e-15);
            assert_eq!(bump.elevation(1.99), 0.0);
            assert_eq!(bump.elevation(2.51), 0.0);
            let hole = event(EventKind::Pothole, shape);
            assert!((hole.elevation(2.25) + 0.05).abs() < 1e-15);
        }
        let step = event(EventKind::Step, EventShape::Cosine);
        assert_eq!(step.elevation(0.0), 0.0);
        assert!((step.elevation(2.25) - 0.025).abs() < 1e-15);
        assert_eq!(step.elevation(30.0), 0.05);
    }
}
