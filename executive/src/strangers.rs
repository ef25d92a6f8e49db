//! People the arena does not know. A stranger who speaks to the robot (a speaker on the
//! robot's `heard` key, or `:as carol` at the REPL) becomes a person of this run: an
//! object of the laws' person sort, added to the domain beside the arena's people, who
//! can order, be asked and be served, and who is kept in the memory file, so that a
//! steward started again still knows them. The executive's home is the arena with these
//! people added; the arena file is never changed.

use super::{ExecError, Executive};
use steward_core::home::{Home, Person};
use steward_reasoner::asp::Term;
use steward_reasoner::bc::Description;

/// The symbol for a person called `name`: its letters and digits, lower case, starting
/// with a letter ("Mary Ann" -> `maryann`); `None` if it has none to start with.
pub fn symbol_for(name: &str) -> Option<String> {
    let s: String = name
        .chars()
        .filter(char::is_ascii_alphanumeric)
        .map(|c| c.to_ascii_lowercase())
        .collect();
    let starts = s.chars().next().is_some_and(|c| c.is_ascii_lowercase());
    (starts && s.len() <= 40).then_some(s)
}

/// The name a person is called by, from what they gave: each word capitalised.
fn spoken_name(name: &str) -> String {
    name.split_whitespace()
        .map(|w| {
            let mut c = w.chars();
            c.next()
                .map(|f| f.to_uppercase().chain(c.flat_map(char::to_lowercase)).collect())
                .unwrap_or_default()
        })
        .collect::<Vec<String>>()
        .join(" ")
}

/// Whether `symbol` already names an object of any sort of the domain.
fn taken(d: &Description, symbol: &str) -> bool {
    let t = Term::sym(symbol);
    (0..d.sorts.len()).any(|s| d.objects(s).contains(&t))
}

/// `home` with the strangers added as its people.
pub(super) fn with_strangers(home: &Home, strangers: &[Person]) -> Home {
    let mut h = home.clone();
    for p in strangers {
        if h.person(&p.id).is_none() {
            h.people.push(p.clone());
        }
    }
    h
}

impl Executive {
    /// The person a speaker called `name` is: a person of the arena or of this run
    /// known by that id or name (or a guest symbol, or a track of the robot's, as
    /// given), else a stranger, who becomes a person of this run (the domain is remade
    /// with them). Returns their symbol, and whether they are new.
    pub fn person_called(&mut self, name: &str) -> Result<(String, bool), ExecError> {
        let wanted = name.trim().to_lowercase();
        if let Some(p) = self.home.people.iter().find(|p| {
            p.id == wanted || p.names.iter().any(|n| n.to_lowercase() == wanted)
        }) {
            return Ok((p.id.clone(), false));
        }
        // A guest symbol steward gave, or the robot's track of a person it has seen:
        // whom the robot already knows by them.
        if self.people.guests.iter().any(|g| g == name) || self.people.of_track(name).is_some() {
            return Ok((name.to_string(), false));
        }
        let symbol = symbol_for(name).ok_or_else(|| ExecError::Name(name.to_string()))?;
        if self.home.person(&symbol).is_some() {
            return Ok((symbol, false));
        }
        if taken(&self.description, &symbol) {
            return Err(ExecError::Name(name.to_string()));
        }
        let person = Person {
            id: symbol.clone(),
            names: vec![spoken_name(name)],
        };
        self.home.people.push(person.clone());
        self.strangers.push(person);
        self.redescribe();
        if !taken(&self.description, &symbol) {
            // The laws would not take them (the problem is in the notes): as before.
            self.home.people.pop();
            self.strangers.pop();
            return Err(ExecError::Name(name.to_string()));
        }
        Ok((symbol, true))
    }

    /// The people of this run whom the arena does not know, in the order met.
    pub fn strangers(&self) -> &[Person] {
        &self.strangers
    }
}
