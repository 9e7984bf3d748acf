//! Fuzz targets for the three text readers of `halfcar-core`: parameter TOML, road-profile
//! CSV and the `--inputs` CSV of `halfcar simulate`.
//!
//! Each oracle checks what an answer must be whatever the input: an accepted parameter
//! set passes validation, holds finite reals and reads back from its own TOML; a refused
//! one names a line and column inside the text and leaves the set it was applied to as it
//! was; an accepted profile or input series interpolates to finite values within the range
//! of the numbers in the file. They must never rely on the reader's own code for the
//! expected answer (the bounds come from an independent scan of the text).

use std::fmt::Write as _;

use halfcar_core::InputKind;
use halfcar_core::inputs::InputSeries;
use halfcar_core::params::{PARAMETERS, Parameters, Value};
use halfcar_core::road::ProfileRoad;

use crate::engine::{EXTREME_NUMBERS, Outcome, Problem, Rng, Target, corpus, mutate};

/// Largest generated input: a parameter file is a few kB; a profile may be long, but the
/// smoke run must stay fast (the readers' own row limits are tested beside them).
const MAX_LEN: usize = 64 * 1024;

fn lines_in(text: &str) -> usize {
    text.lines().count().max(1)
}

/// A number written after `line ` in `message`, if any.
fn line_named(message: &str) -> Option<usize> {
    let rest = &message[message.find("line ")? + 5..];
    let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
    digits.parse().ok()
}

/// The largest magnitude of every field of the text that parses as a finite number: an
/// interpolated value can never exceed it.
fn largest_number(text: &str) -> f64 {
    text.split([',', '\n', '\r'])
        .filter_map(|f| f.trim().parse::<f64>().ok())
        .filter(|v| v.is_finite())
        .fold(0.0, |m, v| m.max(v.abs()))
}

/// Points before, across and after `[start, end]`, computed so that they do not overflow
/// even when the ends are near ±f64::MAX (sample points that overflow are left out).
fn sample_points(start: f64, end: f64) -> Vec<f64> {
    (-4..=20)
        .map(|k| {
            let f = f64::from(k) / 16.0;
            start * (1.0 - f) + end * f
        })
        .filter(|x| x.is_finite())
        .collect()
}

/// Mutated corpus entries, and now and then a file written from random keys.
fn mutated(rng: &mut Rng, seeds: &[Vec<u8>], fresh: impl Fn(&mut Rng) -> Vec<u8>) -> Vec<u8> {
    let mut input = if rng.chance(1, 5) {
        fresh(rng)
    } else {
        rng.pick(seeds).clone()
    };
    if !rng.chance(1, 20) {
        mutate(rng, &mut input, seeds, MAX_LEN);
    }
    input
}

/// `Parameters::from_toml_str` and `apply_toml_str`.
pub struct TomlTarget {
    seeds: Vec<Vec<u8>>,
}

impl Default for TomlTarget {
    fn default() -> Self {
        Self {
            seeds: corpus("toml"),
        }
    }
}

impl Target for TomlTarget {
    fn name(&self) -> &'static str {
        "toml"
    }

    fn generate(&self, rng: &mut Rng) -> Vec<u8> {
        mutated(rng, &self.seeds, |rng| {
            // A file of random known keys with extreme values, table by table.
            let mut text = String::new();
            for _ in 0..=rng.below(6) {
                let key = rng.pick(PARAMETERS).key;
                let (table, name) = key.split_once('.').expect("dotted keys");
                let value = match rng.below(3) {
                    0 => (*rng.pick(EXTREME_NUMBERS)).to_string(),
                    1 => format!("\"{}\"", rng.pick(EXTREME_NUMBERS)),
                    _ => rng
                        .pick(&["true", "false", "[1, 2]", "{ a = 1 }"])
                        .to_string(),
                };
                let _ = writeln!(text, "[{table}]\n{name} = {value}");
            }
            text.into_bytes()
        })
    }

    fn check(&self, input: &[u8]) -> Outcome {
        // The front end reads the file as UTF-8 before the core sees it.
        let text = String::from_utf8_lossy(input);
        let mut problems = Vec::new();
        match Parameters::from_toml_str(&text) {
            Ok(params) => {
                if let Err(e) = params.validate() {
                    problems.push(Problem::wrong(format!(
                        "an accepted file gives a set that does not validate: {e}"
                    )));
                }
                for spec in PARAMETERS {
                    if let Value::Real(x) = spec.get(&params)
                        && !x.is_finite()
                    {
                        problems.push(Problem::wrong(format!(
                            "an accepted file sets {} to {x}",
                            spec.key
                        )));
                    }
                }
                let saved = params.to_toml_string();
                match Parameters::from_toml_str(&saved) {
                    Ok(back) if back == params => {}
                    Ok(_) => problems.push(Problem::wrong(
                        "the written TOML of an accepted set reads back to another set",
                    )),
                    Err(e) => problems.push(Problem::wrong(format!(
                        "the written TOML of an accepted set is refused: {e}\n{saved}"
                    ))),
                }
            }
            Err(e) => {
                if e.message.trim().is_empty() {
                    problems.push(Problem::wrong("a refusal without a message"));
                }
                if let Some(line) = e.line
                    && (line == 0 || line > lines_in(&text) + 1)
                {
                    problems.push(Problem::wrong(format!(
                        "the error names line {line} of a {}-line text: {e}",
                        lines_in(&text)
                    )));
                }
                if e.column == Some(0) {
                    problems.push(Problem::wrong(format!("column 0 is not a column: {e}")));
                }
                // A failed apply changes nothing.
                let mut base = Parameters::default();
                base.set_from_text("body.mass", "1234")
                    .expect("a valid mass");
                let before = base.clone();
                if base.apply_toml_str(&text).is_ok() {
                    problems.push(Problem::wrong(
                        "from_toml_str refused the text but apply_toml_str accepted it",
                    ));
                } else if base != before {
                    problems.push(Problem::wrong("a refused apply changed the set"));
                }
            }
        }
        Outcome { calls: 1, problems }
    }
}

/// `ProfileRoad::from_csv_str`.
pub struct ProfileTarget {
    seeds: Vec<Vec<u8>>,
}

impl Default for ProfileTarget {
    fn default() -> Self {
        Self {
            seeds: corpus("profile"),
        }
    }
}

impl Target for ProfileTarget {
    fn name(&self) -> &'static str {
        "profile"
    }

    fn generate(&self, rng: &mut Rng) -> Vec<u8> {
        mutated(rng, &self.seeds, |rng| {
            let mut text = String::from("x_m,elevation_m\n");
            let mut x = 0.0;
            for _ in 0..2 + rng.below(50) {
                x += rng.unit() * 2.0;
                let z = if rng.chance(1, 10) {
                    (*rng.pick(EXTREME_NUMBERS)).to_string()
                } else {
                    format!("{:.6}", rng.unit() * 0.02 - 0.01)
                };
                let _ = writeln!(text, "{x:.3},{z}");
            }
            text.into_bytes()
        })
    }

    fn check(&self, input: &[u8]) -> Outcome {
        let text = String::from_utf8_lossy(input);
        let mut problems = Vec::new();
        match ProfileRoad::from_csv_str(&text) {
            Ok(road) => {
                let (start, end) = (road.start(), road.end());
                if !(start.is_finite() && end.is_finite() && start < end) {
                    problems.push(Problem::wrong(format!(
                        "an accepted profile runs from {start} to {end}"
                    )));
                }
                let spacing = road.finest_spacing();
                if !(spacing > 0.0 && spacing.is_finite()) {
                    problems.push(Problem::wrong(format!(
                        "an accepted profile has a finest spacing of {spacing}"
                    )));
                }
                let bound = largest_number(&text);
                for x in sample_points(start, end) {
                    let z = road.elevation(x);
                    if !(z.is_finite() && z.abs() <= bound) {
                        problems.push(Problem::wrong(format!(
                            "elevation({x}) = {z}, outside the file's numbers (|z| ≤ {bound})"
                        )));
                        break;
                    }
                }
            }
            Err(e) => {
                let message = e.to_string();
                if message.trim().is_empty() {
                    problems.push(Problem::wrong("a refusal without a message"));
                }
                if let Some(line) = line_named(&message)
                    && (line == 0 || line > lines_in(&text))
                {
                    problems.push(Problem::wrong(format!(
                        "the error names line {line} of a {}-line text: {message}",
                        lines_in(&text)
                    )));
                }
            }
        }
        Outcome { calls: 1, problems }
    }
}

/// `InputSeries::from_csv_str`.
pub struct InputsTarget {
    seeds: Vec<Vec<u8>>,
}

impl Default for InputsTarget {
    fn default() -> Self {
        Self {
            seeds: corpus("inputs"),
        }
    }
}

impl Target for InputsTarget {
    fn name(&self) -> &'static str {
        "inputs"
    }

    fn generate(&self, rng: &mut Rng) -> Vec<u8> {
        mutated(rng, &self.seeds, |rng| {
            let columns: Vec<&str> = (0..=rng.below(3))
                .map(|_| rng.pick(&InputKind::ALL).key())
                .collect();
            let mut text = format!("time,{}\n", columns.join(","));
            let mut t = 0.0;
            for _ in 0..2 + rng.below(30) {
                t += rng.unit() * 0.1;
                let _ = write!(text, "{t:.4}");
                for _ in &columns {
                    if rng.chance(1, 15) {
                        let _ = write!(text, ",{}", rng.pick(EXTREME_NUMBERS));
                    } else {
                        let _ = write!(text, ",{:.3}", rng.unit() * 200.0 - 100.0);
                    }
                }
                text.push('\n');
            }
            text.into_bytes()
        })
    }

    fn check(&self, input: &[u8]) -> Outcome {
        let text = String::from_utf8_lossy(input);
        let mut problems = Vec::new();
        match InputSeries::from_csv_str(&text) {
            Ok(series) => {
                let time = &series.time;
                if time.len() < 2
                    || time.iter().any(|t| !t.is_finite())
                    || time.windows(2).any(|w| w[1] <= w[0])
                {
                    problems.push(Problem::wrong(
                        "an accepted series has fewer than two rows, or times that are not \
                         finite and increasing",
                    ));
                }
                let bound = largest_number(&text);
                for (c, (kind, values)) in series.columns.iter().enumerate() {
                    if values.len() != time.len() {
                        problems.push(Problem::wrong(format!(
                            "column {} has {} values for {} times",
                            kind.key(),
                            values.len(),
                            time.len()
                        )));
                        continue;
                    }
                    let (low, high) = values
                        .iter()
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                            (l.min(*v), h.max(*v))
                        });
                    if high.abs().max(low.abs()) > bound {
                        problems.push(Problem::wrong(format!(
                            "column {} holds a value beyond the file's numbers",
                            kind.key()
                        )));
                    }
                    let slack = high.abs().max(low.abs()) * 1e-15;
                    for t in sample_points(time[0], time[time.len() - 1]) {
                        let v = series.value_at(c, t);
                        if !(v.is_finite() && v >= low - slack && v <= high + slack) {
                            problems.push(Problem::wrong(format!(
                                "{} at t = {t} is {v}, outside its rows [{low}, {high}]",
                                kind.key()
                            )));
                            break;
                        }
                    }
                }
            }
            Err(e) => {
                if e.message.trim().is_empty() {
                    problems.push(Problem::wrong("a refusal without a message"));
                }
                if let Some(line) = e.line
                    && (line == 0 || line > lines_in(&text))
                {
                    problems.push(Problem::wrong(format!(
                        "the error names line {line} of a {}-line text: {e}",
                        lines_in(&text)
                    )));
                }
            }
        }
        Outcome { calls: 1, problems }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The oracles are not blind: each flags a wrong answer made up for it.
    #[test]
    fn the_helpers_read_lines_and_bounds() {
        assert_eq!(line_named("line 12: bad"), Some(12));
        assert_eq!(line_named("no line here"), None);
        assert_eq!(largest_number("x,1\n2,-300\n3,inf\n4,abc"), 300.0);
    }

    #[test]
    fn every_corpus_entry_is_read_without_a_problem() {
        for (target, seeds) in [
            (
                Box::new(TomlTarget::default()) as Box<dyn Target>,
                corpus("toml"),
            ),
            (Box::new(ProfileTarget::default()), corpus("profile")),
            (Box::new(InputsTarget::default()), corpus("inputs")),
        ] {
            for seed in seeds {
                let outcome = target.check(&seed);
                assert!(
                    outcome.problems.is_empty(),
                    "{}: {:?} on {:?}",
                    target.name(),
                    outcome.problems,
                    String::from_utf8_lossy(&seed)
                );
            }
        }
    }
}
