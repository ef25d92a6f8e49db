//! People the arena does not know. A stranger who speaks to the robot (a speaker on the
//! robot's `heard` key, or `:as carol` at the REPL) becomes a person of this run: an
//! object of the laws' person sort, added to the domain beside the arena's people, who
//! can order, be asked and be served, and who is kept in the memory file, so that a
//! steward started again still knows them. What the robot heard them as (the speaker
//! of `heard`: "carol", "Mary Ann") is its track of them, which every request about them
//! carries, so that the robot knows whom a `moveto(maryann)` means. The executive's home
//! is the arena with these people added; the arena file is never changed.

use super::{ExecError, Executive};
use steward_core::home::{Home, Person};
use steward_reasoner::asp::Term;
use steward_reasoner::bc::Description;

/// How many people the arena does not know a run may meet: each makes the domain
/// larger, and a flood of made-up speakers must not make planning slow.
pub const MAX_STRANGERS: usize = 64;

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
                .map(|f| {
                    f.to_uppercase()
                        .chain(c.flat_map(char::to_lowercase))
                        .collect()
                })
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
        if let Some(p) = self
            .home
            .people
            .iter()
            .find(|p| p.id == wanted || p.names.iter().any(|n| n.to_lowercase() == wanted))
        {
            return Ok((p.id.clone(), false));
        }
        // A guest symbol steward gave, or the robot's track of a person it has seen:
        // whom the robot already knows by them.
        if let Some(p) = self.people.of_track(name) {
            return Ok((p.to_string(), false));
        }
        if self.people.guests.iter().any(|g| g == name) {
            return Ok((name.to_string(), false));
        }
        let symbol = symbol_for(name).ok_or_else(|| ExecError::Name(name.to_string()))?;
        if self.home.person(&symbol).is_some() {
            return Ok((symbol, false));
        }
        if taken(&self.description, &symbol) {
            return Err(ExecError::Name(name.to_string()));
        }
        if self.strangers.len() >= MAX_STRANGERS {
            return Err(ExecError::TooManyPeople(MAX_STRANGERS));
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
        // What the robot heard them as is its own track of them: requests about them
        // carry it, so that the robot knows whom they mean.
        self.people.bind(name.trim(), &symbol);
        Ok((symbol, true))
    }

    /// The people of this run whom the arena does not know, in the order met.
    pub fn strangers(&self) -> &[Person] {
        &self.strangers
    }

    /// What the robot heard a stranger as (their track), if it did.
    pub fn heard_as(&self, symbol: &str) -> Option<&str> {
        self.people.track(symbol)
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::Still;
    use super::super::{ExecConfig, ExecError, Executive};
    use steward_core::home::Home;

    fn executive() -> Executive {
        let config = ExecConfig {
            validate: false,
            ..ExecConfig::default()
        };
        Executive::new(Home::paper(), Default::default(), Box::new(Still), config).unwrap()
    }

    const CAROLS_COKE: &str = "goal(1) :- obtained(O,carol,maxstep), coke(O).\n:- not goal(1).";

    /// Guards the error a stranger's order gave before: "unknown object carol".
    #[test]
    fn a_stranger_is_a_person_of_the_run_who_can_order() {
        let mut e = executive();
        assert!(matches!(
            e.order_text(CAROLS_COKE, "carol", "bring me a coke"),
            Err(ExecError::Goal(_))
        ));
        assert_eq!(e.person_called("Carol").unwrap(), ("carol".into(), true));
        assert_eq!(e.person_called("carol").unwrap(), ("carol".into(), false));
        assert_eq!(e.person_called("Alice").unwrap(), ("alice".into(), false));
        assert_eq!(e.home().person("carol").unwrap().names, ["Carol"]);
        assert_eq!(e.heard_as("carol"), Some("Carol"));
        assert_eq!(
            e.person_called("Mary Ann").unwrap(),
            ("maryann".into(), true)
        );
        assert_eq!(
            e.person_called("Mary Ann").unwrap(),
            ("maryann".into(), false)
        );
        e.order_text(CAROLS_COKE, "carol", "bring me a coke")
            .expect("carol's order fits the domain now");
    }

    #[test]
    fn a_name_that_is_something_else_of_the_home_is_refused() {
        let mut e = executive();
        assert_eq!(
            e.person_called("kitchen1"),
            Err(ExecError::Name("kitchen1".into()))
        );
        assert_eq!(e.person_called("42"), Err(ExecError::Name("42".into())));
        assert_eq!(e.person_called(""), Err(ExecError::Name("".into())));
        assert!(e.person_called(&"a".repeat(100_000)).is_err());
        assert!(e.strangers().is_empty());
    }

    #[test]
    fn a_stranger_is_kept_in_the_memory_and_taken_back() {
        let mut e = executive();
        e.person_called("Carol").unwrap();
        e.order_text(CAROLS_COKE, "carol", "bring me a coke")
            .unwrap();
        let m = e.memory();
        assert_eq!(m.people.len(), 1);
        assert_eq!(
            (m.people[0].symbol.as_str(), m.people[0].name.as_str()),
            ("carol", "Carol")
        );
        let mut again = executive();
        let restored = again.restore(&m).expect("the memory fits");
        assert_eq!(restored.orders.len(), 1);
        assert_eq!(again.strangers().len(), 1);
        assert_eq!(
            again.person_called("carol").unwrap(),
            ("carol".into(), false)
        );
    }
}
