//! One budget bounds all reasoning, grounding included: clingo interrupts a solve but
//! not a grounding, so a grounding with a deadline runs in a thread kept for that (one
//! for the process) and the caller stops waiting at the deadline. The control is then
//! abandoned to that thread, which frees it when its grounding ends; the caller's
//! planner, closer or progressor has lost its control and is made again for the next
//! problem.
//!
//! The abandoned thread holds the clingo lock until its grounding ends, so reasoning
//! after it waits for the lock, and a budgeted wait gives up at its own deadline (see
//! [`Deadline::wait_for_clingo`]): a grounding given up on delays what comes next, it
//! never blocks it past its budget.

use super::PlanError;
use clingo::{Control, Part, Symbol};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex, PoisonError, mpsc};
use std::time::{Duration, Instant};

/// The clingo lock taken: released when dropped, in whatever thread holds it then.
#[must_use = "the lock is released as soon as the guard is dropped"]
pub struct ClingoGuard(());

impl Drop for ClingoGuard {
    fn drop(&mut self) {
        let mut busy = LOCK.busy.lock().unwrap_or_else(PoisonError::into_inner);
        *busy = false;
        LOCK.freed.notify_one();
    }
}

struct Lock {
    busy: Mutex<bool>,
    freed: Condvar,
}

static LOCK: Lock = Lock {
    busy: Mutex::new(false),
    freed: Condvar::new(),
};

/// One lock for everything that makes clingo symbols, in every thread of the process.
///
/// The clingo built here (5.6.2) keeps one table of symbols and strings for the whole
/// process, and making a new one while another thread makes one can corrupt it: the
/// table's mutex lets go of the new entry before its maker has read it
/// (potassco/clingo#641; `reasoner/tests/planning.rs` crashed in about one run in ten
/// while its tests planned in parallel). Parsing a program, grounding, starting a solve
/// and making a symbol or a signature each take this lock for their call; waiting for
/// a solve and reading a model do not, so a search in one thread goes on while another
/// thread grounds. Unlike a mutex's guard, this one may be handed to another thread:
/// a grounding with a deadline takes it here and releases it there.
pub fn clingo_lock() -> ClingoGuard {
    let mut busy = LOCK.busy.lock().unwrap_or_else(PoisonError::into_inner);
    while *busy {
        busy = LOCK
            .freed
            .wait(busy)
            .unwrap_or_else(PoisonError::into_inner);
    }
    *busy = true;
    ClingoGuard(())
}

/// The clingo lock if it is free before `until`.
fn clingo_lock_until(until: Instant) -> Option<ClingoGuard> {
    let mut busy = LOCK.busy.lock().unwrap_or_else(PoisonError::into_inner);
    while *busy {
        let left = until.checked_duration_since(Instant::now())?;
        busy = LOCK
            .freed
            .wait_timeout(busy, left)
            .unwrap_or_else(PoisonError::into_inner)
            .0;
    }
    *busy = true;
    Some(ClingoGuard(()))
}

/// When reasoning must end: never, or when a budget started at some instant runs out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Deadline {
    at: Option<(Instant, Duration)>,
}

impl Deadline {
    /// No deadline: grounding runs in the caller's thread, as long as it takes.
    pub const NEVER: Deadline = Deadline { at: None };

    /// The end of `budget` from now.
    pub fn after(budget: Duration) -> Deadline {
        Deadline::from(Instant::now(), budget)
    }

    /// The end of `budget` from `start`.
    pub fn from(start: Instant, budget: Duration) -> Deadline {
        Deadline {
            at: start.checked_add(budget).map(|end| (end, budget)),
        }
    }

    /// Whether there is no deadline.
    pub fn is_never(&self) -> bool {
        self.at.is_none()
    }

    /// The whole budget, for the sentence that says it ran out (zero for none).
    pub fn budget(&self) -> Duration {
        self.at.map_or(Duration::ZERO, |(_, b)| b)
    }

    /// Whether the time is up.
    pub fn passed(&self) -> bool {
        self.at.is_some_and(|(end, _)| Instant::now() >= end)
    }

    /// The time left (all the time there is without a deadline).
    pub fn left(&self) -> Duration {
        self.at.map_or(Duration::MAX, |(end, _)| {
            end.saturating_duration_since(Instant::now())
        })
    }

    /// The error of a budget that ran out while `doing` something.
    pub fn out_of_time(&self, doing: &'static str) -> PlanError {
        PlanError::OutOfTime {
            budget: self.budget(),
            doing,
        }
    }

    /// Waits until no other thread holds the clingo lock (a grounding given up on
    /// still runs), within the deadline: the error when the time runs out first.
    pub fn wait_for_clingo(&self) -> Result<(), PlanError> {
        match self.at {
            None => drop(clingo_lock()),
            Some((end, _)) => {
                let free = clingo_lock_until(end);
                drop(free.ok_or_else(|| self.out_of_time("waiting for clingo"))?);
            }
        }
        Ok(())
    }
}

/// How many groundings given up on still run.
static ABANDONED: AtomicUsize = AtomicUsize::new(0);

/// Whether a grounding given up on still runs in its thread. A process must not end
/// normally then: clingo's static tables are destroyed at exit while that thread still
/// uses them; the binary ends with `_exit` instead.
pub fn grounding_abandoned() -> bool {
    ABANDONED.load(Ordering::SeqCst) > 0
}

/// A control moved to the thread that grounds it.
struct Moved(Control);

// SAFETY: a clingo control has no tie to the thread that made it; it only must not be
// used by two threads at once. It is moved whole to the grounding thread and back (or
// freed there), and never touched by the sender in between.
#[allow(unsafe_code)]
unsafe impl Send for Moved {}

/// Grounds `parts` (each a part's name and its arguments) of the control in `ctl`,
/// under the clingo lock, within `deadline`. When the time runs out first the control
/// is abandoned (`ctl` is left empty) and the error is [`PlanError::OutOfTime`]; when
/// it runs out before grounding began (while waiting for the lock, or before the call),
/// `ctl` is left as it was.
pub(crate) fn ground_within(
    ctl: &mut Option<Control>,
    parts: &[(&str, Vec<Symbol>)],
    deadline: Deadline,
) -> Result<(), PlanError> {
    let Some((end, _)) = deadline.at else {
        let parts = make_parts(parts)?;
        let c = ctl.as_mut().ok_or_else(no_control)?;
        let _lock = clingo_lock();
        return Ok(c.ground(&parts)?);
    };
    // No time left: a grounding started now would only be given up on at once.
    if deadline.passed() {
        return Err(deadline.out_of_time("grounding"));
    }
    let Some(guard) = clingo_lock_until(end) else {
        return Err(deadline.out_of_time("waiting for clingo"));
    };
    let owned: Vec<(String, Vec<Symbol>)> = parts
        .iter()
        .map(|(name, args)| (name.to_string(), args.clone()))
        .collect();
    let moved = Moved(ctl.take().ok_or_else(no_control)?);
    // A rendezvous: the grounded control is handed over only to a caller still waiting
    // for it; given up on, it is freed in the grounding thread, still under the lock.
    let (tx, rx) = mpsc::sync_channel::<(Moved, Result<(), PlanError>)>(0);
    hand_over(Job {
        ctl: moved,
        parts: owned,
        guard,
        reply: tx,
    })?;
    match rx.recv_timeout(end.saturating_duration_since(Instant::now())) {
        Ok((Moved(c), result)) => {
            *ctl = Some(c);
            result
        }
        Err(mpsc::RecvTimeoutError::Timeout) => {
            // Counted before the receiver is dropped, so before the thread can see
            // that it was given up on and count it off.
            ABANDONED.fetch_add(1, Ordering::SeqCst);
            drop(rx);
            Err(deadline.out_of_time("grounding"))
        }
        Err(mpsc::RecvTimeoutError::Disconnected) => Err(PlanError::Clingo(
            "the grounding thread ended without its control".into(),
        )),
    }
}

/// A grounding for the grounding thread: the control, its parts, the clingo lock taken
/// for it, and where to hand the control back.
struct Job {
    ctl: Moved,
    parts: Vec<(String, Vec<Symbol>)>,
    guard: ClingoGuard,
    reply: mpsc::SyncSender<(Moved, Result<(), PlanError>)>,
}

impl Job {
    fn run(self) {
        let Job {
            mut ctl,
            parts,
            guard,
            reply,
        } = self;
        let result = grounded(&mut ctl.0, &parts);
        if let Err(mpsc::SendError(abandoned)) = reply.send((ctl, result)) {
            drop(abandoned);
            ABANDONED.fetch_sub(1, Ordering::SeqCst);
        }
        drop(guard);
    }
}

/// The one thread that grounds with a deadline, started when first needed and kept:
/// starting a thread for each grounding cost more than the grounding on a busy machine
/// (`budget_checks` in `reasoner/benches/planning.rs`). One is enough, as a grounding
/// holds the clingo lock: the next waits for it anyway.
static GROUNDER: Mutex<Option<mpsc::Sender<Job>>> = Mutex::new(None);

/// Gives a job to the grounding thread, starting it if there is none (or it ended).
fn hand_over(job: Job) -> Result<(), PlanError> {
    let mut grounder = GROUNDER.lock().unwrap_or_else(PoisonError::into_inner);
    let job = match grounder.as_ref() {
        Some(tx) => match tx.send(job) {
            Ok(()) => return Ok(()),
            // The thread ended (a grounding panicked): another is started.
            Err(mpsc::SendError(job)) => job,
        },
        None => job,
    };
    let (tx, rx) = mpsc::channel::<Job>();
    std::thread::Builder::new()
        .name("clingo-ground".into())
        .spawn(move || rx.into_iter().for_each(Job::run))
        .map_err(|e| PlanError::Clingo(format!("could not start a thread to ground in: {e}")))?;
    tx.send(job)
        .map_err(|_| PlanError::Clingo("the grounding thread ended at once".into()))?;
    *grounder = Some(tx);
    Ok(())
}

fn grounded(ctl: &mut Control, parts: &[(String, Vec<Symbol>)]) -> Result<(), PlanError> {
    let parts: Vec<(&str, Vec<Symbol>)> =
        parts.iter().map(|(n, a)| (n.as_str(), a.clone())).collect();
    Ok(ctl.ground(&make_parts(&parts)?)?)
}

fn make_parts(parts: &[(&str, Vec<Symbol>)]) -> Result<Vec<Part>, PlanError> {
    parts
        .iter()
        .map(|(name, args)| Ok(Part::new(name, args.clone())?))
        .collect()
}

fn no_control() -> PlanError {
    PlanError::Clingo("an earlier solve or grounding failed; make a new planner".into())
}
