//! The FMU targets' long runs in child processes: a segfault or an abort inside an FMU's C
//! functions ends only the child, and the parent reports it as a crash with its case.
//!
//! The parent (`cargo xtask fuzz` sets [`ISOLATE`]) re-executes its own test binary, the
//! same test, once per batch of cases (sized to take about a second), with the batch's
//! case range in [`CHILD_RANGE`]. The
//! child runs the batch in process with [`run`] (its watchdog still bounds every case) and
//! prints its counts and findings as lines the parent reads. A child that dies without
//! them (a signal, an abort, an exit from inside the FMU) is bisected: each half of its
//! batch is run in a fresh child until one case crashes alone; that case is the finding,
//! its input is written under the findings folder as the reproducer, and the run goes on
//! with the next batch. A crash that no single case makes alone (it needs an earlier case
//! of the same process) is reported for the whole batch.
//!
//! Without [`ISOLATE`] (the smoke runs of `cargo test`) and for `HALFCAR_FUZZ_ONLY` (a
//! reproduction, which should crash where it can be debugged) the cases run in process.

use std::ops::Range;
use std::path::Path;
use std::process::{Command, ExitStatus, Stdio};
use std::sync::Arc;
use std::time::Instant;

use crate::engine::{Budget, Kind, Problem, Report, Rng, Target, run};

/// Set to `1` by `cargo xtask fuzz`: run the cases in child processes.
pub const ISOLATE: &str = "HALFCAR_FUZZ_ISOLATE";

/// Set by the parent in a child's environment: the child's cases, as `first..end`.
pub const CHILD_RANGE: &str = "HALFCAR_FUZZ_CHILD_RANGE";

/// Cases of the first child. A child costs tens of milliseconds to start (the state
/// targets run their corpus scripts first), so later batches are sized to take about
/// [`CHILD_SECONDS`]; a crash costs two children per halving to bisect.
pub const BATCH: u64 = 200;

/// What a child's batch should take, once the first one has shown the target's speed.
const CHILD_SECONDS: f64 = 1.0;

/// The largest batch: bisecting it takes 17 halvings.
const MAX_BATCH: u64 = 100_000;

/// The prefix of the child's line of counts.
const COUNTS: &str = "halfcar-fuzz-child counts";
/// The prefix of a child's line of one finding.
const FINDING: &str = "halfcar-fuzz-child finding";

/// How the parent reaches its children.
#[derive(Debug, Clone)]
pub struct Isolation {
    /// The test that runs the target, as the test binary names it (`calls_halfcar`).
    pub test: &'static str,
    /// Cases of the first child, and the fewest of any.
    pub batch: u64,
}

/// Whether this process is a child of an isolated run.
pub fn is_child() -> bool {
    std::env::var_os(CHILD_RANGE).is_some()
}

/// An FMU target's test: `target` run from the test function `test` of an FMU's test file
/// (`tmp`: its `CARGO_TARGET_TMPDIR`), in process for the smoke run and in child processes
/// under `cargo xtask fuzz`, where the parent judges the counts. Outside a child it prints
/// the summary and fails unless cases ran and none found anything.
pub fn smoke(target: Arc<dyn Target>, cases: u64, test: &'static str, tmp: &Path) {
    let budget = Budget::from_env(cases, &tmp.join("fuzz"));
    let report = run_isolated(target, &budget, test);
    if is_child() {
        return;
    }
    println!("{}", report.summary());
    assert!(report.cases > 0, "{}", report.summary());
    assert!(report.is_clean(), "{}", report.summary());
}

/// Runs `target` within `budget` from the test `test`: in child processes when [`ISOLATE`]
/// is `1`, as the child when this process is one, in process otherwise.
pub fn run_isolated(target: Arc<dyn Target>, budget: &Budget, test: &'static str) -> Report {
    let isolate = std::env::var(ISOLATE).is_ok_and(|v| v.trim() == "1");
    run_with(target, budget, &Isolation { test, batch: BATCH }, isolate)
}

/// [`run_isolated`] with the batch size and the choice of the parent's mode given.
pub fn run_with(
    target: Arc<dyn Target>,
    budget: &Budget,
    isolation: &Isolation,
    isolate: bool,
) -> Report {
    if let Ok(range) = std::env::var(CHILD_RANGE) {
        return child(target, budget, &range);
    }
    if isolate && budget.only.is_none() {
        return parent(&*target, budget, isolation);
    }
    run(target, budget)
}

/// The child's part: runs its range in process and prints what the parent reads.
fn child(target: Arc<dyn Target>, budget: &Budget, range: &str) -> Report {
    let cases = range
        .split_once("..")
        .and_then(|(a, b)| Some((a.parse::<u64>().ok()?, b.parse::<u64>().ok()?)))
        .filter(|(a, b)| a <= b)
        .unwrap_or_else(|| panic!("{CHILD_RANGE}={range:?} is not a range first..end"));
    let mut budget = budget.clone();
    budget.first = cases.0;
    budget.cases = cases.1 - cases.0;
    let report = run(target, &budget);
    println!(
        "{COUNTS} {} {} {} {} {}",
        report.cases, report.calls, report.crashes, report.hangs, report.wrong
    );
    for f in &report.findings {
        // One line each: the parent splits on the first three spaces.
        println!(
            "{FINDING} {} {:?} {}",
            f.case,
            f.problem.kind,
            f.problem.message.replace('\n', " / ")
        );
    }
    report
}

/// What one child did.
enum Batch {
    /// It ran to the end and said what it found.
    Reported(Report),
    /// It died before it could: how, and the end of what it wrote to stderr.
    Died(String),
}

/// The parent's part: batches of cases in children until the budget is spent.
fn parent(target: &dyn Target, budget: &Budget, isolation: &Isolation) -> Report {
    let start = Instant::now();
    let mut report = Report::empty(target.name(), budget.seed);
    let end = budget.first.saturating_add(budget.cases);
    let mut next = budget.first;
    let mut batch = isolation.batch.max(1);
    while next < end {
        let left = budget.seconds.map(|s| s - start.elapsed().as_secs_f64());
        if left.is_some_and(|s| s <= 0.0) {
            break;
        }
        let range = next..next.saturating_add(batch).min(end);
        let started = Instant::now();
        match spawn(target.name(), budget, isolation, &range, left) {
            Batch::Reported(child) => {
                let took = started.elapsed().as_secs_f64();
                if child.cases > 0 && took > 0.0 {
                    let sized = (child.cases as f64 * CHILD_SECONDS / took) as u64;
                    batch = sized.clamp(isolation.batch.max(1), MAX_BATCH);
                }
                // A child stops early only at its time limit or at a hang.
                next = range.start + child.cases.max(1);
                let stop = child.cases == 0;
                merge(&mut report, child);
                if stop {
                    break;
                }
            }
            Batch::Died(why) => {
                bisect(target, budget, isolation, range.clone(), &why, &mut report);
                next = range.end;
            }
        }
    }
    report.elapsed = start.elapsed();
    report
}

/// Runs the halves of `range`, whose child died for `why`, each in a fresh child, down to
/// the one case that crashes alone; records it (or the whole range, if no half crashes).
fn bisect(
    target: &dyn Target,
    budget: &Budget,
    isolation: &Isolation,
    range: Range<u64>,
    why: &str,
    report: &mut Report,
) {
    if range.end - range.start == 1 {
        report.cases += 1;
        crashed(
            target,
            budget,
            range.start,
            &format!("the child process {why}"),
            report,
        );
        return;
    }
    let middle = range.start + (range.end - range.start) / 2;
    let mut any = false;
    for half in [range.start..middle, middle..range.end] {
        match spawn(target.name(), budget, isolation, &half, None) {
            Batch::Reported(child) => merge(report, child),
            Batch::Died(why) => {
                any = true;
                bisect(target, budget, isolation, half, &why, report);
            }
        }
    }
    if !any {
        let message = format!(
            "the child process running cases {}..{} {why}, but no half of them crashes \
             alone: the crash needs an earlier case of the same process",
            range.start, range.end
        );
        // Its cases are counted already, by the halves' children.
        crashed(target, budget, range.start, &message, report);
    }
}

/// Records a crash of `case`, with its input written as the reproducer.
fn crashed(target: &dyn Target, budget: &Budget, case: u64, message: &str, report: &mut Report) {
    let input = target.generate(&mut Rng::new(budget.seed, case));
    let problem = Problem {
        kind: Kind::Crash,
        message: message.to_string(),
    };
    report.record(case, problem, &input, &budget.findings_dir);
}

/// Adds a child's counts and findings to the parent's report.
fn merge(report: &mut Report, child: Report) {
    report.cases += child.cases;
    report.calls += child.calls;
    report.crashes += child.crashes;
    report.hangs += child.hangs;
    report.wrong += child.wrong;
    let room = 20usize.saturating_sub(report.findings.len());
    report
        .findings
        .extend(child.findings.into_iter().take(room));
}

/// Runs one child on `range`, with `seconds` left of the run (None: no time limit).
fn spawn(
    target: &'static str,
    budget: &Budget,
    isolation: &Isolation,
    range: &Range<u64>,
    seconds: Option<f64>,
) -> Batch {
    // A child that cannot be started is no finding of the target: bisecting it would
    // only fail again, so the run stops with the reason.
    let exe = std::env::current_exe()
        .unwrap_or_else(|e| panic!("the fuzz run cannot find its own test binary: {e}"));
    let mut command = Command::new(exe);
    command
        .args([isolation.test, "--exact", "--nocapture", "--test-threads=1"])
        .env(CHILD_RANGE, format!("{}..{}", range.start, range.end))
        .env("HALFCAR_FUZZ_SEED", budget.seed.to_string())
        .env(
            "HALFCAR_FUZZ_CASE_LIMIT",
            budget.case_limit.as_secs_f64().to_string(),
        )
        .env_remove("HALFCAR_FUZZ_CASES")
        .env_remove("HALFCAR_FUZZ_ONLY")
        .env_remove(ISOLATE)
        .stdin(Stdio::null());
    match seconds {
        Some(s) => command.env("HALFCAR_FUZZ_SECONDS", s.max(1e-3).to_string()),
        None => command.env_remove("HALFCAR_FUZZ_SECONDS"),
    };
    let output = command
        .output()
        .unwrap_or_else(|e| panic!("the fuzz run cannot start a child process: {e}"));
    let stdout = String::from_utf8_lossy(&output.stdout);
    if let Some(report) = read_report(&stdout, target, budget) {
        return Batch::Reported(report);
    }
    let stderr = String::from_utf8_lossy(&output.stderr);
    let last = stderr
        .lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .map(|l| format!(" (stderr: {})", l.chars().take(200).collect::<String>()))
        .unwrap_or_default();
    Batch::Died(format!("{}{last}", death(output.status)))
}

/// How a child that printed no counts ended.
fn death(status: ExitStatus) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt as _;
        if let Some(signal) = status.signal() {
            let name = match signal {
                4 => "SIGILL",
                6 => "SIGABRT",
                7 => "SIGBUS",
                8 => "SIGFPE",
                9 => "SIGKILL",
                11 => "SIGSEGV",
                _ => "a signal",
            };
            return format!("died by signal {signal} ({name})");
        }
    }
    match status.code() {
        Some(code) => format!("exited with status {code} without its report"),
        None => "ended without its report".into(),
    }
}

/// What follows `marker` in `line`: the test harness may have written the test's name
/// before it on the same line.
fn after<'a>(line: &'a str, marker: &str) -> Option<&'a str> {
    line.find(marker).map(|at| &line[at + marker.len()..])
}

/// The counts and findings a child printed, if it printed its counts.
fn read_report(stdout: &str, target: &'static str, budget: &Budget) -> Option<Report> {
    let counts: Vec<u64> = stdout
        .lines()
        .find_map(|l| after(l, COUNTS))?
        .split_whitespace()
        .map(|n| n.parse().ok())
        .collect::<Option<_>>()?;
    let [cases, calls, crashes, hangs, wrong] = counts[..] else {
        return None;
    };
    let mut report = Report::empty(target, budget.seed);
    (report.cases, report.calls) = (cases, calls);
    (report.crashes, report.hangs, report.wrong) = (crashes, hangs, wrong);
    for line in stdout.lines().filter_map(|l| after(l, FINDING)) {
        let mut parts = line.trim_start().splitn(3, ' ');
        let (Some(case), Some(kind), Some(message)) = (parts.next(), parts.next(), parts.next())
        else {
            continue;
        };
        let Ok(case) = case.parse() else { continue };
        let kind = match kind {
            "Crash" => Kind::Crash,
            "Hang" => Kind::Hang,
            _ => Kind::Wrong,
        };
        report.findings.push(crate::engine::Finding {
            case,
            problem: Problem {
                kind,
                message: message.to_string(),
            },
            // The child wrote the input where the engine writes every finding's.
            input_file: Path::new(&budget.findings_dir)
                .join(format!("{target}-seed{}-case{case}.input", budget.seed)),
        });
    }
    Some(report)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Outcome;
    use std::time::Duration;

    /// A target that aborts the process on one case in twenty-five and has it killed by
    /// SIGSEGV on another (test only: the flag is that this type exists only in the
    /// tests), and answers clean otherwise.
    struct Crasher;
    impl Target for Crasher {
        fn name(&self) -> &'static str {
            "crasher"
        }
        fn generate(&self, rng: &mut Rng) -> Vec<u8> {
            vec![rng.below(25) as u8]
        }
        fn check(&self, input: &[u8]) -> Outcome {
            match input[0] {
                0 => std::process::abort(),
                1 => {
                    // A real SIGSEGV, without undefined behaviour: the process asks for
                    // it. The first one meets std's stack-overflow handler, which finds no
                    // guard page, restores the default action and returns; the next kills.
                    loop {
                        let _ = Command::new("kill")
                            .args(["-SEGV", &std::process::id().to_string()])
                            .status();
                        std::thread::sleep(Duration::from_millis(50));
                    }
                }
                _ => Outcome {
                    calls: 2,
                    problems: Vec::new(),
                },
            }
        }
    }

    const TEST: &str = "isolate::tests::a_child_that_crashes_is_a_crash_with_its_case";

    /// The parent re-executes this very test as its children; a child whose case aborts
    /// or segfaults dies by SIGABRT or SIGSEGV, and the parent bisects the batch to the case, writes its input,
    /// and goes on: every case is run, each aborting one is one crash.
    #[test]
    fn a_child_that_crashes_is_a_crash_with_its_case() {
        let dir = std::env::temp_dir().join("halfcar-fuzz-isolate-test");
        let budget = Budget {
            first: 0,
            cases: 100,
            seconds: None,
            seed: 4,
            only: None,
            case_limit: Duration::from_secs(10),
            findings_dir: dir.clone(),
        };
        let isolation = Isolation {
            test: TEST,
            batch: 32,
        };
        let report = run_with(Arc::new(Crasher), &budget, &isolation, true);
        if is_child() {
            return;
        }
        let kind = |case: u64| Crasher.generate(&mut Rng::new(4, case))[0];
        let crashing: Vec<u64> = (0..100).filter(|case| kind(*case) <= 1).collect();
        // Seed 4 has both kinds, and two neighbours in one batch (93 and 94).
        assert_eq!(crashing, [24, 41, 49, 75, 79, 80, 82, 88, 93, 94]);
        assert_eq!(report.cases, 100, "{}", report.summary());
        assert_eq!(report.crashes, 10, "{}", report.summary());
        assert_eq!(report.calls, 2 * 90);
        assert_eq!((report.hangs, report.wrong), (0, 0));
        let mut found: Vec<u64> = report.findings.iter().map(|f| f.case).collect();
        found.sort_unstable();
        assert_eq!(found, crashing, "{}", report.summary());
        for f in &report.findings {
            let how = if kind(f.case) == 0 {
                "died by signal 6 (SIGABRT)"
            } else {
                "died by signal 11 (SIGSEGV)"
            };
            assert!(f.problem.message.contains(how), "{}", f.problem.message);
            assert_eq!(std::fs::read(&f.input_file).unwrap(), vec![kind(f.case)]);
        }
        let summary = report.summary();
        assert!(
            summary.contains(&format!(
                "reproduce: HALFCAR_FUZZ_SEED=4 HALFCAR_FUZZ_ONLY={}",
                crashing[0]
            )),
            "{summary}"
        );
    }

    #[test]
    fn a_childs_report_is_read_back() {
        let budget = Budget::from_env(1, Path::new("/tmp/f"));
        let text = "running 1 test\ntest t ... halfcar-fuzz-child counts 7 30 0 1 1\n\
                    halfcar-fuzz-child finding 5 Wrong fmi2OK with NaN / twice\n\
                    halfcar-fuzz-child finding 6 Hang the case ran longer\ntest ok\n";
        let report = read_report(text, "t", &budget).unwrap();
        assert_eq!(
            (report.cases, report.calls, report.hangs, report.wrong),
            (7, 30, 1, 1)
        );
        assert_eq!(report.findings.len(), 2);
        assert_eq!(report.findings[0].case, 5);
        assert_eq!(
            report.findings[0].problem.message,
            "fmi2OK with NaN / twice"
        );
        assert_eq!(report.findings[1].problem.kind, Kind::Hang);
        assert!(read_report("running 1 test\n", "t", &budget).is_none());
        assert!(read_report("halfcar-fuzz-child counts 1 2\n", "t", &budget).is_none());
    }
}
