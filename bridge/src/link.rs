//! The executive's end of the bridge: a [`Link`] to one robot under one key prefix.
//!
//! Sending waits (up to the configured robot timeout) until the robot's subscriber is
//! matched, because Zenoh drops a put made before the remote subscriber is known.
//! Everything that comes back arrives as [`RobotEvent`]s in one queue, in arrival
//! order: the robot's arrival and loss (its liveliness token), action results, the
//! robot's progress on long actions, the percept stream, recognised speech, and a
//! [`RobotEvent::Skipped`] with a sentence for every message that could not be used.
//! Percepts alone may be dropped, the oldest first, when more wait than the executive
//! reads ([`crate::inbox`]): a flood never buries a result. A result that says whom the robot met for an
//! action that meets nobody (only `meet` and `askname` do) loses that `met`, with a
//! sentence of its own, and still ends its action. Nothing from the wire can panic this
//! side.
//!
//! After [`RobotEvent::Lost`] the actions still [`Link::pending`] get no result from
//! that robot; what to make of them (abort, or wait for it to come back) is the
//! executive's decision.

mod incoming;

use crate::config::BridgeConfig;
use crate::error::BridgeError;
use crate::inbox::Inbox;
use crate::keys::Keys;
use crate::sim::World;
use crate::wire::convert::request_to_wire;
use crate::wire::{self, CancelMsg, SayMsg, WIRE_VERSION};
use std::collections::{BTreeMap, VecDeque};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::{Duration, Instant};
use steward_core::robot::{ActionId, ActionRequest, Robot, RobotError, RobotEvent, RobotState};
use zenoh::pubsub::{Publisher, Subscriber};
use zenoh::qos::CongestionControl;
use zenoh::{Session, Wait};

/// How many finished action ids are remembered, to tell a duplicate result from one
/// for an action that was never started.
const REMEMBERED: usize = 1024;

/// The actions of the protocol that find a person by asking, whose results alone may
/// say whom the robot met.
const MEETING: [&str; 2] = ["meet", "askname"];

/// A connection to one robot. Dropping it closes the session.
pub struct Link {
    session: Session,
    out: Arc<Outbox>,
    events: Arc<Inbox>,
    _subscribers: Vec<Subscriber<()>>,
    query_timeout: Duration,
}

/// A cheap, cloneable handle that sends to the robot from any thread (a background
/// validator cancelling the current action, say) while the [`Link`] receives, and asks
/// a simulator for its truth (the conversation's `:world`, the evaluation's judge).
#[derive(Clone)]
pub struct Commander {
    out: Arc<Outbox>,
    session: Session,
    query_timeout: Duration,
}

struct Outbox {
    keys: Keys,
    request: Publisher<'static>,
    cancel: Publisher<'static>,
    say: Publisher<'static>,
    shared: Arc<Shared>,
    robot_timeout: Duration,
}

#[derive(Default)]
struct Shared {
    state: Mutex<State>,
    changed: Condvar,
    /// Percepts that arrived, read or not: with what the executive took off the channel,
    /// how far behind it is.
    percepts: std::sync::atomic::AtomicU64,
}

#[derive(Default)]
struct State {
    alive: bool,
    /// The actions started and not answered, with the name each was sent with (none for
    /// one an earlier steward started).
    pending: BTreeMap<ActionId, Option<String>>,
    finished: VecDeque<ActionId>,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, State> {
        // A panic elsewhere while holding the lock leaves the state usable as it is.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl Link {
    /// Opens a session and subscribes to everything the robot sends. It does not wait
    /// for the robot: see [`Link::wait_for_robot`], or just send, which waits.
    pub fn connect(config: &BridgeConfig) -> Result<Link, BridgeError> {
        let keys = config.keys()?;
        let session = crate::session::open(config)?;
        let shared = Arc::new(Shared::default());
        let events = Arc::new(Inbox::default());
        let subscribers = incoming::subscribe(&session, &keys, &shared, &events)?;
        let publisher = |key: String| -> Result<Publisher<'static>, BridgeError> {
            session
                .declare_publisher(key.clone())
                .congestion_control(CongestionControl::Block)
                .wait()
                .map_err(|e| BridgeError::zenoh(format!("declaring a publisher on {key}"), e))
        };
        let out = Arc::new(Outbox {
            request: publisher(keys.request())?,
            cancel: publisher(keys.cancel())?,
            say: publisher(keys.say())?,
            keys,
            shared,
            robot_timeout: config.robot_timeout(),
        });
        Ok(Link {
            session,
            out,
            events,
            _subscribers: subscribers,
            query_timeout: config.query_timeout(),
        })
    }

    pub fn prefix(&self) -> &str {
        self.out.keys.prefix()
    }

    /// Whether the robot's liveliness token is there now.
    pub fn robot_present(&self) -> bool {
        self.out.shared.lock().alive
    }

    /// Waits until the robot's liveliness token is there, at most `timeout`. It does not
    /// take the [`RobotEvent::Arrived`] event off the channel.
    pub fn wait_for_robot(&self, timeout: Duration) -> Result<(), BridgeError> {
        let deadline = Instant::now() + timeout;
        let mut state = self.out.shared.lock();
        while !state.alive {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Err(BridgeError::NoRobot {
                    prefix: self.prefix().to_string(),
                    waited: timeout,
                });
            }
            state = match self.out.shared.changed.wait_timeout(state, left) {
                Ok((s, _)) => s,
                Err(e) => e.into_inner().0,
            };
        }
        Ok(())
    }

    /// Asks the robot to do an action. Its result comes as a [`RobotEvent::Result`].
    pub fn start(&self, request: &ActionRequest) -> Result<(), BridgeError> {
        self.out.start(request)
    }

    /// Asks the robot to stop an action. The robot still answers with a result:
    /// `Cancelled`, or how the action ended if it ended before the cancel arrived.
    pub fn cancel(&self, id: ActionId) -> Result<(), BridgeError> {
        self.out.cancel(id)
    }

    /// Cancels an action that an earlier steward started under this prefix (one that
    /// died and left a memory): it is taken as one this link sent, so that its result,
    /// when it comes, reaches the executive (which skips it as no longer waited for)
    /// rather than being refused as a stranger's.
    pub fn cancel_left(&self, id: ActionId) -> Result<(), BridgeError> {
        self.out.shared.lock().pending.entry(id).or_insert(None);
        self.out.cancel(id)
    }

    /// Asks the robot to say `text`, to the person `to` if known.
    pub fn say(&self, text: &str, to: Option<&str>) -> Result<(), BridgeError> {
        self.out.say(text, to)
    }

    /// A handle to send from another thread, or to ask the simulator for its truth
    /// while the executive owns the link.
    pub fn commander(&self) -> Commander {
        Commander {
            out: self.out.clone(),
            session: self.session.clone(),
            query_timeout: self.query_timeout,
        }
    }

    /// How many percept messages arrived so far, readable or not, taken off the channel
    /// or still waiting there.
    pub fn percepts_received(&self) -> u64 {
        self.out.percepts_received()
    }

    /// How many percepts were dropped unread because more waited than were read
    /// ([`crate::inbox::MAX_PERCEPTS`]).
    pub fn percepts_dropped(&self) -> u64 {
        self.events.dropped_in_all()
    }

    /// The actions started and not yet answered, oldest first.
    pub fn pending(&self) -> Vec<ActionId> {
        self.out.shared.lock().pending.keys().copied().collect()
    }

    /// The next event, waiting at most `timeout`.
    pub fn recv_timeout(&self, timeout: Duration) -> Option<RobotEvent> {
        self.events.pop(timeout)
    }

    /// The next event if one is waiting.
    pub fn try_recv(&self) -> Option<RobotEvent> {
        self.events.pop(Duration::ZERO)
    }

    /// The truth of the simulated robot's world, asked over the wire. Only the
    /// simulator answers this; a real robot leaves it to time out.
    pub fn sim_world(&self) -> Result<World, BridgeError> {
        self.commander().sim_world()
    }

    /// Closes the session; the robot sees this side go.
    pub fn close(self) -> Result<(), BridgeError> {
        let Link {
            session,
            _subscribers,
            ..
        } = self;
        drop(_subscribers);
        session
            .close()
            .wait()
            .map_err(|e| BridgeError::zenoh("closing the session", e))
    }
}

impl Commander {
    pub fn start(&self, request: &ActionRequest) -> Result<(), BridgeError> {
        self.out.start(request)
    }

    pub fn cancel(&self, id: ActionId) -> Result<(), BridgeError> {
        self.out.cancel(id)
    }

    pub fn say(&self, text: &str, to: Option<&str>) -> Result<(), BridgeError> {
        self.out.say(text, to)
    }

    /// How many percept messages the link received so far.
    pub fn percepts_received(&self) -> u64 {
        self.out.percepts_received()
    }

    /// The truth of the simulated robot's world, asked over the wire. Only the
    /// simulator answers this; a real robot leaves it to time out.
    pub fn sim_world(&self) -> Result<World, BridgeError> {
        let key = self.out.keys.world();
        let payload = self.query(&key)?.ok_or_else(|| BridgeError::Query {
            key: key.clone(),
            message: "no answer: is the robot a steward simulator?".into(),
        })?;
        crate::sim::world_from_wire(&payload).map_err(|e| BridgeError::Query {
            key,
            message: e.to_string(),
        })
    }

    /// The robot's account of itself (`robot/state`); `None` when no robot answers the
    /// query (one written before it was in the protocol).
    pub fn robot_state(&self) -> Result<Option<RobotState>, BridgeError> {
        let key = self.out.keys.state();
        let Some(payload) = self.query(&key)? else {
            return Ok(None);
        };
        wire::decode::<wire::StateMsg>(&payload)
            .and_then(crate::wire::convert::state_from_wire)
            .map(Some)
            .map_err(|e| BridgeError::Query {
                key,
                message: format!("the robot's state could not be read: {e}"),
            })
    }

    /// The payload of the first reply to a query on `key`; `None` when the query ended
    /// with no reply.
    fn query(&self, key: &str) -> Result<Option<Vec<u8>>, BridgeError> {
        let key = key.to_string();
        let query_error = |message: String| BridgeError::Query {
            key: key.clone(),
            message,
        };
        let replies = self
            .session
            .get(key.clone())
            .timeout(self.query_timeout)
            .wait()
            .map_err(|e| query_error(crate::error::first_line(&e.to_string())))?;
        // The query's own timeout ends the reply stream; the margin only guards it.
        let reply = replies
            .recv_timeout(self.query_timeout + Duration::from_millis(500))
            .map_err(|e| query_error(crate::error::first_line(&e.to_string())))?;
        let Some(reply) = reply else {
            return Ok(None);
        };
        let sample = reply
            .into_result()
            .map_err(|e| query_error(format!("the robot answered with an error: {e:?}")))?;
        Ok(Some(sample.payload().to_bytes().into_owned()))
    }
}

/// The executive's robot over Zenoh: the same calls, their errors in the executive's
/// terms.
impl Robot for Link {
    fn start(&mut self, request: &ActionRequest) -> Result<(), RobotError> {
        Link::start(self, request).map_err(RobotError::from)
    }

    fn cancel(&mut self, id: ActionId) -> Result<(), RobotError> {
        Link::cancel(self, id).map_err(RobotError::from)
    }

    fn cancel_left(&mut self, id: ActionId) -> Result<(), RobotError> {
        Link::cancel_left(self, id).map_err(RobotError::from)
    }

    fn say(&mut self, text: &str, to: Option<&str>) -> Result<(), RobotError> {
        Link::say(self, text, to).map_err(RobotError::from)
    }

    fn state(&mut self) -> Result<Option<RobotState>, RobotError> {
        self.commander().robot_state().map_err(RobotError::from)
    }

    fn next_event(&mut self, timeout: Duration) -> Option<RobotEvent> {
        self.recv_timeout(timeout)
    }
}

impl Outbox {
    fn percepts_received(&self) -> u64 {
        self.shared
            .percepts
            .load(std::sync::atomic::Ordering::Relaxed)
    }

    fn start(&self, request: &ActionRequest) -> Result<(), BridgeError> {
        if request.call.name.trim().is_empty() {
            return Err(BridgeError::Invalid {
                what: format!("action {}", request.id),
                message: "the action has no name".into(),
            });
        }
        self.wait_matched(&self.request)?;
        let payload = wire::encode(&request_to_wire(request));
        {
            // Registered before the put: a fast robot may answer before put returns.
            let mut state = self.shared.lock();
            if state.pending.contains_key(&request.id) {
                return Err(BridgeError::DuplicateAction(request.id));
            }
            state
                .pending
                .insert(request.id, Some(request.call.name.clone()));
        }
        if let Err(e) = self.request.put(payload).wait() {
            self.shared.lock().pending.remove(&request.id);
            return Err(BridgeError::zenoh(
                format!("sending action {}", request.id),
                e,
            ));
        }
        Ok(())
    }

    fn cancel(&self, id: ActionId) -> Result<(), BridgeError> {
        if !self.shared.lock().pending.contains_key(&id) {
            return Err(BridgeError::NotRunning(id));
        }
        self.wait_matched(&self.cancel)?;
        let payload = wire::encode(&CancelMsg {
            v: WIRE_VERSION,
            id: id.0,
        });
        self.cancel
            .put(payload)
            .wait()
            .map_err(|e| BridgeError::zenoh(format!("cancelling action {id}"), e))
    }

    fn say(&self, text: &str, to: Option<&str>) -> Result<(), BridgeError> {
        if text.trim().is_empty() {
            return Err(BridgeError::Invalid {
                what: "speech".into(),
                message: "there is nothing to say".into(),
            });
        }
        self.wait_matched(&self.say)?;
        let payload = wire::encode(&SayMsg {
            v: WIRE_VERSION,
            text: text.to_string(),
            to: to.map(str::to_string),
        });
        self.say
            .put(payload)
            .wait()
            .map_err(|e| BridgeError::zenoh("sending speech", e))
    }

    /// Waits until some subscriber (the robot) matches `publisher`, at most the robot
    /// timeout.
    fn wait_matched(&self, publisher: &Publisher<'static>) -> Result<(), BridgeError> {
        let deadline = Instant::now() + self.robot_timeout;
        loop {
            let matched = publisher
                .matching_status()
                .wait()
                .map(|s| s.matching())
                .unwrap_or(false);
            if matched {
                return Ok(());
            }
            if Instant::now() >= deadline {
                return Err(BridgeError::NoRobot {
                    prefix: self.keys.prefix().to_string(),
                    waited: self.robot_timeout,
                });
            }
            std::thread::sleep(Duration::from_millis(2));
        }
    }
}
