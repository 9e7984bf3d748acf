//! Reading what the core must not read itself: parameter files and profile files.

use std::fs;
use std::path::{Path, PathBuf};

use halfcar_core::Parameters;
use halfcar_core::params::RoadSource;
use halfcar_core::road::ProfileRoad;

use crate::cli::ParameterArgs;

/// Builds the parameter set: defaults, then the file, then each assignment.
///
/// A relative `road.profileFile` given in a parameter file is taken relative to that file.
pub fn parameters(args: &ParameterArgs) -> Result<Parameters, String> {
    let mut params = Parameters::default();
    if let Some(path) = &args.params {
        params = parameters_from_file(path)?;
    }
    for assignment in &args.assignments {
        params
            .apply_assignment(assignment)
            .map_err(|e| format!("--set {assignment}: {e}"))?;
    }
    Ok(params)
}

/// Reads a TOML parameter file on top of the defaults.
pub fn parameters_from_file(path: &Path) -> Result<Parameters, String> {
    let text = fs::read_to_string(path)
        .map_err(|e| format!("cannot read parameter file {}: {e}", path.display()))?;
    let mut params =
        Parameters::from_toml_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let profile = PathBuf::from(&params.road.profile_file);
    if let Some(folder) = path.parent()
        && !params.road.profile_file.is_empty()
        && profile.is_relative()
    {
        params.road.profile_file = folder.join(profile).to_string_lossy().into_owned();
    }
    Ok(params)
}

/// The samples of `road.profileFile` when the road source is a profile.
pub fn profile(params: &Parameters) -> Result<Option<ProfileRoad>, String> {
    if params.road.source != RoadSource::Profile {
        return Ok(None);
    }
    let file = &params.road.profile_file;
    if file.is_empty() {
        return Err(
            "road.source = profile needs road.profileFile: a CSV file with columns x_m,elevation_m"
                .into(),
        );
    }
    let text = fs::read_to_string(file)
        .map_err(|e| format!("cannot read road.profileFile {file}: {e}"))?;
    ProfileRoad::from_csv_str(&text)
        .map(Some)
        .map_err(|e| format!("road.profileFile {file}: {e}"))
}
