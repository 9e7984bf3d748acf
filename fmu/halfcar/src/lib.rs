//! # halfcar-fmu
//!
//! HalfCar.fmu: the half-car model of `halfcar-core` behind the FMI 2.0 C API, for
//! co-simulation and model exchange, through the generic layer `fmi2-export`.
//!
//! This crate only binds: [`variables`] builds the variable table from the core's
//! vocabulary (the table `modelDescription.xml` is written from), [`halfcar`] computes with
//! the core, and `export_fmi2!` exports the 44 functions. The GUID is the one of the
//! committed `modelDescription/HalfCar.xml`, compiled in; a test fails when that
//! file is stale.

pub mod documentation;
pub mod halfcar;
pub mod variables;
pub mod variants;

pub use halfcar::HalfCar;

/// What the library ships with: the committed `modelDescription.xml` of HalfCar.fmu and
/// the variants packaged from the same binary.
pub const PACKAGE: fmi2_export::variant::Package = fmi2_export::variant::Package {
    model_description: include_str!("../../../modelDescription/HalfCar.xml"),
    variants: &variants::VARIANTS,
};

/// The GUID of HalfCar.fmu's committed description, which fmi2Instantiate requires.
pub fn guid() -> &'static str {
    PACKAGE.guid()
}

fmi2_export::export_fmi2!(crate::HalfCar);

pub use fmi2_exports::*;
