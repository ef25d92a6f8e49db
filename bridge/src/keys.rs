//! The key expressions of the protocol, all under one prefix per robot
//! (`steward/robot1` by default), so several robots can share one Zenoh network.

/// The default prefix: the first robot of a steward network.
pub const DEFAULT_PREFIX: &str = "steward/robot1";

/// The keys of one robot. See `docs/protocol.md` for the messages on each.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Keys {
    prefix: String,
}

impl Keys {
    /// The keys under `prefix`. The prefix must be a key expression of plain chunks
    /// (no wildcards, no empty chunk, no leading or trailing '/').
    pub fn new(prefix: &str) -> Result<Keys, String> {
        if prefix.is_empty() {
            return Err("the prefix is empty".into());
        }
        for chunk in prefix.split('/') {
            if chunk.is_empty() {
                return Err(
                    "a chunk between '/' is empty (no leading, trailing or double '/')".into(),
                );
            }
            if let Some(c) = chunk
                .chars()
                .find(|c| matches!(c, '*' | '$' | '?' | '#' | ' '))
            {
                return Err(format!("'{c}' is not allowed in a prefix"));
            }
        }
        Ok(Keys {
            prefix: prefix.to_string(),
        })
    }

    pub fn prefix(&self) -> &str {
        &self.prefix
    }

    /// Out: the executive asks the robot to do an action.
    pub fn request(&self) -> String {
        format!("{}/action/request", self.prefix)
    }
    /// Out: the executive asks the robot to stop an action.
    pub fn cancel(&self) -> String {
        format!("{}/action/cancel", self.prefix)
    }
    /// Out: text for the robot to say.
    pub fn say(&self) -> String {
        format!("{}/speech/say", self.prefix)
    }
    /// In: how an action ended.
    pub fn result(&self) -> String {
        format!("{}/action/result", self.prefix)
    }
    /// In (version 3): the robot is still at an action and needs this much longer.
    pub fn progress(&self) -> String {
        format!("{}/action/progress", self.prefix)
    }
    /// In: the percept stream while the robot acts.
    pub fn percept(&self) -> String {
        format!("{}/percept", self.prefix)
    }
    /// In: what the robot's speech recogniser heard.
    pub fn heard(&self) -> String {
        format!("{}/speech/heard", self.prefix)
    }
    /// The robot's liveliness token.
    pub fn alive(&self) -> String {
        format!("{}/alive", self.prefix)
    }
    /// A query the robot answers with its account of itself (`StateMsg`).
    pub fn state(&self) -> String {
        format!("{}/robot/state", self.prefix)
    }
    /// A query the simulator answers with the truth of its world.
    pub fn world(&self) -> String {
        format!("{}/sim/world", self.prefix)
    }
}

impl Default for Keys {
    fn default() -> Keys {
        Keys {
            prefix: DEFAULT_PREFIX.to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_hang_under_the_prefix() {
        let keys = Keys::new("home/kejia").unwrap();
        assert_eq!(keys.request(), "home/kejia/action/request");
        assert_eq!(keys.heard(), "home/kejia/speech/heard");
        assert_eq!(keys.alive(), "home/kejia/alive");
    }

    #[test]
    fn wildcards_and_empty_chunks_are_refused() {
        assert!(Keys::new("steward/*").is_err());
        assert!(Keys::new("steward//robot").is_err());
        assert!(Keys::new("/steward").is_err());
        assert!(Keys::new("").is_err());
    }
}
