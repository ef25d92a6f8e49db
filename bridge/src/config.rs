//! How the bridge reaches the robot: Zenoh mode, endpoints, an optional Zenoh
//! configuration file, the key prefix and the timeouts; built in code, from a JSON
//! file (errors name the line and column), and overridden by command-line flags in
//! the binary.

use crate::error::BridgeError;
use crate::keys::{DEFAULT_PREFIX, Keys};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::str::FromStr;
use std::time::Duration;
use steward_core::DataError;
use steward_core::data;

/// The Zenoh role of this side.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Talks to other peers directly; listens and connects.
    Peer,
    /// Connects to one router (or a listening peer) and nothing else.
    Client,
}

impl FromStr for Mode {
    type Err = String;
    fn from_str(s: &str) -> Result<Mode, String> {
        match s {
            "peer" => Ok(Mode::Peer),
            "client" => Ok(Mode::Client),
            other => Err(format!("mode '{other}': use 'peer' or 'client'")),
        }
    }
}

impl Mode {
    pub fn as_str(self) -> &'static str {
        match self {
            Mode::Peer => "peer",
            Mode::Client => "client",
        }
    }
}

/// The connection settings of one side of the bridge.
///
/// `mode`, `connect`, `listen` and `multicast_scouting` left as `None` keep what the
/// Zenoh configuration file says, or, without one, steward's defaults: a peer that
/// listens nowhere, connects nowhere and does not scout by multicast (so nothing
/// leaves the machine unless told to). Set values win over the file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BridgeConfig {
    pub mode: Option<Mode>,
    /// Endpoints to connect to, such as `tcp/127.0.0.1:7447`.
    pub connect: Option<Vec<String>>,
    /// Endpoints to listen on, such as `tcp/127.0.0.1:7447`.
    pub listen: Option<Vec<String>>,
    pub multicast_scouting: Option<bool>,
    /// A Zenoh configuration file (JSON5), read first; relative to the bridge
    /// configuration file it was named in.
    pub zenoh_config: Option<PathBuf>,
    /// The robot's key prefix.
    pub prefix: String,
    /// How long a send waits for the robot to be there (its subscriber matched).
    pub robot_timeout_ms: u64,
    /// How long a query (such as the simulator's world) waits for its answer.
    pub query_timeout_ms: u64,
}

impl Default for BridgeConfig {
    fn default() -> BridgeConfig {
        BridgeConfig {
            mode: None,
            connect: None,
            listen: None,
            multicast_scouting: None,
            zenoh_config: None,
            prefix: DEFAULT_PREFIX.to_string(),
            robot_timeout_ms: 5000,
            query_timeout_ms: 2000,
        }
    }
}

impl BridgeConfig {
    /// A peer that connects to `endpoint`, with the default prefix.
    pub fn connect_to(endpoint: &str) -> BridgeConfig {
        BridgeConfig {
            connect: Some(vec![endpoint.to_string()]),
            ..BridgeConfig::default()
        }
    }

    /// A peer that listens on `endpoint`, with the default prefix.
    pub fn listen_on(endpoint: &str) -> BridgeConfig {
        BridgeConfig {
            listen: Some(vec![endpoint.to_string()]),
            ..BridgeConfig::default()
        }
    }

    /// The same settings under another prefix.
    pub fn with_prefix(mut self, prefix: &str) -> BridgeConfig {
        self.prefix = prefix.to_string();
        self
    }

    pub fn robot_timeout(&self) -> Duration {
        Duration::from_millis(self.robot_timeout_ms)
    }

    pub fn query_timeout(&self) -> Duration {
        Duration::from_millis(self.query_timeout_ms)
    }

    /// Reads a bridge configuration file (JSON).
    pub fn load(path: &Path) -> Result<BridgeConfig, BridgeError> {
        let (text, file) = data::read(path)?;
        let mut config = BridgeConfig::parse(&text, &file)?;
        if let (Some(z), Some(dir)) = (&config.zenoh_config, path.parent())
            && z.is_relative()
        {
            config.zenoh_config = Some(dir.join(z));
        }
        Ok(config)
    }

    /// Parses and checks a bridge configuration from its JSON text; `file` names it.
    pub fn parse(text: &str, file: &str) -> Result<BridgeConfig, BridgeError> {
        let config: BridgeConfig = data::parse(text, file)?;
        config.check().map_err(|e| match e {
            BridgeError::Endpoint { endpoint, message } => {
                DataError::invalid(file, "endpoints", format!("'{endpoint}': {message}")).into()
            }
            BridgeError::Prefix { message, .. } => {
                DataError::invalid(file, "prefix", message).into()
            }
            other => other,
        })?;
        Ok(config)
    }

    /// Checks what can be checked without opening a session: the prefix and the form
    /// of every endpoint.
    pub fn check(&self) -> Result<(), BridgeError> {
        Keys::new(&self.prefix).map_err(|message| BridgeError::Prefix {
            prefix: self.prefix.clone(),
            message,
        })?;
        for endpoint in self.connect.iter().chain(self.listen.iter()).flatten() {
            check_endpoint(endpoint)?;
        }
        Ok(())
    }

    pub fn keys(&self) -> Result<Keys, BridgeError> {
        Keys::new(&self.prefix).map_err(|message| BridgeError::Prefix {
            prefix: self.prefix.clone(),
            message,
        })
    }
}

/// Whether an endpoint is one this build can use: Zenoh's own form
/// `<protocol>/<address>[?<metadata>][#<config>]`, over TCP (the one transport built in).
pub fn check_endpoint(endpoint: &str) -> Result<(), BridgeError> {
    let parsed =
        zenoh::config::EndPoint::from_str(endpoint).map_err(|e| BridgeError::Endpoint {
            endpoint: endpoint.to_string(),
            message: crate::error::first_line(&e.to_string()),
        })?;
    let protocol = parsed.protocol();
    if protocol.as_str() != "tcp" {
        return Err(BridgeError::Endpoint {
            endpoint: endpoint.to_string(),
            message: format!(
                "this steward speaks Zenoh over tcp only, not '{}' (e.g. tcp/127.0.0.1:7447)",
                protocol.as_str()
            ),
        });
    }
    let address = parsed.address();
    if address
        .as_str()
        .rsplit_once(':')
        .is_none_or(|(_, port)| port.parse::<u16>().is_err())
    {
        return Err(BridgeError::Endpoint {
            endpoint: endpoint.to_string(),
            message: "the address needs a port, as in tcp/127.0.0.1:7447".into(),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_config_file_reads_with_defaults_for_what_it_leaves_out() {
        let c = BridgeConfig::parse(
            r#"{"mode": "client", "connect": ["tcp/127.0.0.1:7447"], "prefix": "home/kejia"}"#,
            "c.json",
        )
        .unwrap();
        assert_eq!(c.mode, Some(Mode::Client));
        assert_eq!(c.prefix, "home/kejia");
        assert_eq!(c.robot_timeout_ms, 5000);
        assert_eq!(c.listen, None);
    }

    #[test]
    fn a_misspelt_setting_is_named_with_line_and_column() {
        let err = BridgeConfig::parse("{\n  \"mdoe\": \"peer\"\n}", "c.json").unwrap_err();
        match err {
            BridgeError::Config(DataError::Syntax { line, message, .. }) => {
                assert_eq!(line, 2);
                assert!(message.contains("unknown field `mdoe`"), "{message}");
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn bad_endpoints_are_refused_with_the_reason() {
        let err = check_endpoint("localhost:7447").unwrap_err();
        assert!(err.to_string().contains("localhost:7447"), "{err}");
        let err = check_endpoint("udp/127.0.0.1:7447").unwrap_err();
        assert!(err.to_string().contains("tcp only"), "{err}");
        let err = check_endpoint("tcp/127.0.0.1").unwrap_err();
        assert!(err.to_string().contains("port"), "{err}");
        check_endpoint("tcp/127.0.0.1:7447").unwrap();
        check_endpoint("tcp/[::1]:7447").unwrap();
        check_endpoint("tcp/localhost:7447").unwrap();
    }

    #[test]
    fn a_bad_endpoint_in_a_file_names_the_file() {
        let err = BridgeConfig::parse(r#"{"listen": ["nonsense"]}"#, "c.json").unwrap_err();
        assert!(
            err.to_string().starts_with("c.json: endpoints: 'nonsense'"),
            "{err}"
        );
    }

    #[test]
    fn a_bad_prefix_in_a_file_names_the_file() {
        let err = BridgeConfig::parse(r#"{"prefix": "a/*"}"#, "c.json").unwrap_err();
        assert!(err.to_string().starts_with("c.json: prefix:"), "{err}");
    }
}
