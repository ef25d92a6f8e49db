//! For the executive's unit tests: a robot that takes every request and never answers,
//! so that what is under test is the executive's own bookkeeping, not its acting.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex};
use std::time::Duration;
use steward_core::robot::{ActionId, ActionRequest, Robot, RobotError, RobotEvent};

/// Takes every request, every cancel and every sentence; sends nothing back.
pub struct Still;

impl Robot for Still {
    fn start(&mut self, _: &ActionRequest) -> Result<(), RobotError> {
        Ok(())
    }
    fn cancel(&mut self, _: ActionId) -> Result<(), RobotError> {
        Ok(())
    }
    fn say(&mut self, _: &str, _: Option<&str>) -> Result<(), RobotError> {
        Ok(())
    }
    fn next_event(&mut self, timeout: Duration) -> Option<RobotEvent> {
        std::thread::sleep(timeout.min(Duration::from_millis(5)));
        None
    }
}

/// Takes every request and sends, when asked for events, what a test queued.
#[derive(Clone, Default)]
pub struct Scripted {
    pub events: Arc<Mutex<VecDeque<RobotEvent>>>,
}

impl Scripted {
    pub fn push(&self, e: RobotEvent) {
        self.events
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push_back(e);
    }
}

impl Robot for Scripted {
    fn start(&mut self, _: &ActionRequest) -> Result<(), RobotError> {
        Ok(())
    }
    fn cancel(&mut self, _: ActionId) -> Result<(), RobotError> {
        Ok(())
    }
    fn say(&mut self, _: &str, _: Option<&str>) -> Result<(), RobotError> {
        Ok(())
    }
    fn next_event(&mut self, timeout: Duration) -> Option<RobotEvent> {
        let next = self
            .events
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .pop_front();
        if next.is_none() {
            std::thread::sleep(timeout.min(Duration::from_millis(5)));
        }
        next
    }
}
