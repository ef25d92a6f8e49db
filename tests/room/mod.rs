//! The robot's microphone and speaker for tests of `steward serve`: a Zenoh session on
//! loopback that publishes what people say on `speech/heard`, as a speech recogniser
//! would, and keeps what steward says on `speech/say`.

#![allow(dead_code)]

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use steward_bridge::BridgeConfig;
use steward_bridge::keys::Keys;
use zenoh::{Session, Wait};

/// How long a test waits for steward to subscribe.
const WAIT: Duration = Duration::from_secs(60);

/// The robot's microphone and speaker, as the test hears and speaks them: a Zenoh
/// session of its own that puts what people say on `speech/heard` and keeps what
/// steward says on `speech/say`.
pub struct Room {
    session: Session,
    keys: Keys,
    said: Arc<Mutex<Vec<String>>>,
    _speaker: zenoh::pubsub::Subscriber<()>,
}

impl Room {
    pub fn connect(endpoint: &str) -> Room {
        let session = steward_bridge::session::open(&BridgeConfig::connect_to(endpoint))
            .expect("a session on loopback");
        let keys = Keys::default();
        let said = Arc::new(Mutex::new(Vec::new()));
        let kept = Arc::clone(&said);
        let speaker = session
            .declare_subscriber(keys.say())
            .callback(move |s| {
                let text = String::from_utf8_lossy(&s.payload().to_bytes()).into_owned();
                kept.lock().unwrap().push(text);
            })
            .wait()
            .expect("a subscriber to speech/say");
        Room {
            session,
            keys,
            said,
            _speaker: speaker,
        }
    }

    /// `who` says `text` (once steward listens: a put before is lost).
    pub fn hear(&self, who: &str, text: &str) {
        self.put(&serde_json::json!({"v": 1, "speaker": who, "text": text}).to_string());
    }

    /// Someone says `text`, and the recogniser does not say who.
    pub fn hear_unnamed(&self, text: &str) {
        self.put(&serde_json::json!({"v": 1, "text": text}).to_string());
    }

    /// Puts a `heard` message once steward subscribes.
    fn put(&self, message: &str) {
        let key = self.keys.heard();
        let publisher = self
            .session
            .declare_publisher(key.clone())
            // As a robot's speech must go: whole, waiting when the network is busy.
            .congestion_control(zenoh::qos::CongestionControl::Block)
            .wait()
            .expect("a publisher");
        let deadline = Instant::now() + WAIT;
        while !publisher
            .matching_status()
            .wait()
            .expect("a matching status")
            .matching()
        {
            assert!(
                Instant::now() < deadline,
                "steward never subscribed to {key}"
            );
            std::thread::sleep(Duration::from_millis(5));
        }
        publisher.put(message).wait().expect("the put");
    }

    /// Whether steward said something containing `text` on `speech/say`, to `to`.
    pub fn said(&self, to: &str, text: &str) -> bool {
        self.said
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.contains(text) && m.contains(&format!(r#""to":"{to}""#)))
    }
}
