//! One varied key of a design study: `KEY=FROM:TO:N` (linear), `KEY=log:FROM:TO:N`
//! (geometric) or `KEY=V1,V2,…` (values as the vocabulary reads text, so words and
//! booleans vary too), parsed from text into the list of values it stands for.
//!
//! Only the form of the text is checked here (a known key, numbers where numbers belong,
//! a count of at least 1, a geometric range on positive numbers). Whether each value keeps
//! the key's rule is the vocabulary's question, asked per design: a value that breaks it
//! makes that design a row with its error, not a refused study.

use std::fmt;

use crate::params::{ParameterError, Rule, spec};

/// Most values one key may take: a million per key already makes a study of hours.
pub const MAX_VALUES_PER_KEY: usize = 1_000_000;

/// One value of a varied key, as it will be given to the vocabulary.
#[derive(Debug, Clone, PartialEq)]
pub enum Level {
    /// A number of a range, set as a real (SI units).
    Number(f64),
    /// One item of a list, set as text is set (`--set KEY=TEXT`).
    Text(String),
}

impl fmt::Display for Level {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Level::Number(x) => write!(f, "{x}"),
            Level::Text(t) => f.write_str(t),
        }
    }
}

/// How the values of a varied key were given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spacing {
    /// `FROM:TO:N`, equal steps.
    Linear,
    /// `log:FROM:TO:N`, equal ratios.
    Geometric,
    /// `V1,V2,…`, the values as listed.
    List,
}

/// A varied key and its values, in the order the designs take them.
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// The parameter key, e.g. `front.damping`.
    pub key: &'static str,
    /// How the values were given.
    pub spacing: Spacing,
    /// The values, at least one.
    pub levels: Vec<Level>,
}

/// Why a `--vary` text was refused. Every message names the key (or the text, when it has
/// no key) and says what is allowed.
#[derive(Debug, Clone, PartialEq)]
pub enum VaryError {
    /// No `=` between key and values.
    NotAnAssignment(String),
    /// The key is not a parameter.
    UnknownKey(ParameterError),
    /// A range `FROM:TO:N` without exactly three parts.
    RangeShape {
        /// The key.
        key: &'static str,
        /// The values as given.
        text: String,
    },
    /// FROM or TO is not a finite number.
    NotANumber {
        /// The key.
        key: &'static str,
        /// `FROM` or `TO`.
        bound: &'static str,
        /// The text given.
        text: String,
    },
    /// N is not a whole number.
    BadCount {
        /// The key.
        key: &'static str,
        /// The text given.
        text: String,
    },
    /// N = 0: a range of no values.
    ZeroCount {
        /// The key.
        key: &'static str,
    },
    /// N above [`MAX_VALUES_PER_KEY`].
    TooManyValues {
        /// The key.
        key: &'static str,
        /// N as given.
        count: usize,
    },
    /// A geometric range that reaches 0 or a negative number.
    LogNotPositive {
        /// The key.
        key: &'static str,
        /// FROM.
        from: f64,
        /// TO.
        to: f64,
    },
    /// A range on a key that takes words.
    RangeOfWords {
        /// The key.
        key: &'static str,
        /// What the key accepts.
        rule: Rule,
    },
    /// An empty item in a list (`a,,b`, a trailing comma, or no values at all).
    EmptyValue {
        /// The key.
        key: &'static str,
        /// The values as given.
        text: String,
    },
    /// An item of a list on a numeric key that is not a finite number (a whole one for an
    /// integer key): refused like a bound of a range, before any design runs.
    ListItemNotANumber {
        /// The key.
        key: &'static str,
        /// The item as given.
        item: String,
        /// Whether the key takes whole numbers only.
        whole: bool,
    },
}

impl fmt::Display for VaryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const FORMS: &str = "KEY=FROM:TO:N, KEY=log:FROM:TO:N or KEY=V1,V2,…";
        match self {
            VaryError::NotAnAssignment(text) => write!(
                f,
                "`{text}` is not a varied key: write {FORMS}, e.g. front.damping=500:3000:26"
            ),
            VaryError::UnknownKey(e) => write!(f, "cannot vary: {e}"),
            VaryError::RangeShape { key, text } => write!(
                f,
                "`{key}={text}`: a range is FROM:TO:N (three parts, e.g. 500:3000:26) or \
                 log:FROM:TO:N"
            ),
            VaryError::NotANumber { key, bound, text } => write!(
                f,
                "`{key}`: {bound} of the range is `{text}`, which is not a finite number"
            ),
            VaryError::BadCount { key, text } => write!(
                f,
                "`{key}`: the number of values N is `{text}`; it must be a whole number from 1 \
                 to {MAX_VALUES_PER_KEY}"
            ),
            VaryError::ZeroCount { key } => write!(
                f,
                "`{key}`: N = 0 gives no values; N must be at least 1 (N = 1 is FROM alone)"
            ),
            VaryError::TooManyValues { key, count } => write!(
                f,
                "`{key}`: N = {count} values is more than the {MAX_VALUES_PER_KEY} allowed per key"
            ),
            VaryError::LogNotPositive { key, from, to } => write!(
                f,
                "`{key}`: a geometric range (log:) needs FROM and TO greater than 0, got {from} \
                 and {to}; use a linear range FROM:TO:N to reach 0 or negative values"
            ),
            VaryError::RangeOfWords { key, rule } => write!(
                f,
                "`{key}` takes words ({rule}), not a range: list the values, e.g. {key}=V1,V2"
            ),
            VaryError::EmptyValue { key, text } => write!(
                f,
                "`{key}={text}`: a list needs a value between every pair of commas (V1,V2,…)"
            ),
            VaryError::ListItemNotANumber { key, item, whole } => {
                let kind = if *whole {
                    "a whole number"
                } else {
                    "a finite number"
                };
                write!(
                    f,
                    "`{key}`: the listed value `{item}` is not {kind}; `{key}` takes numbers \
                     (V1,V2,…, e.g. {key}=500,1000, or a range FROM:TO:N)"
                )
            }
        }
    }
}

impl std::error::Error for VaryError {}

impl Vary {
    /// Parses `KEY=FROM:TO:N`, `KEY=log:FROM:TO:N` or `KEY=V1,V2,…`.
    pub fn parse(text: &str) -> Result<Self, VaryError> {
        let Some((key, values)) = text.split_once('=') else {
            return Err(VaryError::NotAnAssignment(text.to_string()));
        };
        let spec = spec(key.trim()).map_err(VaryError::UnknownKey)?;
        let key = spec.key;
        let values = values.trim();
        let numeric = matches!(
            spec.rule,
            Rule::Positive | Rule::NonNegative | Rule::Finite | Rule::IntegerRange { .. }
        );
        let looks_like_range = values.contains(':');
        if looks_like_range && matches!(spec.rule, Rule::OneOf(_) | Rule::Boolean) {
            // No word of these keys holds a colon: this was meant as a range.
            return Err(VaryError::RangeOfWords {
                key,
                rule: spec.rule,
            });
        }
        if numeric && looks_like_range {
            let (spacing, range) = match values.strip_prefix("log:") {
                Some(rest) => (Spacing::Geometric, rest),
                None => (Spacing::Linear, values),
            };
            let levels = range_levels(key, spacing, range)?;
            return Ok(Self {
                key,
                spacing,
                levels,
            });
        }
        // A list: a text key (a file name) may hold colons, so only numeric keys read them
        // as a range.
        let items: Vec<&str> = values.split(',').map(str::trim).collect();
        if items.iter().any(|item| item.is_empty()) {
            return Err(VaryError::EmptyValue {
                key,
                text: values.to_string(),
            });
        }
        // Whether a number keeps the key's rule is asked per design, but text that is no
        // number at all is a malformed study, refused as a malformed range is.
        let whole = matches!(spec.rule, Rule::IntegerRange { .. });
        if numeric
            && let Some(item) = items.iter().find(|item| {
                if whole {
                    item.parse::<i64>().is_err()
                } else {
                    !item.parse::<f64>().is_ok_and(f64::is_finite)
                }
            })
        {
            return Err(VaryError::ListItemNotANumber {
                key,
                item: (*item).to_string(),
                whole,
            });
        }
        if items.len() > MAX_VALUES_PER_KEY {
            return Err(VaryError::TooManyValues {
                key,
                count: items.len(),
            });
        }
        Ok(Self {
            key,
            spacing: Spacing::List,
            levels: items
                .into_iter()
                .map(|item| Level::Text(item.to_string()))
                .collect(),
        })
    }
}

/// The values of `FROM:TO:N` in equal steps or equal ratios, FROM first and TO exactly
/// last.
fn range_levels(key: &'static str, spacing: Spacing, range: &str) -> Result<Vec<Level>, VaryError> {
    let parts: Vec<&str> = range.split(':').map(str::trim).collect();
    let [from, to, count] = parts[..] else {
        let text = match spacing {
            Spacing::Geometric => format!("log:{range}"),
            _ => range.to_string(),
        };
        return Err(VaryError::RangeShape { key, text });
    };
    let number = |bound: &'static str, text: &str| match text.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(VaryError::NotANumber {
            key,
            bound,
            text: text.to_string(),
        }),
    };
    let (from, to) = (number("FROM", from)?, number("TO", to)?);
    let n: usize = count.parse().map_err(|_| VaryError::BadCount {
        key,
        text: count.to_string(),
    })?;
    if n == 0 {
        return Err(VaryError::ZeroCount { key });
    }
    if n > MAX_VALUES_PER_KEY {
        return Err(VaryError::TooManyValues { key, count: n });
    }
    if spacing == Spacing::Geometric && !(from > 0.0 && to > 0.0) {
        return Err(VaryError::LogNotPositive { key, from, to });
    }
    let last = (n - 1).max(1) as f64;
    let (low, high) = (from.min(to), from.max(to));
    let levels = (0..n)
        .map(|i| {
            // The ends are given exactly, not as the sum or product of the steps.
            if i == 0 {
                return from;
            }
            if i == n - 1 {
                return to;
            }
            let t = i as f64 / last;
            let value = match spacing {
                Spacing::Geometric => between(from.ln(), to.ln(), t).exp(),
                _ => between(from, to, t),
            };
            // Rounding must not step past an end (the exp of a log near f64::MAX could).
            value.clamp(low, high)
        })
        .map(Level::Number)
        .collect();
    Ok(levels)
}

/// The point a fraction `t` (0 to 1) of the way from `a` to `b`: a + t·(b − a), whose
/// steps are the most even, unless b − a overflows (ends of opposite sign near the f64
/// limit); then a·(1−t) + b·t, which stays finite.
fn between(a: f64, b: f64, t: f64) -> f64 {
    let span = b - a;
    if span.is_finite() {
        a + t * span
    } else {
        a * (1.0 - t) + b * t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn numbers(vary: &Vary) -> Vec<f64> {
        vary.levels
            .iter()
            .map(|l| match l {
                Level::Number(x) => *x,
                Level::Text(t) => panic!("a text level {t}"),
            })
            .collect()
    }

    #[test]
    fn a_linear_range_has_equal_steps_and_exact_ends() {
        let v = Vary::parse("front.damping=500:3000:6").unwrap();
        assert_eq!(v.key, "front.damping");
        assert_eq!(v.spacing, Spacing::Linear);
        assert_eq!(numbers(&v), [500.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0]);
        // A descending range and one through zero are fine for a linear range.
        let v = Vary::parse("road.eventHeight=0.1:-0.1:3").unwrap();
        assert_eq!(numbers(&v), [0.1, 0.0, -0.1]);
    }

    #[test]
    fn a_geometric_range_has_equal_ratios_and_exact_ends() {
        let v = Vary::parse("rear.springStiffness=log:1e4:1e6:3").unwrap();
        assert_eq!(v.spacing, Spacing::Geometric);
        let x = numbers(&v);
        assert_eq!(x[0], 1e4);
        assert_eq!(x[2], 1e6);
        assert!((x[1] - 1e5).abs() < 1e-9 * 1e5, "{}", x[1]);
        let v = Vary::parse("front.damping=log:100:3000:30").unwrap();
        let x = numbers(&v);
        let ratio = x[1] / x[0];
        for w in x.windows(2) {
            assert!((w[1] / w[0] - ratio).abs() < 1e-12, "{w:?}");
        }
    }

    #[test]
    fn one_value_is_from_and_from_equal_to_repeats_it() {
        assert_eq!(
            numbers(&Vary::parse("body.mass=1200:1800:1").unwrap()),
            [1200.0]
        );
        assert_eq!(
            numbers(&Vary::parse("body.mass=log:1200:1800:1").unwrap()),
            [1200.0]
        );
        assert_eq!(
            numbers(&Vary::parse("body.mass=1500:1500:3").unwrap()),
            [1500.0; 3]
        );
        assert_eq!(
            numbers(&Vary::parse("body.mass=log:1500:1500:2").unwrap()),
            [1500.0; 2]
        );
    }

    #[test]
    fn no_values_is_refused_naming_the_key() {
        let e = Vary::parse("front.damping=500:3000:0").unwrap_err();
        assert_eq!(
            e,
            VaryError::ZeroCount {
                key: "front.damping"
            }
        );
        assert!(e.to_string().contains("`front.damping`: N = 0"), "{e}");
        for bad in ["500:3000:-1", "500:3000:2.5", "500:3000:x"] {
            let e = Vary::parse(&format!("front.damping={bad}")).unwrap_err();
            assert!(
                matches!(
                    e,
                    VaryError::BadCount {
                        key: "front.damping",
                        ..
                    }
                ),
                "{e:?}"
            );
        }
        let e = Vary::parse("front.damping=1:2:2000000").unwrap_err();
        assert_eq!(
            e,
            VaryError::TooManyValues {
                key: "front.damping",
                count: 2_000_000
            }
        );
    }

    #[test]
    fn a_geometric_range_at_or_through_zero_is_refused() {
        for (text, from, to) in [
            ("log:0:1000:5", 0.0, 1000.0),
            ("log:-10:1000:5", -10.0, 1000.0),
            ("log:1000:0:5", 1000.0, 0.0),
            ("log:-1:-10:5", -1.0, -10.0),
        ] {
            let e = Vary::parse(&format!("front.damping={text}")).unwrap_err();
            assert_eq!(
                e,
                VaryError::LogNotPositive {
                    key: "front.damping",
                    from,
                    to
                },
                "{text}"
            );
            assert!(e.to_string().contains("greater than 0"), "{e}");
        }
    }

    #[test]
    fn malformed_ranges_are_refused_with_the_reason() {
        assert!(matches!(
            Vary::parse("front.damping=500:3000").unwrap_err(),
            VaryError::RangeShape {
                key: "front.damping",
                ..
            }
        ));
        assert!(matches!(
            Vary::parse("front.damping=log:1:2:3:4").unwrap_err(),
            VaryError::RangeShape {
                key: "front.damping",
                ..
            }
        ));
        assert_eq!(
            Vary::parse("front.damping=a:3000:3").unwrap_err(),
            VaryError::NotANumber {
                key: "front.damping",
                bound: "FROM",
                text: "a".into()
            }
        );
        assert_eq!(
            Vary::parse("front.damping=1:inf:3").unwrap_err(),
            VaryError::NotANumber {
                key: "front.damping",
                bound: "TO",
                text: "inf".into()
            }
        );
        assert!(matches!(
            Vary::parse("control.law=1:2:3").unwrap_err(),
            VaryError::RangeOfWords {
                key: "control.law",
                ..
            }
        ));
        assert!(matches!(
            Vary::parse("front.dampnig=1:2:3").unwrap_err(),
            VaryError::UnknownKey(ParameterError::UnknownKey(_))
        ));
        assert!(matches!(
            Vary::parse("front.damping").unwrap_err(),
            VaryError::NotAnAssignment(_)
        ));
        for bad in [
            "front.damping=",
            "front.damping=1,,2",
            "control.law=passive,",
        ] {
            assert!(
                matches!(Vary::parse(bad).unwrap_err(), VaryError::EmptyValue { .. }),
                "{bad}"
            );
        }
    }

    #[test]
    fn a_range_whose_span_overflows_interpolates_finite_values() {
        let v = Vary::parse("road.eventHeight=-1e308:1e308:3").unwrap();
        assert_eq!(numbers(&v), [-1e308, 0.0, 1e308]);
        let v = Vary::parse("road.eventHeight=-1.7e308:1.7e308:7").unwrap();
        let x = numbers(&v);
        assert!(x.iter().all(|x| x.is_finite()), "{x:?}");
        assert!(x.windows(2).all(|w| w[0] < w[1]), "{x:?}");
        let v = Vary::parse("body.mass=log:1e300:1.7e308:5").unwrap();
        let x = numbers(&v);
        assert!(x.iter().all(|x| x.is_finite()), "{x:?}");
        assert!(x.windows(2).all(|w| w[0] <= w[1]), "{x:?}");
    }

    #[test]
    fn a_list_item_that_is_no_number_is_refused_on_a_numeric_key() {
        let e = Vary::parse("front.damping=500,abc").unwrap_err();
        assert_eq!(
            e,
            VaryError::ListItemNotANumber {
                key: "front.damping",
                item: "abc".into(),
                whole: false
            }
        );
        let message = e.to_string();
        assert!(
            message.contains("`abc` is not a finite number"),
            "{message}"
        );
        assert!(message.contains("front.damping=500,1000"), "{message}");
        assert!(matches!(
            Vary::parse("front.damping=500,inf").unwrap_err(),
            VaryError::ListItemNotANumber { .. }
        ));
        // A number that breaks the rule is the design's error, not the study's.
        assert!(Vary::parse("front.damping=-100,500").is_ok());
        // Words are the vocabulary's question, per design; a file name is any text.
        assert!(Vary::parse("control.law=passive,sky").is_ok());
        assert!(Vary::parse("road.profileFile=a.csv,b.csv").is_ok());
    }

    #[test]
    fn lists_keep_the_text_for_the_vocabulary() {
        let v = Vary::parse(" control.law = passive, Skyhook ,hybrid").unwrap();
        assert_eq!(v.key, "control.law");
        assert_eq!(v.spacing, Spacing::List);
        assert_eq!(
            v.levels,
            [
                Level::Text("passive".into()),
                Level::Text("Skyhook".into()),
                Level::Text("hybrid".into())
            ]
        );
        // A single number is a list of one value; a file name may hold a colon.
        let v = Vary::parse("front.damping=800").unwrap();
        assert_eq!(v.levels, [Level::Text("800".into())]);
        let v = Vary::parse("road.profileFile=C:/roads/a.csv,b.csv").unwrap();
        assert_eq!(v.levels.len(), 2);
    }
}
