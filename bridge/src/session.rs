//! Opening a Zenoh session from a [`BridgeConfig`]: the one place that turns steward's
//! settings into Zenoh configuration keys.

use crate::config::{BridgeConfig, Mode};
use crate::error::BridgeError;
use zenoh::{Session, Wait};

/// The Zenoh configuration for `config`: the Zenoh file if named, then steward's
/// settings on top (see [`BridgeConfig`] for which win).
pub fn zenoh_config(config: &BridgeConfig) -> Result<zenoh::Config, BridgeError> {
    config.check()?;
    let from_file = config.zenoh_config.is_some();
    let mut z = match &config.zenoh_config {
        Some(path) => zenoh::Config::from_file(path).map_err(|e| {
            BridgeError::Config(steward_core::DataError::Io {
                file: path.display().to_string(),
                message: crate::error::first_line(&e.to_string()),
            })
        })?,
        None => zenoh::Config::default(),
    };
    let mut set = |key: &str, value: String| {
        z.insert_json5(key, &value)
            .map_err(|e| BridgeError::zenoh(format!("setting {key}"), e))
    };
    match (config.mode, from_file) {
        (Some(mode), _) => set("mode", format!("\"{}\"", mode.as_str()))?,
        (None, false) => set("mode", format!("\"{}\"", Mode::Peer.as_str()))?,
        (None, true) => {}
    }
    let json_list = |list: &[String]| serde_json::to_string(list).unwrap_or_else(|_| "[]".into());
    match (&config.connect, from_file) {
        (Some(list), _) => set("connect/endpoints", json_list(list))?,
        (None, false) => set("connect/endpoints", "[]".into())?,
        (None, true) => {}
    }
    // A peer left alone listens on every interface; steward listens only where told.
    match (&config.listen, from_file) {
        (Some(list), _) => set("listen/endpoints", json_list(list))?,
        (None, false) => set("listen/endpoints", "[]".into())?,
        (None, true) => {}
    }
    let scouting = match (config.multicast_scouting, from_file) {
        (Some(on), _) => Some(on),
        (None, false) => Some(false),
        (None, true) => None,
    };
    if let Some(on) = scouting {
        set("scouting/multicast/enabled", on.to_string())?;
        if !on {
            // Without multicast there is nothing to wait for at open (500 ms otherwise).
            set("scouting/delay", "0".into())?;
        }
    }
    Ok(z)
}

/// Opens a session. A peer returns at once and keeps trying its connect endpoints in
/// the background; a client fails at once when its router is not there.
pub fn open(config: &BridgeConfig) -> Result<Session, BridgeError> {
    let z = zenoh_config(config)?;
    zenoh::open(z)
        .wait()
        .map_err(|e| BridgeError::zenoh("opening the session", e))
}
