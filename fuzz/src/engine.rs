//! The fuzzing engine: a seeded random source, byte and text mutations, the committed
//! corpus, and a runner that gives every case a time limit and counts what went wrong.
//!
//! It knows nothing of HalfCar: a [`Target`] makes inputs and judges them. It must never
//! let a case run unbounded (a case past its limit is a hang, reported with its input),
//! nor draw randomness from anything but the seed, so that a run can be repeated exactly.

use std::fmt::Write as _;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// SplitMix64: small, fast, and good enough to pick mutations; seeded only by the numbers
/// the runner gives it.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// The random source of case `case` of a run with `seed`.
    pub fn new(seed: u64, case: u64) -> Self {
        let mut rng = Rng(seed ^ case.wrapping_mul(0xA24B_AED4_963E_E407));
        // Mix twice so that neighbouring cases do not start from neighbouring states.
        rng.next_u64();
        rng.next_u64();
        rng
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A number in `0..n` (`n` > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// True with probability `numerator / denominator`.
    pub fn chance(&mut self, numerator: u64, denominator: u64) -> bool {
        self.next_u64() % denominator < numerator
    }

    /// One element of `items` (not empty).
    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }

    /// A uniform number in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Numbers at the edges of what a reader or a model may meet, as text.
pub const EXTREME_NUMBERS: &[&str] = &[
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "1e309",
    "-1e309",
    "1e-300",
    "-1e-300",
    "5e-324",
    "2.2250738585072014e-308",
    "0",
    "-0",
    "-0.0",
    "0.0",
    "NaN",
    "nan",
    "-nan",
    "inf",
    "-inf",
    "+inf",
    "Infinity",
    "1e999999",
    "9223372036854775807",
    "-9223372036854775808",
    "9223372036854775808",
    "18446744073709551616",
    "4294967296",
    "2147483647",
    "-2147483648",
    "1e7",
    "1e-7",
    "1",
    "-1",
    "0x10",
    "1_000",
    "+1",
    ".5",
    "5.",
    "1e",
    "e5",
    "--1",
    "1e+308",
    "0.000000000000000000000000000000000000000000000001",
];

/// The same edges as numbers, for binary fields and FMI arguments.
pub const EXTREME_VALUES: &[f64] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    1e308,
    -1e308,
    f64::MAX,
    f64::MIN,
    1e-300,
    -1e-300,
    5e-324,
    f64::MIN_POSITIVE,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e150,
    1e-150,
    1e7,
    1e-7,
    0.001,
    999.0,
    1e6,
];

/// Bytes that change the structure of a text: separators, quotes, brackets, odd characters.
const TOKENS: &[&str] = &[
    "\n",
    "\r\n",
    "\r",
    ",",
    ",,",
    "=",
    "[",
    "]",
    "[[",
    "]]",
    "\"",
    "'",
    "\"\"\"",
    "#",
    "{",
    "}",
    ".",
    " ",
    "\t",
    "\0",
    "é",
    "\u{feff}",
    "\u{202e}",
    "\\u0000",
    "\\",
    "true",
    "false",
    "x",
    "-",
    "+",
    "e",
    ":",
    ";",
    "\u{1F697}",
];

/// The committed seed inputs of a target: every file of `corpus/<name>/`, in name order.
pub fn corpus(name: &str) -> Vec<Vec<u8>> {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("corpus")
        .join(name);
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&folder)
        .unwrap_or_else(|e| panic!("the corpus {} cannot be read: {e}", folder.display()))
        .map(|entry| entry.expect("a corpus entry").path())
        .filter(|p| p.is_file())
        .collect();
    paths.sort();
    let seeds: Vec<Vec<u8>> = paths
        .iter()
        .map(|p| std::fs::read(p).expect("a corpus file"))
        .collect();
    assert!(
        !seeds.is_empty(),
        "the corpus {} is empty",
        folder.display()
    );
    seeds
}

/// Applies one to four random mutations to `input`, keeping it at most `max_len` bytes.
/// `others` are inputs to splice from (the corpus).
pub fn mutate(rng: &mut Rng, input: &mut Vec<u8>, others: &[Vec<u8>], max_len: usize) {
    for _ in 0..=rng.below(4) {
        mutate_once(rng, input, others, max_len);
    }
    input.truncate(max_len);
}

fn mutate_once(rng: &mut Rng, input: &mut Vec<u8>, others: &[Vec<u8>], max_len: usize) {
    let len = input.len();
    let at = |rng: &mut Rng| rng.below(len + 1);
    match rng.below(12) {
        0 if len > 0 => {
            let i = rng.below(len);
            input[i] ^= 1 << rng.below(8);
        }
        1 if len > 0 => {
            let i = rng.below(len);
            input[i] = rng.next_u64() as u8;
        }
        2 => {
            let i = at(rng);
            input.insert(i, rng.next_u64() as u8);
        }
        3 if len > 0 => {
            let start = rng.below(len);
            let end = (start + 1 + rng.below(16)).min(len);
            input.drain(start..end);
        }
        4 if len > 0 => {
            let start = rng.below(len);
            let end = (start + 1 + rng.below(64)).min(len);
            let copy = input[start..end].to_vec();
            let i = at(rng);
            input.splice(i..i, copy);
        }
        5 if !others.is_empty() => {
            // Splice: our head, another input's tail.
            let other = rng.pick(others);
            let cut = at(rng);
            let from = rng.below(other.len() + 1);
            input.truncate(cut);
            input.extend_from_slice(&other[from..]);
        }
        6 => {
            let token = rng.pick(TOKENS).as_bytes().to_vec();
            let i = at(rng);
            input.splice(i..i, token);
        }
        7 | 8 => replace_number(rng, input),
        9 if len > 0 => {
            // Huge lengths: one line repeated up to the size limit.
            let start = rng.below(len);
            let end = input[start..]
                .iter()
                .position(|b| *b == b'\n')
                .map_or(len, |p| start + p + 1);
            let line = input[start..end].to_vec();
            let times = 1 + rng.below(max_len.saturating_sub(len) / line.len().max(1) + 1);
            let mut repeated = Vec::with_capacity(line.len() * times);
            for _ in 0..times {
                repeated.extend_from_slice(&line);
            }
            input.splice(end..end, repeated);
        }
        10 => {
            // A very long number or word.
            let digit = *rng.pick(b"90a-.e ");
            let run = vec![digit; 1 + rng.below(2000)];
            let i = at(rng);
            input.splice(i..i, run);
        }
        _ if len > 0 => input.truncate(rng.below(len)),
        _ => input.extend_from_slice(rng.pick(EXTREME_NUMBERS).as_bytes()),
    }
}

/// Replaces one number of the text (a run of digits, signs, dots and exponents) by an
/// extreme one; inserts one when there is none.
fn replace_number(rng: &mut Rng, input: &mut Vec<u8>) {
    let is_number = |b: u8| b.is_ascii_digit() || matches!(b, b'.' | b'-' | b'+' | b'e' | b'E');
    let mut spans = Vec::new();
    let mut i = 0;
    while i < input.len() {
        if input[i].is_ascii_digit() {
            let mut start = i;
            while start > 0 && is_number(input[start - 1]) {
                start -= 1;
            }
            let mut end = i;
            while end < input.len() && is_number(input[end]) {
                end += 1;
            }
            spans.push((start, end));
            i = end;
        } else {
            i += 1;
        }
    }
    let replacement = rng.pick(EXTREME_NUMBERS).as_bytes().to_vec();
    if spans.is_empty() {
        let i = rng.below(input.len() + 1);
        input.splice(i..i, replacement);
    } else {
        let (start, end) = *rng.pick(&spans);
        input.splice(start..end, replacement);
    }
}

/// Overwrites eight bytes at a random offset with an extreme f64, or four with an extreme
/// length: the mutations that matter in a binary format of fields and lengths.
pub fn mutate_binary(rng: &mut Rng, input: &mut [u8]) {
    if input.len() < 8 {
        return;
    }
    let i = rng.below(input.len() - 7);
    if rng.chance(1, 2) {
        let v = *rng.pick(EXTREME_VALUES);
        input[i..i + 8].copy_from_slice(&v.to_le_bytes());
    } else {
        let n: u32 = *rng.pick(&[0, 1, 0xFF, 0xFFFF, 0x7FFF_FFFF, 0xFFFF_FFFF]);
        input[i..i + 4].copy_from_slice(&n.to_le_bytes());
    }
}

/// What kind of wrong a case found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A panic, or an fmi2Fatal (the FMU caught a panic of its own).
    Crash,
    /// The case ran past its time limit, or one call was slower than allowed.
    Hang,
    /// An answer the oracle says is wrong.
    Wrong,
}

/// One thing wrong with one case.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// Crash, hang or wrong answer.
    pub kind: Kind,
    /// What went wrong, with the call or the line.
    pub message: String,
}

impl Problem {
    /// A wrong answer.
    pub fn wrong(message: impl Into<String>) -> Self {
        Self {
            kind: Kind::Wrong,
            message: message.into(),
        }
    }
}

/// What checking one input found.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Outcome {
    /// Calls made (a reader counts one per input; an FMI sequence one per C call).
    pub calls: u64,
    /// Everything that went wrong.
    pub problems: Vec<Problem>,
}

/// A fuzz target: makes inputs from a random source and judges them.
pub trait Target: Send + Sync + 'static {
    /// Short name, as `cargo xtask fuzz --target` knows it.
    fn name(&self) -> &'static str;
    /// A new input for one case (usually a mutated corpus entry).
    fn generate(&self, rng: &mut Rng) -> Vec<u8>;
    /// Runs the code under test on `input` and judges every answer.
    fn check(&self, input: &[u8]) -> Outcome;
}

/// How long a run may go on, and where its findings are written.
#[derive(Debug, Clone)]
pub struct Budget {
    /// The first case to run (0, except in a child process of [`crate::isolate`]).
    pub first: u64,
    /// Most cases to run, from `first` on.
    pub cases: u64,
    /// Wall-clock limit of the whole run, if any: no case starts after it.
    pub seconds: Option<f64>,
    /// Seed of the run.
    pub seed: u64,
    /// Run only this case (to reproduce a finding).
    pub only: Option<u64>,
    /// Time limit of one case; beyond it the case is a hang.
    pub case_limit: Duration,
    /// Folder for the inputs of findings.
    pub findings_dir: PathBuf,
}

impl Budget {
    /// The smoke budget (`cases` cases, seed 1, 10 s per case), overridden by
    /// `HALFCAR_FUZZ_CASES`, `HALFCAR_FUZZ_SECONDS` (then the case count is unbounded unless
    /// also given), `HALFCAR_FUZZ_SEED`, `HALFCAR_FUZZ_ONLY` and `HALFCAR_FUZZ_CASE_LIMIT`
    /// (seconds). A variable that is set but not a number is an error, not a silent default.
    pub fn from_env(cases: u64, findings_dir: &Path) -> Self {
        fn var<T: std::str::FromStr>(name: &str) -> Option<T> {
            let text = std::env::var(name).ok()?;
            Some(
                text.trim()
                    .parse()
                    .unwrap_or_else(|_| panic!("{name}={text:?} is not a number")),
            )
        }
        let seconds: Option<f64> = var("HALFCAR_FUZZ_SECONDS");
        let cases =
            var("HALFCAR_FUZZ_CASES").unwrap_or(if seconds.is_some() { u64::MAX } else { cases });
        Self {
            first: 0,
            cases,
            seconds,
            seed: var("HALFCAR_FUZZ_SEED").unwrap_or(1),
            only: var("HALFCAR_FUZZ_ONLY"),
            case_limit: Duration::from_secs_f64(var("HALFCAR_FUZZ_CASE_LIMIT").unwrap_or(10.0)),
            findings_dir: findings_dir.to_path_buf(),
        }
    }
}

/// One finding, with what reproduces it.
#[derive(Debug, Clone)]
pub struct Finding {
    /// Case number (with the run's seed, this regenerates the input).
    pub case: u64,
    /// The problem.
    pub problem: Problem,
    /// The file the input was written to.
    pub input_file: PathBuf,
}

/// The counts of a run.
#[derive(Debug, Clone)]
pub struct Report {
    /// Target name.
    pub target: &'static str,
    /// Seed of the run.
    pub seed: u64,
    /// Cases (inputs, or call sequences) run to the end or cut short.
    pub cases: u64,
    /// Calls made.
    pub calls: u64,
    /// Panics and fmi2Fatal answers.
    pub crashes: u64,
    /// Cases past their limit and calls slower than allowed.
    pub hangs: u64,
    /// Answers the oracle refused.
    pub wrong: u64,
    /// The first findings (at most 20 are kept).
    pub findings: Vec<Finding>,
    /// Wall-clock time of the run.
    pub elapsed: Duration,
}

impl Report {
    /// The report of a run that has not run a case yet.
    pub fn empty(target: &'static str, seed: u64) -> Self {
        Self {
            target,
            seed,
            cases: 0,
            calls: 0,
            crashes: 0,
            hangs: 0,
            wrong: 0,
            findings: Vec::new(),
            elapsed: Duration::ZERO,
        }
    }

    /// Whether nothing went wrong.
    pub fn is_clean(&self) -> bool {
        self.crashes == 0 && self.hangs == 0 && self.wrong == 0
    }

    pub(crate) fn record(&mut self, case: u64, problem: Problem, input: &[u8], dir: &Path) {
        match problem.kind {
            Kind::Crash => self.crashes += 1,
            Kind::Hang => self.hangs += 1,
            Kind::Wrong => self.wrong += 1,
        }
        if self.findings.len() >= 20 {
            return;
        }
        let input_file = dir.join(format!(
            "{}-seed{}-case{case}.input",
            self.target, self.seed
        ));
        // Best effort: a finding is reported even when its file cannot be written.
        let _ = std::fs::create_dir_all(dir).and_then(|()| std::fs::write(&input_file, input));
        self.findings.push(Finding {
            case,
            problem,
            input_file,
        });
    }

    /// One line of counts, then every finding with how to reproduce it.
    pub fn summary(&self) -> String {
        let mut out = format!(
            "fuzz {}: seed {}, {} cases, {} calls, {} crashes, {} hangs, {} wrong answers in \
             {:.2} s",
            self.target,
            self.seed,
            self.cases,
            self.calls,
            self.crashes,
            self.hangs,
            self.wrong,
            self.elapsed.as_secs_f64()
        );
        for f in &self.findings {
            let _ = write!(
                out,
                "\n  case {} ({:?}): {}\n    input: {}\n    reproduce: HALFCAR_FUZZ_SEED={} \
                 HALFCAR_FUZZ_ONLY={}",
                f.case,
                f.problem.kind,
                f.problem.message,
                f.input_file.display(),
                self.seed,
                f.case
            );
        }
        out
    }
}

/// What the worker thread is doing, for the watchdog.
struct Current {
    case: u64,
    input: Vec<u8>,
    started: Instant,
}

/// Runs `target` within `budget`. Cases run one after another on a worker thread; this
/// thread watches the clock, and a case past `budget.case_limit` ends the run as a hang
/// (the worker is left behind: a call that never returns cannot be stopped from inside the
/// process, and the report must not wait for it).
pub fn run(target: Arc<dyn Target>, budget: &Budget) -> Report {
    let start = Instant::now();
    let report = Arc::new(Mutex::new(Report::empty(target.name(), budget.seed)));
    let current: Arc<Mutex<Option<Current>>> = Arc::new(Mutex::new(None));
    let done = Arc::new(AtomicBool::new(false));
    let worker = {
        let (report, current, done, budget) = (
            Arc::clone(&report),
            Arc::clone(&current),
            Arc::clone(&done),
            budget.clone(),
        );
        std::thread::spawn(move || {
            let cases: Box<dyn Iterator<Item = u64>> = match budget.only {
                Some(case) => Box::new(std::iter::once(case)),
                None => Box::new(budget.first..budget.first.saturating_add(budget.cases)),
            };
            for case in cases {
                if budget
                    .seconds
                    .is_some_and(|s| start.elapsed().as_secs_f64() >= s)
                {
                    break;
                }
                let mut rng = Rng::new(budget.seed, case);
                let input = target.generate(&mut rng);
                *current.lock().unwrap() = Some(Current {
                    case,
                    input: input.clone(),
                    started: Instant::now(),
                });
                let outcome = catch_unwind(AssertUnwindSafe(|| target.check(&input)))
                    .unwrap_or_else(|panic| Outcome {
                        calls: 1,
                        problems: vec![Problem {
                            kind: Kind::Crash,
                            message: format!("panic: {}", panic_text(&*panic)),
                        }],
                    });
                *current.lock().unwrap() = None;
                let mut report = report.lock().unwrap();
                report.cases += 1;
                report.calls += outcome.calls;
                for problem in outcome.problems {
                    report.record(case, problem, &input, &budget.findings_dir);
                }
            }
            done.store(true, Ordering::SeqCst);
        })
    };
    loop {
        if done.load(Ordering::SeqCst) {
            worker.join().expect("the fuzz worker does not panic");
            break;
        }
        let overdue = current
            .lock()
            .unwrap()
            .as_ref()
            .filter(|c| c.started.elapsed() > budget.case_limit)
            .map(|c| (c.case, c.input.clone()));
        if let Some((case, input)) = overdue {
            let mut report = report.lock().unwrap();
            report.cases += 1;
            let problem = Problem {
                kind: Kind::Hang,
                message: format!(
                    "the case ran longer than {:.1} s; the run stops here",
                    budget.case_limit.as_secs_f64()
                ),
            };
            report.record(case, problem, &input, &budget.findings_dir);
            break;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    let mut report = report.lock().unwrap().clone();
    report.elapsed = start.elapsed();
    report
}

/// The message of a caught panic.
pub fn panic_text(panic: &(dyn std::any::Any + Send)) -> String {
    panic
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cases_are_reproducible_and_distinct() {
        let a: Vec<u64> = (0..4).map(|_| Rng::new(7, 3).next_u64()).collect();
        assert!(a.windows(2).all(|w| w[0] == w[1]));
        assert_ne!(Rng::new(7, 3).next_u64(), Rng::new(7, 4).next_u64());
        assert_ne!(Rng::new(7, 3).next_u64(), Rng::new(8, 3).next_u64());
    }

    #[test]
    fn mutations_stay_within_the_length_and_change_the_input() {
        let seed = b"[body]\nmass = 1500\n".to_vec();
        let mut changed = 0;
        for case in 0..500 {
            let mut rng = Rng::new(1, case);
            let mut input = seed.clone();
            mutate(&mut rng, &mut input, std::slice::from_ref(&seed), 4096);
            assert!(input.len() <= 4096);
            changed += usize::from(input != seed);
        }
        assert!(
            changed > 450,
            "only {changed} of 500 mutations changed the input"
        );
    }

    #[test]
    fn number_replacement_puts_extremes_in_place_of_numbers() {
        let mut rng = Rng::new(3, 0);
        let mut input = b"mass = 1500".to_vec();
        replace_number(&mut rng, &mut input);
        let text = String::from_utf8(input).unwrap();
        let value = text.strip_prefix("mass = ").unwrap();
        assert!(EXTREME_NUMBERS.contains(&value), "{text}");
    }

    struct Sleeper;
    impl Target for Sleeper {
        fn name(&self) -> &'static str {
            "sleeper"
        }
        fn generate(&self, rng: &mut Rng) -> Vec<u8> {
            vec![rng.below(4) as u8]
        }
        fn check(&self, input: &[u8]) -> Outcome {
            match input[0] {
                0 => std::thread::sleep(Duration::from_secs(3600)),
                1 => panic!("boom"),
                _ => {}
            }
            Outcome {
                calls: 1,
                problems: Vec::new(),
            }
        }
    }

    #[test]
    fn the_runner_counts_panics_and_stops_a_case_past_its_limit() {
        let dir = std::env::temp_dir().join("halfcar-fuzz-engine-test");
        let budget = Budget {
            first: 0,
            cases: 1000,
            seconds: None,
            seed: 5,
            only: None,
            // Long enough that a panicking case is never taken for a hang, even when the
            // panic captures a backtrace (RUST_BACKTRACE=1) on a loaded machine.
            case_limit: Duration::from_secs(2),
            findings_dir: dir,
        };
        let started = Instant::now();
        let report = run(Arc::new(Sleeper), &budget);
        assert!(started.elapsed() < Duration::from_secs(20), "{report:?}");
        assert_eq!(report.hangs, 1, "{}", report.summary());
        assert!(!report.is_clean());
        // The cases before the sleeping one ran; each `1` among them is a crash.
        assert!(
            report.cases >= 1 && report.cases < 1000,
            "{}",
            report.summary()
        );
        let first_sleeper = (0..1000)
            .find(|case| Sleeper.generate(&mut Rng::new(5, *case))[0] == 0)
            .unwrap();
        let panics = (0..first_sleeper)
            .filter(|case| Sleeper.generate(&mut Rng::new(5, *case))[0] == 1)
            .count() as u64;
        assert_eq!(report.crashes, panics, "{}", report.summary());
        assert_eq!(report.cases, first_sleeper + 1);
    }
}
