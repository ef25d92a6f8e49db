//! The home's vocabulary: the names of its categories, kinds, rooms, locations and
//! people, taken from the arena model of `steward-core` (read once, from the same file
//! the reasoner and the simulator use). The parser makes its nouns and names from it,
//! so `--home FILE` brings another arena's names with no change to the lexicon.
//!
//! Only the names are used; geometry is not. The first name is canonical; a kind or
//! category without plurals gets regular ones ("drink" -> "drinks").

use crate::error::VocabularyError;
use crate::lf;
use crate::token::tokenize;
use std::collections::BTreeMap;
use steward_core::home::Home;

/// What a symbol of the home is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Class {
    /// A category of things ("drink").
    Category,
    /// A kind of thing ("pepsi") and its category.
    Kind {
        category: String,
    },
    Room,
    /// A piece of furniture (a placement: things stand on it) and the room it is in,
    /// when the home says.
    Furniture {
        room: Option<String>,
    },
    /// A location that is not a placement (a door, a bin, a chair): a place to go, and
    /// its room.
    Waypoint {
        room: Option<String>,
    },
    Person,
}

impl Class {
    /// The section of the home file that holds symbols of this class.
    pub fn section(&self) -> &'static str {
        match self {
            Class::Category => "categories",
            Class::Kind { .. } => "kinds",
            Class::Room => "rooms",
            Class::Furniture { .. } => "furniture",
            Class::Waypoint { .. } => "waypoints",
            Class::Person => "people",
        }
    }
}

/// One named symbol of the home.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Named {
    /// The symbol, used verbatim in ASP: `diningtable1`.
    pub id: String,
    pub class: Class,
    /// The names, the canonical one first, as written in the home.
    pub names: Vec<String>,
    /// Plurals (kinds and categories only): given, or derived.
    pub plurals: Vec<String>,
}

impl Named {
    /// The canonical name.
    pub fn name(&self) -> &str {
        self.names.first().map_or(self.id.as_str(), String::as_str)
    }
}

/// The names of a home, and what each symbol is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Vocabulary {
    symbols: Vec<Named>,
    index: BTreeMap<String, usize>,
}

impl Vocabulary {
    /// The names of a home, checked as the lexicon needs them: each id an ASP constant
    /// that is no word of the logical form, each name made of words.
    pub fn from_home(home: &Home) -> Result<Vocabulary, VocabularyError> {
        let mut vocab = Vocabulary {
            symbols: Vec::new(),
            index: BTreeMap::new(),
        };
        for c in &home.categories {
            vocab.add(&c.id, &c.names, &c.plural, Class::Category)?;
        }
        for k in &home.kinds {
            match vocab.class_of(&k.category) {
                Some(Class::Category) => {}
                _ => {
                    return Err(VocabularyError::UnknownCategory {
                        kind: k.id.clone(),
                        category: k.category.clone(),
                    });
                }
            }
            let class = Class::Kind {
                category: k.category.clone(),
            };
            vocab.add(&k.id, &k.names, &k.plural, class)?;
        }
        for r in &home.rooms {
            vocab.add(&r.id, &r.names, &[], Class::Room)?;
        }
        for l in &home.locations {
            if vocab.class_of(&l.room) != Some(&Class::Room) {
                return Err(VocabularyError::UnknownRoom {
                    furniture: l.id.clone(),
                    room: l.room.clone(),
                });
            }
            let room = Some(l.room.clone());
            let class = if l.placement {
                Class::Furniture { room }
            } else {
                Class::Waypoint { room }
            };
            vocab.add(&l.id, &l.names, &[], class)?;
        }
        for p in &home.people {
            vocab.add(&p.id, &p.names, &[], Class::Person)?;
        }
        Ok(vocab)
    }

    /// The paper's home.
    pub fn default_home() -> Result<Vocabulary, VocabularyError> {
        Vocabulary::from_home(&Home::paper())
    }

    fn add(
        &mut self,
        id: &str,
        names: &[String],
        plural: &[String],
        class: Class,
    ) -> Result<(), VocabularyError> {
        let section = class.section();
        let id = id.to_string();
        if !steward_asp::is_constant(&id) {
            return Err(VocabularyError::BadSymbol { id, section });
        }
        if lf::is_reserved(&id) {
            return Err(VocabularyError::Reserved { id, section });
        }
        if let Some(&i) = self.index.get(&id) {
            return Err(VocabularyError::Duplicate {
                id,
                first: self.symbols[i].class.section(),
                second: section,
            });
        }
        if names.is_empty() {
            return Err(VocabularyError::NoNames { id, section });
        }
        for name in names.iter().chain(plural) {
            let words = tokenize(name);
            if words.words.is_empty() || words.words.iter().any(|w| w.text == ",") {
                return Err(VocabularyError::BadName {
                    id,
                    name: name.clone(),
                });
            }
        }
        let plurals = match class {
            Class::Category | Class::Kind { .. } if plural.is_empty() => {
                names.iter().map(|n| self::plural(n)).collect()
            }
            Class::Category | Class::Kind { .. } => plural.to_vec(),
            _ => Vec::new(),
        };
        self.index.insert(id.clone(), self.symbols.len());
        self.symbols.push(Named {
            id,
            class,
            names: names.to_vec(),
            plurals,
        });
        Ok(())
    }

    /// What `symbol` is, if the home has it.
    pub fn class_of(&self, symbol: &str) -> Option<&Class> {
        self.get(symbol).map(|n| &n.class)
    }

    /// The named symbol.
    pub fn get(&self, symbol: &str) -> Option<&Named> {
        self.index.get(symbol).and_then(|&i| self.symbols.get(i))
    }

    /// Every named symbol, in the order of the home file (categories, kinds, rooms,
    /// locations, people).
    pub fn symbols(&self) -> impl Iterator<Item = &Named> {
        self.symbols.iter()
    }

    /// The symbols of one class section ("kinds", "people", ...).
    pub fn in_section<'a>(&'a self, section: &'a str) -> impl Iterator<Item = &'a Named> {
        self.symbols
            .iter()
            .filter(move |n| n.class.section() == section)
    }

    /// The person a name or symbol stands for ("Alice" or "alice" -> `alice`).
    pub fn person(&self, name: &str) -> Option<&str> {
        let wanted = name.trim().to_lowercase();
        self.in_section("people")
            .find(|p| p.id == wanted || p.names.iter().any(|n| n.to_lowercase() == wanted))
            .map(|p| p.id.as_str())
    }

    /// Adds a name (and a plural, if any) to a kind or category: a word learned.
    pub(crate) fn add_name(&mut self, symbol: &str, name: &str, plural: Option<&str>) {
        if let Some(n) = self
            .index
            .get(symbol)
            .and_then(|&i| self.symbols.get_mut(i))
        {
            n.names.push(name.to_string());
            n.plurals.extend(plural.map(str::to_string));
        }
    }

    /// The category of a kind.
    pub fn category_of(&self, kind: &str) -> Option<&str> {
        match self.class_of(kind) {
            Some(Class::Kind { category }) => Some(category),
            _ => None,
        }
    }
}

/// The regular English plural of a name: its last word pluralised ("dining table" ->
/// "dining tables", "glass" -> "glasses", "candy" -> "candies"), or the head of an
/// "X of Y" name ("bag of chips" -> "bags of chips").
pub fn plural(name: &str) -> String {
    if let Some((head, tail)) = name.split_once(" of ") {
        return format!("{} of {tail}", plural(head));
    }
    let (head, last) = match name.rsplit_once(' ') {
        Some((h, l)) => (format!("{h} "), l),
        None => (String::new(), name),
    };
    let lower = last.to_lowercase();
    let ends = |s: &str| lower.ends_with(s);
    let pl = if ends("s") || ends("x") || ends("z") || ends("ch") || ends("sh") {
        format!("{last}es")
    } else if ends("y") && !(ends("ay") || ends("ey") || ends("iy") || ends("oy") || ends("uy")) {
        format!("{}ies", &last[..last.len() - 1])
    } else {
        format!("{last}s")
    };
    format!("{head}{pl}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_home_names_the_papers_symbols() {
        let v = Vocabulary::default_home().expect("the default home reads");
        for (id, section) in [
            ("drink", "categories"),
            ("pepsi", "kinds"),
            ("applejuice", "kinds"),
            ("kitchen1", "rooms"),
            ("diningtable1", "furniture"),
            ("sideboard1", "furniture"),
            ("alice", "people"),
            ("bob", "people"),
        ] {
            assert_eq!(v.class_of(id).map(Class::section), Some(section), "{id}");
        }
        assert_eq!(v.get("vitamin").map(|n| n.name()), Some("vitamin drink"));
        assert_eq!(v.category_of("coke"), Some("drink"));
        assert_eq!(v.person("Bob"), Some("bob"));
        assert_eq!(v.person("carol"), None);
    }

    #[test]
    fn regular_plurals() {
        for (s, p) in [
            ("drink", "drinks"),
            ("dining table", "dining tables"),
            ("glass", "glasses"),
            ("candy", "candies"),
            ("tray", "trays"),
            ("box", "boxes"),
            ("dish", "dishes"),
            ("bottle of water", "bottles of water"),
        ] {
            assert_eq!(plural(s), p);
        }
        let mut home = Home::paper();
        home.categories[0].plural.clear();
        home.kinds[0].names = vec!["bag of chips".into()];
        home.kinds[0].plural.clear();
        let v = Vocabulary::from_home(&home).expect("reads");
        assert_eq!(
            v.get("drink").map(|n| n.plurals.clone()),
            Some(vec!["drinks".into(), "beverages".into()])
        );
        assert_eq!(
            v.get("pepsi").map(|n| n.plurals.clone()),
            Some(vec!["bags of chips".into()])
        );
    }

    /// A location that is not a placement is a waypoint: a place, not furniture.
    #[test]
    fn a_place_to_go_is_a_waypoint_of_its_room() {
        let mut home = Home::paper();
        home.locations[0].placement = false;
        home.locations[0].planes.clear();
        let v = Vocabulary::from_home(&home).expect("reads");
        assert_eq!(
            v.class_of("diningtable1"),
            Some(&Class::Waypoint {
                room: Some("diningroom1".into())
            })
        );
    }

    /// Each broken home and the error it must give. A home read from a file is checked
    /// by `steward-core` already; these are the parser's own demands, and a home made
    /// in memory.
    #[test]
    fn broken_homes_are_refused_with_the_reason() {
        type Break = fn(&mut Home);
        let cases: [(Break, &str); 7] = [
            (|h| h.rooms[0].id = "Kitchen".into(), "not an ASP constant"),
            (|h| h.rooms[1].id = "kitchen1".into(), "twice"),
            (|h| h.people[0].id = "me".into(), "reserved"),
            (|h| h.people[0].names.clear(), "no names"),
            (|h| h.people[0].names = vec!["...".into()], "no words"),
            (|h| h.kinds[0].category = "snack".into(), "category"),
            (|h| h.locations[0].room = "den1".into(), "room"),
        ];
        for (break_it, needle) in cases {
            let mut home = Home::paper();
            break_it(&mut home);
            let e = Vocabulary::from_home(&home).expect_err(needle).to_string();
            assert!(e.contains(needle), "{needle}: {e}");
        }
    }
}
