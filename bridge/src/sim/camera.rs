//! A camera on the simulated robot faster than the simulator's steps: any thread may
//! take a picture with it, and a [`Stream`] publishes its pictures on the robot's
//! percept key (from the node's session) at a rate of its own, as a robot whose perception runs at a kilohertz
//! would. For load tests of the executive (`steward soak`).

use super::engine::Sim;
use super::node::lock;
use crate::error::BridgeError;
use crate::wire::convert::percept_to_wire;
use crate::wire::{self, PerceptMsg, WIRE_VERSION};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};
use steward_core::robot::Percept;
use zenoh::{Session, Wait};

/// A camera on the simulated robot that any thread may take pictures with.
#[derive(Clone)]
pub struct FastCamera(Arc<Mutex<Sim>>);

impl FastCamera {
    pub(super) fn new(sim: Arc<Mutex<Sim>>) -> FastCamera {
        FastCamera(sim)
    }

    /// What the robot sees now (see [`Sim::glimpse`]).
    pub fn glimpse(&self) -> Percept {
        lock(&self.0).glimpse()
    }

    /// Publishes a picture `rate` times a second on `key` of `session`, from a thread of
    /// its own, until the stream is stopped.
    pub fn stream(&self, session: &Session, key: &str, rate: f64) -> Result<Stream, BridgeError> {
        if !(rate.is_finite() && rate > 0.0) {
            return Err(BridgeError::Invalid {
                what: "the camera's rate".into(),
                message: format!("{rate} pictures a second; it must be above 0"),
            });
        }
        let key = key.to_string();
        let publisher = session
            .declare_publisher(key.clone())
            .wait()
            .map_err(|e| BridgeError::zenoh(format!("declaring a publisher on {key}"), e))?;
        let stop = Arc::new(AtomicBool::new(false));
        let published = Arc::new(AtomicU64::new(0));
        let (stopping, count, camera) = (stop.clone(), published.clone(), self.clone());
        let period = Duration::from_secs_f64(1.0 / rate);
        let thread = std::thread::Builder::new()
            .name("fast-camera".into())
            .spawn(move || {
                let start = Instant::now();
                let mut n: u32 = 0;
                while !stopping.load(Ordering::Relaxed) {
                    // Paced from the start, so that the rate holds on average even when
                    // a sleep overshoots.
                    let due = start + period.saturating_mul(n);
                    let now = Instant::now();
                    if due > now {
                        std::thread::sleep(due - now);
                    }
                    let msg = PerceptMsg {
                        v: WIRE_VERSION,
                        body: percept_to_wire(&camera.glimpse()),
                    };
                    publisher
                        .put(wire::encode(&msg))
                        .wait()
                        .map_err(|e| BridgeError::zenoh(format!("publishing on {key}"), e))?;
                    count.fetch_add(1, Ordering::Relaxed);
                    n = n.saturating_add(1);
                }
                Ok(())
            })
            .map_err(|e| BridgeError::Invalid {
                what: "the camera".into(),
                message: format!("cannot start its thread: {e}"),
            })?;
        Ok(Stream {
            stop,
            published,
            thread: Some(thread),
        })
    }
}

/// A camera publishing at its rate; it stops when stopped or dropped.
pub struct Stream {
    stop: Arc<AtomicBool>,
    published: Arc<AtomicU64>,
    thread: Option<JoinHandle<Result<(), BridgeError>>>,
}

impl Stream {
    /// Pictures published so far.
    pub fn published(&self) -> u64 {
        self.published.load(Ordering::Relaxed)
    }

    /// Stops publishing, and says whether publishing went wrong; returns the count.
    pub fn stop(mut self) -> Result<u64, BridgeError> {
        self.stop.store(true, Ordering::Relaxed);
        match self.thread.take().map(JoinHandle::join) {
            Some(Ok(r)) => r.map(|()| self.published()),
            Some(Err(_)) => Err(BridgeError::Invalid {
                what: "the camera".into(),
                message: "its thread panicked".into(),
            }),
            None => Ok(self.published()),
        }
    }
}

impl Drop for Stream {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}
