//! Preconfigured FMUs packaged from the one SuspensionController binary
//! ([`fmi2_export::variant`]).
//!
//! SuspensionController.fmu starts passive, as the core's parameter set does: a master
//! chooses the law. The variant starts with a law, for importers that set no parameter
//! before they run an FMU, as the FMI Cross-Check does; any importer may set the same
//! values on SuspensionController.fmu instead.

use fmi2_export::description::ModelDescription;
use fmi2_export::variant::Variant;
use halfcar_core::Parameters;

/// Every variant, in the order of [`fmi2_export::Model::variant_guid`].
pub const VARIANTS: [Variant; 1] = [Variant {
    identifier: "SkyhookController",
    summary: "Variant SkyhookController: control.law = skyhook, an active force -c_sky*v_b \
              on each axle from the start",
    settings: &[("control.law", "skyhook")],
    model_description: include_str!("../../../modelDescription/SkyhookController.xml"),
}];

/// The parameter set `variant` starts from.
///
/// # Panics
/// If a setting is not a valid value of its key (a test checks every variant).
pub fn defaults(variant: &Variant) -> Parameters {
    Parameters::defaults_with(variant.settings)
        .unwrap_or_else(|e| panic!("variant {}: {e}", variant.identifier))
}

/// The interface of `variant`, as its modelDescription.xml is written from.
pub fn description(variant: &Variant) -> ModelDescription {
    crate::variables::model_description_of(variant.identifier, variant.summary, &defaults(variant))
}
