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

/// The committed `modelDescription.xml`, as packaged into HalfCar.fmu.
pub const MODEL_DESCRIPTION: &str = include_str!("../../../modelDescription/HalfCar.xml");

/// The GUID of [`MODEL_DESCRIPTION`], which fmi2Instantiate requires.
pub fn guid() -> &'static str {
    fmi2_export::description::guid_of(MODEL_DESCRIPTION).unwrap_or("")
}

fmi2_export::export_fmi2!(crate::HalfCar);

pub use fmi2_exports::*;
