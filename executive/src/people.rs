//! The people the robot knows of, beyond the arena's names: the guests it supposes (one
//! of whom a described person may be, "the waving person in the kitchen", before it has
//! seen anyone), the people its camera tracks, and who those turned out to be when it
//! asked. A name cannot be seen: a track is a guest of the robot's own until someone
//! answers to a name.

use std::collections::BTreeMap;

/// Symbols of people, and the robot's tracks of them.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct People {
    /// The guests made so far, in order (`guest1`, `guest2`, ...).
    pub guests: Vec<String>,
    /// For each track the camera gave, the person symbol it is.
    by_track: BTreeMap<String, String>,
    /// For each person symbol with a track, the track.
    tracks: BTreeMap<String, String>,
    /// The names people gave when asked, by symbol.
    names: BTreeMap<String, String>,
    /// How many guests were made: the domain must be remade when it grows.
    pub made: usize,
}

impl People {
    /// The person a track is: the one it was bound to, else a new guest.
    pub fn sighting(&mut self, track: &str) -> String {
        if let Some(s) = self.by_track.get(track) {
            return s.clone();
        }
        let symbol = self.fresh();
        self.bind(track, &symbol);
        symbol
    }

    /// A new guest, not seen yet: someone a described person may be.
    pub fn fresh(&mut self) -> String {
        let symbol = format!("guest{}", self.guests.len() + 1);
        self.guests.push(symbol.clone());
        self.made += 1;
        symbol
    }

    /// The guests no track is bound to: people supposed, not seen.
    pub fn unseen(&self) -> impl Iterator<Item = &String> {
        self.guests.iter().filter(|g| !self.tracks.contains_key(*g))
    }

    /// The track is `symbol` from now on (a person who answered to their name); the
    /// symbol it was before, if any, is returned.
    pub fn bind(&mut self, track: &str, symbol: &str) -> Option<String> {
        let before = self.by_track.insert(track.to_string(), symbol.to_string());
        if let Some(b) = &before {
            self.tracks.remove(b);
        }
        self.tracks.insert(symbol.to_string(), track.to_string());
        before.filter(|b| b != symbol)
    }

    /// The person symbol a track is bound to, if the robot has seen it.
    pub fn of_track(&self, track: &str) -> Option<&str> {
        self.by_track.get(track).map(String::as_str)
    }

    /// The robot's track of a person, if it has one.
    pub fn track(&self, symbol: &str) -> Option<&str> {
        self.tracks.get(symbol).map(String::as_str)
    }

    /// The name a person gave.
    pub fn name(&self, symbol: &str) -> Option<&str> {
        self.names.get(symbol).map(String::as_str)
    }

    pub fn named(&mut self, symbol: &str, name: &str) {
        self.names.insert(symbol.to_string(), name.to_string());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_track_is_a_guest_until_it_answers_to_a_name() {
        let mut p = People::default();
        let g = p.sighting("t7");
        assert_eq!(g, "guest1");
        assert_eq!(p.sighting("t7"), "guest1");
        assert_eq!(p.bind("t7", "sophie"), Some("guest1".into()));
        assert_eq!(p.sighting("t7"), "sophie");
        assert_eq!(p.track("sophie"), Some("t7"));
        assert_eq!(p.track("guest1"), None);
        let h = p.fresh();
        assert_eq!(p.unseen().collect::<Vec<_>>(), [&"guest1".to_string(), &h]);
    }
}
