//! What the C-ABI tests of the layer share: the builders of the toy models' variables.

use fmi2_export::description::{Causality, Initial, ScalarVariable, Variability, VariableType};

/// A Real variable type with no unit and no bounds.
pub fn real(start: Option<f64>, derivative: Option<u32>) -> VariableType {
    VariableType::Real {
        declared_type: None,
        unit: None,
        display_unit: None,
        start,
        min: None,
        max: None,
        derivative,
    }
}

/// A scalar variable without a description.
pub fn variable(
    name: &str,
    vr: u32,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    kind: VariableType,
) -> ScalarVariable {
    ScalarVariable {
        name: name.into(),
        value_reference: vr,
        description: String::new(),
        causality,
        variability,
        initial,
        kind,
    }
}
