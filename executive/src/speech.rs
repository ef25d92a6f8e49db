//! What the robot says, in sentences made from the home's names: its questions, its
//! deliveries, and why it gave up.

use super::roles::{ObjectRole, Roles};
use steward_core::home::Home;

/// Names of symbols for people to read.
pub struct Names<'a> {
    pub home: &'a Home,
    pub roles: &'a Roles,
}

impl Names<'_> {
    /// A person's name ("Alice"), or the symbol if the home does not know it.
    pub fn person(&self, p: &str) -> String {
        self.home
            .person(p)
            .map_or_else(|| p.to_string(), |x| x.names[0].clone())
    }

    /// A kind's name ("vitamin drink"), from a kind or a thing symbol (`vitamin2`).
    pub fn kind(&self, k: &str) -> String {
        self.home
            .kind_of(k)
            .or_else(|| {
                self.home
                    .kinds
                    .iter()
                    .filter(|x| k.starts_with(&x.id))
                    .max_by_key(|x| x.id.len())
            })
            .map_or_else(|| k.to_string(), |x| x.names[0].clone())
    }

    /// A place with its article: "the dining table", "the kitchen", "Alice".
    pub fn place(&self, p: &str) -> String {
        if let Some(f) = self.home.location(p) {
            return format!("the {}", f.names[0]);
        }
        if let Some(r) = self.home.room(p) {
            return format!("the {}", r.names[0]);
        }
        if self.home.person(p).is_some() {
            return self.person(p);
        }
        match self.roles.object_role(p) {
            Some(ObjectRole::Gripper) => "my gripper".into(),
            Some(ObjectRole::Basket) => "my basket".into(),
            _ => p.to_string(),
        }
    }

    /// "on the dining table", "in the kitchen", "with Alice".
    pub fn at(&self, p: &str) -> String {
        if self.home.room(p).is_some() {
            format!("in {}", self.place(p))
        } else if self.home.person(p).is_some() {
            format!("with {}", self.place(p))
        } else if self.roles.is_carrier(p) {
            format!("in {}", self.place(p))
        } else if self.home.location(p).is_some_and(|l| !l.placement) {
            // Nothing stands on a door or a bin: things are by it.
            format!("at {}", self.place(p))
        } else {
            format!("on {}", self.place(p))
        }
    }

    pub fn ask_where(&self, thing: &str, person: &str) -> String {
        sentence(&format!(
            "{}, where is the {}?",
            self.person(person),
            self.kind(thing)
        ))
    }

    pub fn ask_order(&self, person: &str) -> String {
        format!("What can I do for you, {}?", self.person(person))
    }

    pub fn delivered(&self, thing: &str, person: &str) -> String {
        format!(
            "Here is your {}, {}.",
            self.kind(thing),
            self.person(person)
        )
    }

    /// "I could not find the pepsi: I looked on the dining table, the end table and the
    /// side table."
    pub fn not_found(&self, kind: &str, searched: &[String]) -> String {
        let what = self.kind(kind);
        if searched.is_empty() {
            return format!("I could not find the {what}: nobody could tell me where it is.");
        }
        let places: Vec<String> = searched.iter().map(|f| self.place(f)).collect();
        format!(
            "I could not find the {what}: I looked {}.",
            on_list(&places)
        )
    }
}

/// "on a", "on a and b", "on a, b and c".
fn on_list(places: &[String]) -> String {
    if places.is_empty() {
        return String::new();
    }
    format!("on {}", and_list(places))
}

/// "a", "a and b", "a, b and c".
pub fn and_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

/// A span of time as a person says it: "250 milliseconds" under a second, "10 seconds",
/// "2.5 seconds".
pub fn duration(d: std::time::Duration) -> String {
    let plural = |n: u128, unit: &str| format!("{n} {unit}{}", if n == 1 { "" } else { "s" });
    if d < std::time::Duration::from_secs(1) {
        return match d.as_millis() {
            0 => "less than a millisecond".to_string(),
            ms => plural(ms, "millisecond"),
        };
    }
    if d.subsec_millis() == 0 {
        return plural(u128::from(d.as_secs()), "second");
    }
    format!("{:.1} seconds", d.as_secs_f64())
}

/// Capitalises the first letter of a sentence.
pub fn sentence(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sentences_use_the_homes_names() {
        let home = Home::paper();
        let d = steward_reasoner::domain::serve_drink(&home, None).unwrap();
        let roles = Roles::of(&d).unwrap();
        let n = Names {
            home: &home,
            roles: &roles,
        };
        assert_eq!(n.ask_where("pepsi1", "alice"), "Alice, where is the pepsi?");
        assert_eq!(
            n.delivered("vitamin2", "bob"),
            "Here is your vitamin drink, Bob."
        );
        let searched = ["diningtable1", "endtable1", "sidetable1"].map(String::from);
        assert_eq!(
            n.not_found("pepsi", &searched),
            "I could not find the pepsi: I looked on the dining table, the end table and the side table."
        );
        assert_eq!(n.at("diningroom1"), "in the dining room");
    }

    /// Guards the timeout sentence, which said "in 0 seconds" for a budget under one.
    #[test]
    fn short_spans_are_said_in_milliseconds() {
        use std::time::Duration;
        assert_eq!(duration(Duration::from_millis(1)), "1 millisecond");
        assert_eq!(duration(Duration::from_millis(250)), "250 milliseconds");
        assert_eq!(
            duration(Duration::from_micros(300)),
            "less than a millisecond"
        );
        assert_eq!(duration(Duration::from_secs(1)), "1 second");
        assert_eq!(duration(Duration::from_secs(10)), "10 seconds");
        assert_eq!(duration(Duration::from_millis(2500)), "2.5 seconds");
    }
}
