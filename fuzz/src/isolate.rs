//! The FMU targets' long runs in child processes: a segfault or an abort inside an FMU's C
//! functions ends only the child, and the parent reports it as a crash with its case; a
//! child that stops answering is killed, and the parent reports a hang with its case.
//!
//! The parent (`cargo xtask fuzz` sets [`ISOLATE`]) re-executes its own test binary, the
//! same test, once per batch of cases (sized to take about a second), with the batch's
//! case range in [`CHILD_RANGE`]. The child runs the batch in process with [`run`] (its
//! watchdog still bounds every case) and prints its counts and findings as lines the
//! parent reads. A child that dies without them (a signal, an abort, an exit from inside
//! the FMU) is bisected: each half of its batch is run in a fresh child until one case
//! crashes alone; that case is the finding, its input is written under the findings folder
//! as the reproducer, and the run goes on with the next batch. A crash that no single case
//! makes alone (it needs an earlier case of the same process) is reported for the whole
//! batch.
//!
//! The parent never waits for a child without a deadline of its own, because a child can
//! fail to report a hang: stopped by a signal (which stops its watchdog too), a case that
//! holds a lock the report needs, a call blocked in the kernel. The deadline is twice what
//! the child should take at the pace of the last child that reported, plus one case limit
//! and a margin, and never more than what is left of the run's time plus those two. A
//! child past it is killed and reaped, and its batch is bisected as a crash's is, down to
//! the case that hangs alone, which is reported as a hang with its reproducer. Its stdout
//! and stderr are read on threads while the parent waits, so a child that fills a pipe
//! does not stall.
//!
//! Without [`ISOLATE`] (the smoke runs of `cargo test`) and for `HALFCAR_FUZZ_ONLY` (a
//! reproduction, which should crash where it can be debugged) the cases run in process.

use std::io::Read;
use std::ops::Range;
use std::path::Path;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::mpsc::{self, Receiver};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};

use crate::engine::{Budget, Kind, Problem, Report, Rng, Target, run};

/// Set to `1` by `cargo xtask fuzz`: run the cases in child processes.
pub const ISOLATE: &str = "HALFCAR_FUZZ_ISOLATE";

/// Set by the parent in a child's environment: the child's cases, as `first..end`.
pub const CHILD_RANGE: &str = "HALFCAR_FUZZ_CHILD_RANGE";

/// Cases of the first child. A child costs tens of milliseconds to start (the state
/// targets run their corpus scripts first), so later batches are sized to take about
/// [`CHILD_SECONDS`]; a crash costs two children per halving to bisect, and a hang as
/// many, one of which runs to its deadline.
pub const BATCH: u64 = 200;

/// What a child's batch should take, once the first one has shown the target's speed.
const CHILD_SECONDS: f64 = 1.0;

/// The largest batch: bisecting it takes 17 halvings.
const MAX_BATCH: u64 = 100_000;

/// What the parent allows a child beyond twice its expected time and one case limit: the
/// start of a process and its corpus on a machine busy with other work.
pub const MARGIN: Duration = Duration::from_secs(2);

/// What a child is expected to take before any child has reported: the first batch is
/// sized to take well under a second, so this is generous.
const UNMEASURED_SECONDS: f64 = 5.0;

/// The most of a child's stdout kept (its end, where the report is), and of its stderr.
const STDOUT_KEPT: usize = 1 << 20;
const STDERR_KEPT: usize = 64 << 10;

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
    /// Time allowed a child beyond twice its expected time and one case limit
    /// ([`MARGIN`]).
    pub margin: Duration,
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
    let isolation = Isolation {
        test,
        batch: BATCH,
        margin: MARGIN,
    };
    run_with(target, budget, &isolation, isolate)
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
    /// It ended, or was killed, before it could.
    Failed(Failure),
}

/// Why a child gave no report.
struct Failure {
    /// Crash: it died. Hang: the parent killed it at its deadline.
    kind: Kind,
    /// What happened to it, to follow "the child process": "died by signal 11 (SIGSEGV)",
    /// with the end of what it wrote to stderr.
    why: String,
}

/// How fast the target ran in the last child that reported, from which the parent
/// expects the next child's time.
#[derive(Clone, Copy)]
struct Pace {
    /// Wall-clock time of that child, s, its start included.
    seconds: f64,
    /// Cases it ran.
    cases: u64,
}

/// How long the parent waits for a child of `cases` cases that has `left` seconds of the
/// run to use (None: no time limit): twice the time expected at `pace` (a smaller child is
/// allowed what the measured one took, since its start does not shrink with its cases),
/// plus one case limit, since the child's own watchdog reports a case only once it has run that
/// long, plus the margin. A child with a time limit starts no case after it, so it never
/// needs more than that limit plus the same two.
fn deadline(
    pace: Option<Pace>,
    cases: u64,
    left: Option<f64>,
    budget: &Budget,
    isolation: &Isolation,
) -> Duration {
    let expected = pace.map_or(UNMEASURED_SECONDS, |p| {
        p.seconds * (cases as f64 / p.cases.max(1) as f64).max(1.0)
    });
    let allowance = budget.case_limit.as_secs_f64() + isolation.margin.as_secs_f64();
    let mut seconds = 2.0 * expected + allowance;
    if let Some(left) = left {
        seconds = seconds.min(left.max(0.0) + allowance);
    }
    Duration::from_secs_f64(seconds)
}

/// The parent's part: batches of cases in children until the budget is spent.
fn parent(target: &dyn Target, budget: &Budget, isolation: &Isolation) -> Report {
    let start = Instant::now();
    let mut report = Report::empty(target.name(), budget.seed);
    let end = budget.first.saturating_add(budget.cases);
    let mut next = budget.first;
    let mut batch = isolation.batch.max(1);
    let mut pace = None;
    while next < end {
        let left = budget.seconds.map(|s| s - start.elapsed().as_secs_f64());
        if left.is_some_and(|s| s <= 0.0) {
            break;
        }
        let range = next..next.saturating_add(batch).min(end);
        let started = Instant::now();
        let limit = deadline(pace, range.end - range.start, left, budget, isolation);
        match spawn(target.name(), budget, isolation, &range, left, limit) {
            Batch::Reported(child) => {
                let took = started.elapsed().as_secs_f64();
                if child.cases > 0 && took > 0.0 {
                    let sized = (child.cases as f64 * CHILD_SECONDS / took) as u64;
                    batch = sized.clamp(isolation.batch.max(1), MAX_BATCH);
                    pace = Some(Pace {
                        seconds: took,
                        cases: child.cases,
                    });
                }
                // A child stops early only at its time limit or at a hang.
                next = range.start + child.cases.max(1);
                let stop = child.cases == 0;
                merge(&mut report, child);
                if stop {
                    break;
                }
            }
            Batch::Failed(failure) => {
                let bisection = Bisection {
                    target,
                    budget,
                    isolation,
                    pace,
                };
                bisection.bisect(range.clone(), &failure, &mut report);
                next = range.end;
            }
        }
    }
    report.elapsed = start.elapsed();
    report
}

/// What bisecting a batch whose child gave no report needs. Its children run without a
/// time limit, since every case of the batch must be judged, each with the deadline that
/// `pace` gives it.
struct Bisection<'a> {
    target: &'a dyn Target,
    budget: &'a Budget,
    isolation: &'a Isolation,
    pace: Option<Pace>,
}

impl Bisection<'_> {
    /// Runs the halves of `range`, whose child gave no report as `failure` says, each in a
    /// fresh child, down to the one case that crashes or hangs alone; records it (or the
    /// whole range, if no half fails).
    fn bisect(&self, range: Range<u64>, failure: &Failure, report: &mut Report) {
        if range.end - range.start == 1 {
            report.cases += 1;
            let message = format!("the child process {}", failure.why);
            self.record(range.start, failure.kind, &message, report);
            return;
        }
        let middle = range.start + (range.end - range.start) / 2;
        let mut any = false;
        for half in [range.start..middle, middle..range.end] {
            let cases = half.end - half.start;
            let limit = deadline(self.pace, cases, None, self.budget, self.isolation);
            let name = self.target.name();
            match spawn(name, self.budget, self.isolation, &half, None, limit) {
                Batch::Reported(child) => merge(report, child),
                Batch::Failed(failure) => {
                    any = true;
                    self.bisect(half, &failure, report);
                }
            }
        }
        if !any {
            let alone = match failure.kind {
                Kind::Hang => {
                    "hangs alone: the hang needs an earlier case of the same process, or \
                     the batch is slower than the parent allows it"
                }
                Kind::Crash | Kind::Wrong => {
                    "crashes alone: the crash needs an earlier case of the same process"
                }
            };
            let message = format!(
                "the child process running cases {}..{} {}, but no half of them {alone}",
                range.start, range.end, failure.why
            );
            // Its cases are counted already, by the halves' children.
            self.record(range.start, failure.kind, &message, report);
        }
    }

    /// Records a crash or a hang of `case`, with its input written as the reproducer.
    fn record(&self, case: u64, kind: Kind, message: &str, report: &mut Report) {
        let input = self.target.generate(&mut Rng::new(self.budget.seed, case));
        let problem = Problem {
            kind,
            message: message.to_string(),
        };
        report.record(case, problem, &input, &self.budget.findings_dir);
    }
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

/// Runs one child on `range`, with `seconds` left of the run (None: no time limit), and
/// kills it if it has not ended after `limit`.
fn spawn(
    target: &'static str,
    budget: &Budget,
    isolation: &Isolation,
    range: &Range<u64>,
    seconds: Option<f64>,
    limit: Duration,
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
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    match seconds {
        Some(s) => command.env("HALFCAR_FUZZ_SECONDS", s.max(1e-3).to_string()),
        None => command.env_remove("HALFCAR_FUZZ_SECONDS"),
    };
    let started = Instant::now();
    let mut child = command
        .spawn()
        .unwrap_or_else(|e| panic!("the fuzz run cannot start a child process: {e}"));
    let stdout = Tail::read(child.stdout.take(), STDOUT_KEPT);
    let stderr = Tail::read(child.stderr.take(), STDERR_KEPT);
    let status = wait(&mut child, started + limit);
    let took = started.elapsed().as_secs_f64();
    // A grandchild may hold the pipes open after the child is gone: what was read by then
    // is what the child wrote, so the parent takes it without waiting long for the end.
    let grace = Instant::now() + Duration::from_millis(200);
    let stdout = stdout.finish(grace);
    let stderr = stderr.finish(grace);
    // A child that printed its counts had judged all its cases, even if it was killed
    // while it ended: the report stands.
    if let Some(report) = read_report(&String::from_utf8_lossy(&stdout), target, budget) {
        return Batch::Reported(report);
    }
    let stderr = String::from_utf8_lossy(&stderr);
    let last = stderr
        .lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .map(|l| format!(" (stderr: {})", l.chars().take(200).collect::<String>()))
        .unwrap_or_default();
    let failure = match status {
        Some(status) => Failure {
            kind: Kind::Crash,
            why: format!("{}{last}", death(status)),
        },
        None => Failure {
            kind: Kind::Hang,
            why: format!(
                "was killed by the parent after {took:.1} s, with no report from the child \
                 (its own watchdog would have reported a case past the {:.1} s case limit: \
                 the child was stopped, deadlocked or blocked where it could not){last}",
                budget.case_limit.as_secs_f64()
            ),
        },
    };
    Batch::Failed(failure)
}

/// Waits for `child` until `deadline`; past it, kills and reaps it. The exit status, or
/// None when the parent killed it.
fn wait(child: &mut Child, deadline: Instant) -> Option<ExitStatus> {
    // Polls, from every millisecond to every 10 ms: most children end within tens of
    // milliseconds, and std has no wait with a timeout.
    let mut pause = Duration::from_millis(1);
    loop {
        match child.try_wait() {
            Ok(Some(status)) => return Some(status),
            Ok(None) => {}
            Err(e) => panic!("the fuzz run cannot wait for its child process: {e}"),
        }
        let now = Instant::now();
        if now >= deadline {
            // An error here means the child has just ended on its own; it is reaped
            // either way, and its report, if it printed one, still counts.
            let _ = child.kill();
            let status = child.wait().ok()?;
            // It may have ended on its own between the last look and the kill: then it
            // is judged by how it ended.
            #[cfg(unix)]
            {
                use std::os::unix::process::ExitStatusExt as _;
                if status.signal() != Some(9) {
                    return Some(status);
                }
            }
            #[cfg(not(unix))]
            let _ = status;
            return None;
        }
        std::thread::sleep(pause.min(deadline - now));
        pause = (pause * 2).min(Duration::from_millis(10));
    }
}

/// The end of what a child writes to one pipe, read on a thread of its own so that the
/// child never blocks on a full pipe while the parent waits for it.
struct Tail {
    bytes: Arc<Mutex<Vec<u8>>>,
    /// Disconnected once the thread has read to the end of the pipe.
    done: Receiver<()>,
}

impl Tail {
    /// Starts reading `pipe`, keeping at least its last `kept` bytes.
    fn read(pipe: Option<impl Read + Send + 'static>, kept: usize) -> Self {
        let bytes = Arc::new(Mutex::new(Vec::new()));
        let (ended, done) = mpsc::channel::<()>();
        if let Some(mut pipe) = pipe {
            let bytes = Arc::clone(&bytes);
            std::thread::spawn(move || {
                // Dropped when the thread ends, which is what `done` waits for.
                let _ended = ended;
                let mut chunk = vec![0u8; 64 << 10];
                // A read error ends the pipe as its end does: the child is gone or going.
                while let Ok(n @ 1..) = pipe.read(&mut chunk) {
                    let mut bytes = bytes.lock().unwrap_or_else(PoisonError::into_inner);
                    keep_end(&mut bytes, &chunk[..n], kept);
                }
            });
        }
        Self { bytes, done }
    }

    /// What was read, once the pipe has ended or at `until`, whichever comes first.
    fn finish(self, until: Instant) -> Vec<u8> {
        let _ = self
            .done
            .recv_timeout(until.saturating_duration_since(Instant::now()));
        std::mem::take(&mut *self.bytes.lock().unwrap_or_else(PoisonError::into_inner))
    }
}

/// Appends `chunk` to `bytes` and, once they hold more than twice `kept`, drops all but
/// the last `kept` (so that the copy costs once per `kept` bytes read).
fn keep_end(bytes: &mut Vec<u8>, chunk: &[u8], kept: usize) {
    bytes.extend_from_slice(chunk);
    if bytes.len() > 2 * kept {
        bytes.drain(..bytes.len() - kept);
    }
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
            margin: MARGIN,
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

    /// How [`Stuck`]'s one case blocks where the child's own watchdog cannot report it.
    #[derive(Clone, Copy)]
    enum Block {
        /// The child stops itself with SIGSTOP: every thread, its watchdog too, stands
        /// still until the parent kills it.
        Stop,
        /// The case holds the lock of stdout for ever: the watchdog reports the case, but
        /// the child's report is never printed.
        HoldStdout,
    }

    /// A target (test only) whose case `case` blocks as `how` says, and whose other cases
    /// each print 128 KiB to stdout, more than a pipe holds, so that a parent that does not
    /// read while it waits stalls them.
    struct Stuck {
        case: u64,
        seed: u64,
        how: Block,
    }
    impl Target for Stuck {
        fn name(&self) -> &'static str {
            "stuck"
        }
        fn generate(&self, rng: &mut Rng) -> Vec<u8> {
            rng.next_u64().to_le_bytes().to_vec()
        }
        fn check(&self, input: &[u8]) -> Outcome {
            if input == self.generate(&mut Rng::new(self.seed, self.case)) {
                match self.how {
                    Block::Stop => {
                        let _ = Command::new("kill")
                            .args(["-STOP", &std::process::id().to_string()])
                            .status();
                    }
                    Block::HoldStdout => {
                        let _stdout = std::io::stdout().lock();
                        loop {
                            std::thread::sleep(Duration::from_secs(3600));
                        }
                    }
                }
            }
            println!("{}", "x".repeat(128 * 1024));
            Outcome {
                calls: 1,
                problems: Vec::new(),
            }
        }
    }

    /// Runs [`Stuck`] blocking at case 6 of 8 as `how` says through the isolated parent
    /// (from the test `test`, which its children re-execute) and checks that the run ends
    /// soon with that one case as a hang, reported and written like a crash.
    fn a_stuck_child_is_killed(how: Block, test: &'static str, folder: &str) {
        const CASE: u64 = 6;
        let seed = 9;
        let owner = if is_child() {
            std::os::unix::process::parent_id()
        } else {
            std::process::id()
        };
        let budget = Budget {
            first: 0,
            cases: 8,
            seconds: None,
            seed,
            only: None,
            case_limit: Duration::from_millis(200),
            // One folder per parent, shared with its children (whose watchdog may write the
            // same reproducer), so that runs of this test at the same time do not meet.
            findings_dir: std::env::temp_dir().join(format!("{folder}-{owner}")),
        };
        // A child here takes tens of milliseconds: this margin keeps a busy machine from
        // passing for a hang, and the test short (three children are killed: the one of
        // cases 4..8, then of 6..8 and 6..7).
        let isolation = Isolation {
            test,
            batch: 4,
            margin: Duration::from_millis(750),
        };
        let target = Arc::new(Stuck {
            case: CASE,
            seed,
            how,
        });
        if is_child() {
            run_with(target, &budget, &isolation, true);
            return;
        }
        // A reproducer left by an earlier process of the same id must not pass for this one's.
        let _ = std::fs::remove_dir_all(&budget.findings_dir);
        // On a thread, so that a parent that waits for ever fails the test instead.
        let started = Instant::now();
        let (done, finished) = std::sync::mpsc::channel();
        let runner = {
            let target = Arc::clone(&target);
            let budget = budget.clone();
            std::thread::spawn(move || {
                let _ = done.send(run_with(target, &budget, &isolation, true));
            })
        };
        let report = finished
            .recv_timeout(Duration::from_secs(30))
            .expect("the parent ends within 30 s");
        runner.join().unwrap();
        println!("{}", report.summary());
        assert!(
            started.elapsed() < Duration::from_secs(20),
            "{}",
            report.summary()
        );
        assert_eq!(report.cases, 8, "{}", report.summary());
        assert_eq!(report.calls, 7, "{}", report.summary());
        assert_eq!(
            (report.hangs, report.crashes, report.wrong),
            (1, 0, 0),
            "{}",
            report.summary()
        );
        assert_eq!(report.findings.len(), 1, "{}", report.summary());
        let found = &report.findings[0];
        assert_eq!(found.case, CASE);
        assert_eq!(found.problem.kind, Kind::Hang);
        let message = &found.problem.message;
        assert!(message.contains("killed by the parent after"), "{message}");
        assert!(message.contains("no report"), "{message}");
        assert_eq!(
            std::fs::read(&found.input_file).unwrap(),
            target.generate(&mut Rng::new(seed, CASE))
        );
        let summary = report.summary();
        assert!(summary.contains(" 1 hangs"), "{summary}");
        assert!(
            summary.contains(&format!(
                "HALFCAR_FUZZ_SEED={seed} HALFCAR_FUZZ_ONLY={CASE}"
            )),
            "{summary}"
        );
        let _ = std::fs::remove_dir_all(&budget.findings_dir);
    }

    /// A child stopped by a signal (its watchdog stopped with it) is killed at the
    /// parent's deadline and bisected to the case, which is one hang.
    #[test]
    fn a_child_stopped_by_a_signal_is_a_hang_with_its_case() {
        a_stuck_child_is_killed(
            Block::Stop,
            "isolate::tests::a_child_stopped_by_a_signal_is_a_hang_with_its_case",
            "halfcar-fuzz-isolate-stop-test",
        );
    }

    /// A case that holds a lock the child's report needs (its watchdog sees the hang but
    /// cannot print it) is killed at the parent's deadline and bisected to one hang.
    #[test]
    fn a_child_that_cannot_print_its_report_is_a_hang_with_its_case() {
        a_stuck_child_is_killed(
            Block::HoldStdout,
            "isolate::tests::a_child_that_cannot_print_its_report_is_a_hang_with_its_case",
            "halfcar-fuzz-isolate-stdout-test",
        );
    }

    #[test]
    fn a_childs_deadline_follows_the_pace_and_the_time_left() {
        let budget = Budget {
            case_limit: Duration::from_secs(10),
            ..Budget::from_env(1, Path::new("/tmp/f"))
        };
        let isolation = Isolation {
            test: "t",
            batch: 200,
            margin: MARGIN,
        };
        let seconds =
            |pace, cases, left| deadline(pace, cases, left, &budget, &isolation).as_secs_f64();
        let pace = Some(Pace {
            seconds: 0.5,
            cases: 1000,
        });
        // Twice the expected time, one case limit, the margin.
        assert!((seconds(pace, 4000, None) - (2.0 * 2.0 + 10.0 + 2.0)).abs() < 1e-9);
        // A smaller child is allowed what the measured one took.
        assert!((seconds(pace, 10, None) - (2.0 * 0.5 + 10.0 + 2.0)).abs() < 1e-9);
        assert!((seconds(None, 200, None) - (2.0 * 5.0 + 10.0 + 2.0)).abs() < 1e-9);
        // Never more than the time left, plus one case limit and the margin.
        assert!((seconds(pace, 4000, Some(1.5)) - (1.5 + 10.0 + 2.0)).abs() < 1e-9);
        assert!((seconds(pace, 4000, Some(-3.0)) - (10.0 + 2.0)).abs() < 1e-9);
    }

    #[test]
    fn only_the_end_of_a_long_output_is_kept() {
        let mut bytes = Vec::new();
        for i in 0..100u8 {
            keep_end(&mut bytes, &[i; 10], 50);
            assert!(bytes.len() <= 100 + 10, "{}", bytes.len());
        }
        assert!(bytes.len() >= 50);
        assert_eq!(bytes[bytes.len() - 10..], [99; 10]);
        assert_eq!(bytes[bytes.len() - 50..bytes.len() - 40], [95; 10]);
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
