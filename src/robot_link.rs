//! The executive's `Robot`, over the bridge's Zenoh link.

use std::rc::Rc;
use std::time::Duration;
use steward_bridge::Link;
use steward_reasoner::executive::Robot;
use steward_reasoner::robot::{ActionId, ActionRequest, RobotEvent};

/// A robot reached through a bridge link, shared with the conversation (for `:world`).
pub struct LinkRobot(pub Rc<Link>);

impl Robot for LinkRobot {
    fn start(&mut self, request: &ActionRequest) -> Result<(), String> {
        self.0.start(request).map_err(|e| e.to_string())
    }

    fn cancel(&mut self, id: ActionId) -> Result<(), String> {
        self.0.cancel(id).map_err(|e| e.to_string())
    }

    fn cancel_left(&mut self, id: ActionId) -> Result<(), String> {
        self.0.cancel_left(id).map_err(|e| e.to_string())
    }

    fn say(&mut self, text: &str, to: Option<&str>) -> Result<(), String> {
        self.0.say(text, to).map_err(|e| e.to_string())
    }

    fn next_event(&mut self, timeout: Duration) -> Option<RobotEvent> {
        self.0.recv_timeout(timeout)
    }
}
