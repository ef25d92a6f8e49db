//! The simulator as a Zenoh node: it subscribes to requests, cancellations and speech,
//! publishes results, percepts and what people say, answers world queries, and holds
//! the liveliness token. One thread steps the simulation, paced to `speed` times the
//! wall clock, and reads what arrives between steps.

use super::camera::{FastCamera, Stream};
use super::engine::{Output, Sim};
use super::{SimConfig, world_to_wire};
use crate::config::BridgeConfig;
use crate::error::BridgeError;
use crate::keys::Keys;
use crate::wire::convert::{
    heard_to_wire, percept_to_wire, progress_to_wire, report_to_wire, request_from_wire,
    state_to_wire,
};
use crate::wire::{self, CancelMsg, PerceptMsg, RequestMsg, SayMsg, WIRE_VERSION};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, channel};
use std::sync::{Arc, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};
use steward_core::robot::{ActionId, ActionReport, ActionRequest, Outcome};
use zenoh::liveliness::LivelinessToken;
use zenoh::pubsub::{Publisher, Subscriber};
use zenoh::qos::CongestionControl;
use zenoh::query::Queryable;
use zenoh::{Session, Wait};

/// The longest the node waits between two steps, whatever the speed.
const MAX_WAIT: Duration = Duration::from_secs(3600);

/// A running simulator node. Dropping it shuts the node down.
pub struct SimHandle {
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
    sim: Arc<Mutex<Sim>>,
    session: Option<Session>,
    token: Option<LivelinessToken>,
    declared: Vec<Subscriber<()>>,
    queryable: Option<Queryable<()>>,
    state: Option<Queryable<()>>,
    endpoint: Option<String>,
    prefix: String,
}

enum Incoming {
    Request(ActionRequest),
    Cancel(ActionId),
    Say(String, Option<String>),
    /// Someone began to listen to the percepts: a reasoner that (re)connected.
    Listened,
    Broken {
        key: String,
        id: Option<u64>,
        why: String,
    },
}

/// Starts the simulator as a node with these connection settings.
pub fn spawn(bridge: &BridgeConfig, config: SimConfig) -> Result<SimHandle, BridgeError> {
    if !(config.speed.is_finite() && config.speed > 0.0) {
        return Err(BridgeError::Invalid {
            what: "the simulator".into(),
            message: format!("speed {} must be a number above 0", config.speed),
        });
    }
    let sim = Sim::new(&config).map_err(|e| BridgeError::Invalid {
        what: "the simulator's schedule".into(),
        message: e.to_string(),
    })?;
    let keys = bridge.keys()?;
    let session = crate::session::open(bridge)?;
    let sim = Arc::new(Mutex::new(sim));
    let (tx, rx) = channel();
    let declared = subscribe(&session, &keys, &tx)?;
    let outlets = declare_outlets(&session, &keys)?;
    tell_listeners(&outlets, &keys, &tx)?;
    let queryable = answer_world(&session, &keys, &sim)?;
    let state = answer_state(&session, &keys, &sim)?;
    // The token comes last: whoever sees it can send at once.
    let token = session
        .liveliness()
        .declare_token(keys.alive())
        .wait()
        .map_err(|e| {
            BridgeError::zenoh(
                format!("declaring the liveliness token {}", keys.alive()),
                e,
            )
        })?;
    let stop = Arc::new(AtomicBool::new(false));
    let node = Node {
        sim: sim.clone(),
        rx,
        out: outlets,
        stop: stop.clone(),
        speed: config.speed,
        gap: (config.speed / config.max_percept_rate.max(1.0)).max(config.tick),
        log: config.log,
        last_percept: f64::NEG_INFINITY,
    };
    let thread = std::thread::Builder::new()
        .name("steward-sim".into())
        .spawn(move || node.run())
        .map_err(|e| BridgeError::Invalid {
            what: "the simulator".into(),
            message: format!("cannot start its thread: {e}"),
        })?;
    Ok(SimHandle {
        stop,
        thread: Some(thread),
        sim,
        session: Some(session),
        token: Some(token),
        declared,
        queryable: Some(queryable),
        state: Some(state),
        endpoint: bridge.listen.as_ref().and_then(|l| l.first().cloned()),
        prefix: keys.prefix().to_string(),
    })
}

/// The publishers of what the robot sends: results, progress and speech wait for room;
/// percepts are dropped when the network is congested.
fn declare_outlets(session: &Session, keys: &Keys) -> Result<Outlets, BridgeError> {
    let publisher = |key: String, block: bool| -> Result<Publisher<'static>, BridgeError> {
        let congestion = if block {
            CongestionControl::Block
        } else {
            CongestionControl::Drop
        };
        session
            .declare_publisher(key.clone())
            .congestion_control(congestion)
            .wait()
            .map_err(|e| BridgeError::zenoh(format!("declaring a publisher on {key}"), e))
    };
    Ok(Outlets {
        result: publisher(keys.result(), true)?,
        progress: publisher(keys.progress(), true)?,
        percept: publisher(keys.percept(), false)?,
        heard: publisher(keys.heard(), true)?,
    })
}

/// A reasoner that connects, or comes back after the network dropped, learns at once
/// where the robot stands and what it carries, even while the robot is idle.
fn tell_listeners(
    outlets: &Outlets,
    keys: &Keys,
    tx: &Sender<Incoming>,
) -> Result<(), BridgeError> {
    let listened = tx.clone();
    outlets
        .percept
        .matching_listener()
        .callback(move |status| {
            if status.matching() {
                let _ = listened.send(Incoming::Listened);
            }
        })
        .background()
        .wait()
        .map_err(|e| BridgeError::zenoh(format!("watching who listens to {}", keys.percept()), e))
}

/// Answers a query for the world's truth (`sim/world`).
fn answer_world(
    session: &Session,
    keys: &Keys,
    sim: &Arc<Mutex<Sim>>,
) -> Result<Queryable<()>, BridgeError> {
    let world_sim = sim.clone();
    session
        .declare_queryable(keys.world())
        .callback(move |query| {
            let payload = world_to_wire(&lock(&world_sim).world());
            let _ = query.reply(query.key_expr().clone(), payload).wait();
        })
        .wait()
        .map_err(|e| BridgeError::zenoh(format!("declaring the queryable {}", keys.world()), e))
}

/// Answers a query for the robot's account of itself (`robot/state`).
fn answer_state(
    session: &Session,
    keys: &Keys,
    sim: &Arc<Mutex<Sim>>,
) -> Result<Queryable<()>, BridgeError> {
    let state_sim = sim.clone();
    session
        .declare_queryable(keys.state())
        .callback(move |query| {
            let payload = wire::encode(&state_to_wire(&lock(&state_sim).robot_state()));
            let _ = query.reply(query.key_expr().clone(), payload).wait();
        })
        .wait()
        .map_err(|e| BridgeError::zenoh(format!("declaring the queryable {}", keys.state()), e))
}

/// Starts the simulator in this process, listening on a free loopback port under the
/// default prefix; [`SimHandle::link_config`] says how to reach it.
pub fn spawn_embedded(config: SimConfig) -> Result<SimHandle, BridgeError> {
    let mut last = None;
    // Another process may take the free port between the probe and Zenoh's bind.
    for _ in 0..8 {
        let port = free_port()?;
        let bridge = BridgeConfig::listen_on(&format!("tcp/127.0.0.1:{port}"));
        match spawn(&bridge, config.clone()) {
            Ok(handle) => return Ok(handle),
            Err(e @ BridgeError::Zenoh { .. }) => last = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last.unwrap_or_else(|| BridgeError::zenoh("opening the simulator", "no free port")))
}

fn free_port() -> Result<u16, BridgeError> {
    std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .map_err(|e| BridgeError::zenoh("finding a free loopback port", e))
}

impl SimHandle {
    /// The endpoint the node listens on, if it listens.
    pub fn endpoint(&self) -> Option<&str> {
        self.endpoint.as_deref()
    }

    pub fn prefix(&self) -> &str {
        &self.prefix
    }

    /// Settings for a [`crate::Link`] that connects to this node.
    pub fn link_config(&self) -> BridgeConfig {
        let mut config = BridgeConfig::default().with_prefix(&self.prefix);
        if let Some(endpoint) = &self.endpoint {
            config.connect = Some(vec![endpoint.clone()]);
        }
        config
    }

    /// The truth of the simulated world now.
    pub fn world(&self) -> super::World {
        lock(&self.sim).world()
    }

    /// A camera on the simulated robot faster than the simulator's steps, for load tests
    /// that publish a stream of percepts of their own: see [`FastCamera::glimpse`].
    pub fn fast_camera(&self) -> FastCamera {
        FastCamera::new(Arc::clone(&self.sim))
    }

    /// Publishes the fast camera's pictures `rate` times a second on the robot's percept
    /// key, from the node's own session (so that whoever hears the node hears them),
    /// until the stream is stopped; see [`FastCamera::stream`].
    pub fn stream_percepts(&self, rate: f64) -> Result<Stream, BridgeError> {
        let session = self.session.as_ref().ok_or_else(|| BridgeError::Invalid {
            what: "the simulator".into(),
            message: "it was shut down".into(),
        })?;
        let keys = Keys::new(&self.prefix).map_err(|message| BridgeError::Invalid {
            what: "the simulator's prefix".into(),
            message,
        })?;
        self.fast_camera().stream(session, &keys.percept(), rate)
    }

    /// Whether the node's thread still runs.
    pub fn is_running(&self) -> bool {
        self.thread.as_ref().is_some_and(|t| !t.is_finished())
    }

    /// Stops the node: its thread ends, its token goes, its session closes.
    pub fn shutdown(mut self) -> Result<(), BridgeError> {
        self.stop_node()
    }

    fn stop_node(&mut self) -> Result<(), BridgeError> {
        self.stop.store(true, Ordering::SeqCst);
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
        drop(self.token.take());
        drop(self.queryable.take());
        drop(self.state.take());
        self.declared.clear();
        match self.session.take() {
            Some(session) => session
                .close()
                .wait()
                .map_err(|e| BridgeError::zenoh("closing the simulator's session", e)),
            None => Ok(()),
        }
    }
}

impl Drop for SimHandle {
    fn drop(&mut self) {
        let _ = self.stop_node();
    }
}

pub(super) fn lock(sim: &Mutex<Sim>) -> MutexGuard<'_, Sim> {
    sim.lock().unwrap_or_else(|e| e.into_inner())
}

fn subscribe(
    session: &Session,
    keys: &Keys,
    tx: &Sender<Incoming>,
) -> Result<Vec<Subscriber<()>>, BridgeError> {
    let mut declared = Vec::new();
    let mut declare =
        |key: String, decode: fn(&str, &[u8]) -> Incoming| -> Result<(), BridgeError> {
            let t = tx.clone();
            let k = key.clone();
            let subscriber = session
                .declare_subscriber(key.clone())
                .callback(move |sample| {
                    let _ = t.send(decode(&k, &sample.payload().to_bytes()));
                })
                .wait()
                .map_err(|e| BridgeError::zenoh(format!("subscribing to {key}"), e))?;
            declared.push(subscriber);
            Ok(())
        };
    declare(keys.request(), |key, payload| {
        match wire::decode::<RequestMsg>(payload).and_then(request_from_wire) {
            Ok(request) => Incoming::Request(request),
            Err(e) => Incoming::Broken {
                key: key.to_string(),
                id: wire::salvage_id(payload),
                why: e.to_string(),
            },
        }
    })?;
    declare(keys.cancel(), |key, payload| {
        match wire::decode::<CancelMsg>(payload) {
            Ok(m) => Incoming::Cancel(ActionId(m.id)),
            Err(e) => Incoming::Broken {
                key: key.to_string(),
                id: None,
                why: e.to_string(),
            },
        }
    })?;
    declare(keys.say(), |key, payload| {
        match wire::decode::<SayMsg>(payload) {
            Ok(m) => Incoming::Say(m.text, m.to),
            Err(e) => Incoming::Broken {
                key: key.to_string(),
                id: None,
                why: e.to_string(),
            },
        }
    })?;
    Ok(declared)
}

/// The robot's publishers. Results, progress and speech block when the network is
/// congested (Zenoh's reliable default, never dropped); percepts are dropped rather
/// than wait: a newer one will say the same.
struct Outlets {
    result: Publisher<'static>,
    progress: Publisher<'static>,
    percept: Publisher<'static>,
    heard: Publisher<'static>,
}

struct Node {
    sim: Arc<Mutex<Sim>>,
    rx: Receiver<Incoming>,
    out: Outlets,
    stop: Arc<AtomicBool>,
    speed: f64,
    /// Simulated seconds between published percepts.
    gap: f64,
    log: bool,
    last_percept: f64,
}

impl Node {
    fn run(mut self) {
        // The wall instant and simulated time the pacing counts from.
        let mut anchor: Option<(Instant, f64)> = None;
        while !self.stop.load(Ordering::SeqCst) {
            let busy = lock(&self.sim).busy();
            if !busy {
                anchor = None;
                match self.rx.recv_timeout(Duration::from_millis(50)) {
                    Ok(incoming) => self.handle(incoming),
                    Err(RecvTimeoutError::Timeout) => {}
                    Err(RecvTimeoutError::Disconnected) => return,
                }
                continue;
            }
            let (outputs, now_sim, notes) = {
                let mut sim = lock(&self.sim);
                let outputs = sim.step();
                (outputs, sim.time(), sim.take_notes())
            };
            let (wall0, sim0) = *anchor.get_or_insert((Instant::now(), now_sim));
            self.publish(outputs);
            self.log_all(notes);
            // Capped, so that an absurdly slow speed cannot overflow the clock.
            let ahead = Duration::try_from_secs_f64(((now_sim - sim0) / self.speed).max(0.0))
                .unwrap_or(MAX_WAIT)
                .min(MAX_WAIT);
            let due = wall0.checked_add(ahead).unwrap_or_else(Instant::now);
            while !self.stop.load(Ordering::SeqCst) {
                // Short waits, so that a shutdown is seen even at a slow speed.
                let left = due
                    .saturating_duration_since(Instant::now())
                    .min(Duration::from_millis(50));
                let next = if left.is_zero() {
                    self.rx.try_recv().map_err(|e| match e {
                        std::sync::mpsc::TryRecvError::Empty => RecvTimeoutError::Timeout,
                        std::sync::mpsc::TryRecvError::Disconnected => {
                            RecvTimeoutError::Disconnected
                        }
                    })
                } else {
                    self.rx.recv_timeout(left)
                };
                match next {
                    Ok(incoming) => self.handle(incoming),
                    Err(RecvTimeoutError::Timeout) if Instant::now() >= due => break,
                    Err(RecvTimeoutError::Timeout) => {}
                    Err(RecvTimeoutError::Disconnected) => return,
                }
            }
        }
    }

    fn handle(&mut self, incoming: Incoming) {
        match incoming {
            Incoming::Request(request) => {
                self.log(format!("{} {} starts", request.id, request.call));
                let (outputs, notes) = {
                    let mut sim = lock(&self.sim);
                    (sim.start(request), sim.take_notes())
                };
                self.publish(outputs);
                self.log_all(notes);
            }
            Incoming::Cancel(id) => {
                self.log(format!("{id}: cancel"));
                let notes = {
                    let mut sim = lock(&self.sim);
                    sim.cancel(id);
                    sim.take_notes()
                };
                self.log_all(notes);
            }
            Incoming::Say(text, to) => {
                self.log(format!(
                    "says{}: {text}",
                    to.as_ref().map(|t| format!(" to {t}")).unwrap_or_default()
                ));
                lock(&self.sim).say(text, to);
            }
            Incoming::Listened => {
                let status = lock(&self.sim).status();
                let msg = PerceptMsg {
                    v: WIRE_VERSION,
                    body: percept_to_wire(&status),
                };
                let _ = self.out.percept.put(wire::encode(&msg)).wait();
            }
            Incoming::Broken { key, id, why } => {
                self.log(format!("could not read a message on {key}: {why}"));
                if let Some(id) = id {
                    let place = Some(lock(&self.sim).world().robot.place);
                    self.publish(vec![Output::Result(ActionReport {
                        id: ActionId(id),
                        outcome: Outcome::Failed {
                            reason: format!("the robot could not read the request: {why}"),
                        },
                        place,
                        percept: None,
                        met: None,
                    })]);
                }
            }
        }
    }

    fn publish(&mut self, outputs: Vec<Output>) {
        for output in outputs {
            match output {
                Output::Percept(p) => {
                    if p.time - self.last_percept + 1e-9 < self.gap {
                        continue;
                    }
                    self.last_percept = p.time;
                    let msg = PerceptMsg {
                        v: WIRE_VERSION,
                        body: percept_to_wire(&p),
                    };
                    let _ = self.out.percept.put(wire::encode(&msg)).wait();
                }
                Output::Heard(h) => {
                    self.log(format!(
                        "{} says: {}",
                        h.speaker.as_deref().unwrap_or("someone"),
                        h.text
                    ));
                    let _ = self.out.heard.put(wire::encode(&heard_to_wire(&h))).wait();
                }
                Output::Progress(id, left) => {
                    let wall = Duration::try_from_secs_f64((left / self.speed).max(0.0))
                        .unwrap_or(MAX_WAIT)
                        .min(MAX_WAIT);
                    let msg = progress_to_wire(id, wall, None);
                    let _ = self.out.progress.put(wire::encode(&msg)).wait();
                }
                Output::Result(r) => {
                    let how = match &r.outcome {
                        Outcome::Succeeded => "succeeded".to_string(),
                        Outcome::Failed { reason } => format!("failed: {reason}"),
                        Outcome::Cancelled => "cancelled".to_string(),
                    };
                    self.log(format!(
                        "{} {how} (at {})",
                        r.id,
                        r.place.as_deref().unwrap_or("?")
                    ));
                    self.wait_matched();
                    let _ = self
                        .out
                        .result
                        .put(wire::encode(&report_to_wire(&r)))
                        .wait();
                }
            }
        }
    }

    /// A result is the one message that must not be lost: give the executive's
    /// subscriber a moment to be known if it is not yet.
    fn wait_matched(&self) {
        let deadline = Instant::now() + Duration::from_secs(1);
        while Instant::now() < deadline {
            if self
                .out
                .result
                .matching_status()
                .wait()
                .map(|s| s.matching())
                .unwrap_or(true)
            {
                return;
            }
            std::thread::sleep(Duration::from_millis(2));
        }
    }

    fn log(&self, line: String) {
        if self.log {
            // Names and text from the wire are shown, not obeyed by the terminal.
            eprintln!("steward sim: {}", steward_core::text::shown(&line));
        }
    }

    fn log_all(&self, lines: Vec<String>) {
        for line in lines {
            self.log(line);
        }
    }
}
