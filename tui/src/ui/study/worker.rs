//! The study's worker: [`Sweep::run`] on a thread of its own, so that the UI answers keys
//! while designs are analysed. Results come back through a channel in design order; the
//! UI drains it with [`Worker::poll`] on each tick. Cancelling sets the run's flag: no
//! design starts after it, the ones in flight finish and are still handed over.
//!
//! The worker never touches the terminal and holds no UI state.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{self, Receiver, TryRecvError};

use halfcar_core::sweep::{Completion, DesignResult, Profiles, Sweep, SweepOptions};

/// What the worker thread sends.
enum Message {
    Design(Box<DesignResult>),
    Ended(Completion),
}

/// A running (or ended) study.
pub struct Worker {
    cancel: Arc<AtomicBool>,
    done: Arc<AtomicUsize>,
    total: usize,
    receive: Receiver<Message>,
    ended: Option<Completion>,
}

impl Worker {
    /// Starts analysing every design of `sweep`.
    pub fn start(sweep: Sweep, profiles: Profiles, options: SweepOptions) -> Self {
        let cancel = Arc::new(AtomicBool::new(false));
        let done = Arc::new(AtomicUsize::new(0));
        let (send, receive) = mpsc::channel();
        let total = sweep.len();
        let (thread_cancel, thread_done) = (Arc::clone(&cancel), Arc::clone(&done));
        std::thread::spawn(move || {
            let completion = sweep.run(
                0..sweep.len(),
                &profiles,
                &options,
                &thread_cancel,
                &thread_done,
                |result| {
                    // Nobody listens any more (the view started another study): stop.
                    if send.send(Message::Design(Box::new(result))).is_err() {
                        thread_cancel.store(true, Ordering::Relaxed);
                    }
                },
            );
            let _ = send.send(Message::Ended(completion));
        });
        Self {
            cancel,
            done,
            total,
            receive,
            ended: None,
        }
    }

    /// Asks the run to stop; designs in flight finish.
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    /// The results that arrived since the last call, in design order.
    pub fn poll(&mut self) -> Vec<DesignResult> {
        let mut results = Vec::new();
        loop {
            match self.receive.try_recv() {
                Ok(Message::Design(r)) => results.push(*r),
                Ok(Message::Ended(c)) => self.ended = Some(c),
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => {
                    // The thread ended without its last word: it panicked. What arrived
                    // stands; the run counts as cancelled there.
                    self.ended
                        .get_or_insert(Completion::Cancelled { handed: 0 });
                    break;
                }
            }
        }
        results
    }

    /// Blocks until the run ends and returns every result not yet polled.
    pub fn wait(&mut self) -> Vec<DesignResult> {
        let mut results = Vec::new();
        while self.ended.is_none() {
            match self.receive.recv() {
                Ok(Message::Design(r)) => results.push(*r),
                Ok(Message::Ended(c)) => self.ended = Some(c),
                Err(_) => {
                    self.ended = Some(Completion::Cancelled { handed: 0 });
                }
            }
        }
        results
    }

    /// Designs finished so far (some may still be on their way through the channel).
    pub fn done(&self) -> usize {
        self.done.load(Ordering::Relaxed)
    }

    /// Designs in the study.
    pub fn total(&self) -> usize {
        self.total
    }

    /// How the run ended, once it has.
    pub fn ended(&self) -> Option<Completion> {
        self.ended
    }
}

impl std::fmt::Debug for Worker {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Worker")
            .field("done", &self.done())
            .field("total", &self.total)
            .field("ended", &self.ended)
            .finish_non_exhaustive()
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        // A replaced or dropped study must not keep the cores busy.
        self.cancel();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use halfcar_core::Parameters;

    #[test]
    fn every_design_arrives_in_order_and_the_run_ends_complete() {
        let sweep = Sweep::parse(Parameters::default(), &["front.damping=500:2000:7"]).unwrap();
        let mut worker = Worker::start(sweep, Profiles::new(), SweepOptions::default());
        let mut results = worker.poll();
        results.extend(worker.wait());
        assert_eq!(worker.ended(), Some(Completion::Complete));
        let indices: Vec<usize> = results.iter().map(|r| r.index).collect();
        assert_eq!(indices, (0..7).collect::<Vec<_>>());
        assert_eq!(worker.done(), 7);
    }

    #[test]
    fn a_cancelled_run_ends_early_with_a_prefix() {
        let sweep = Sweep::parse(Parameters::default(), &["front.damping=500:2000:5000"]).unwrap();
        let mut worker = Worker::start(sweep, Profiles::new(), SweepOptions::default());
        worker.cancel();
        let results = worker.wait();
        let Some(Completion::Cancelled { handed }) = worker.ended() else {
            panic!("{:?}", worker.ended());
        };
        assert_eq!(handed, results.len());
        assert!(handed < 5000);
        assert!(results.iter().enumerate().all(|(i, r)| r.index == i));
    }
}
