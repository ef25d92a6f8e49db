//! The home's vocabulary: the names of its categories, kinds, rooms, furniture and
//! people, read from the home file (`reasoner/domains/home.json`, the one source the
//! reasoner and the simulator read too). The parser makes its nouns and names from
//! it, so `--home FILE` brings another arena's names with no change to the lexicon.
//!
//! Only the naming fields are read; geometry and the truth of where things are are
//! ignored. The first name is canonical; a kind or category without plurals gets
//! regular ones ("drink" -> "drinks").

use crate::asp;
use crate::error::VocabularyError;
use crate::lf;
use crate::token::tokenize;
use serde::Deserialize;
use std::collections::BTreeMap;

/// The paper's home, the default.
pub const DEFAULT_HOME: &str = include_str!("../../reasoner/domains/home.json");

#[derive(Deserialize)]
struct HomeNames {
    #[serde(default)]
    categories: Vec<NounEntry>,
    #[serde(default)]
    kinds: Vec<NounEntry>,
    #[serde(default)]
    rooms: Vec<NounEntry>,
    #[serde(default)]
    furniture: Vec<NounEntry>,
    #[serde(default)]
    people: Vec<NounEntry>,
}

#[derive(Deserialize)]
struct NounEntry {
    id: String,
    #[serde(default)]
    names: Vec<String>,
    #[serde(default)]
    plural: Vec<String>,
    #[serde(default)]
    category: Option<String>,
    #[serde(default)]
    room: Option<String>,
}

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
    /// A piece of furniture and the room it is in, when the home says.
    Furniture {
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
    /// Reads the naming fields of a home file.
    pub fn from_json(text: &str) -> Result<Vocabulary, VocabularyError> {
        let home: HomeNames = serde_json::from_str(text).map_err(|e| json_error(text, &e))?;
        let mut vocab = Vocabulary {
            symbols: Vec::new(),
            index: BTreeMap::new(),
        };
        for c in home.categories {
            vocab.add(c, Class::Category)?;
        }
        let kinds: Vec<(NounEntry, String)> = home
            .kinds
            .into_iter()
            .map(|k| {
                let cat = k.category.clone().unwrap_or_default();
                (k, cat)
            })
            .collect();
        for (k, category) in kinds {
            let id = k.id.clone();
            match vocab.class_of(&category) {
                Some(Class::Category) => {}
                _ => return Err(VocabularyError::UnknownCategory { kind: id, category }),
            }
            vocab.add(k, Class::Kind { category })?;
        }
        for r in home.rooms {
            vocab.add(r, Class::Room)?;
        }
        for f in home.furniture {
            let room = f.room.clone();
            if let Some(r) = &room
                && vocab.class_of(r) != Some(&Class::Room)
            {
                return Err(VocabularyError::UnknownRoom {
                    furniture: f.id,
                    room: r.clone(),
                });
            }
            vocab.add(f, Class::Furniture { room })?;
        }
        for p in home.people {
            vocab.add(p, Class::Person)?;
        }
        Ok(vocab)
    }

    /// The paper's home.
    pub fn default_home() -> Result<Vocabulary, VocabularyError> {
        Vocabulary::from_json(DEFAULT_HOME)
    }

    fn add(&mut self, entry: NounEntry, class: Class) -> Result<(), VocabularyError> {
        let section = class.section();
        let id = entry.id;
        if !asp::is_constant(&id) {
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
        if entry.names.is_empty() {
            return Err(VocabularyError::NoNames { id, section });
        }
        for name in entry.names.iter().chain(&entry.plural) {
            let words = tokenize(name);
            if words.words.is_empty() || words.words.iter().any(|w| w.text == ",") {
                return Err(VocabularyError::BadName {
                    id,
                    name: name.clone(),
                });
            }
        }
        let plurals = match class {
            Class::Category | Class::Kind { .. } if entry.plural.is_empty() => {
                entry.names.iter().map(|n| plural(n)).collect()
            }
            Class::Category | Class::Kind { .. } => entry.plural,
            _ => Vec::new(),
        };
        self.index.insert(id.clone(), self.symbols.len());
        self.symbols.push(Named {
            id,
            class,
            names: entry.names,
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
    /// furniture, people).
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

/// A JSON error where people count it (the reasoner's `json::position` does the same
/// for the reasoner and the bridge; this crate knows nothing of them): serde_json
/// counts a column in bytes, and reports a line break inside a string at column 0 of
/// the next line.
fn json_error(text: &str, e: &serde_json::Error) -> VocabularyError {
    let lines: Vec<&str> = text.split('\n').collect();
    let (line, column) = match (e.line(), e.column()) {
        (line, 0) if line > 1 => {
            let before = lines.get(line - 2).map_or(0, |l| l.chars().count());
            (line - 1, before + 1)
        }
        (line, bytes) => {
            let column = lines.get(line.saturating_sub(1)).map_or(bytes.max(1), |l| {
                let mut end = bytes.saturating_sub(1).min(l.len());
                while !l.is_char_boundary(end) {
                    end -= 1;
                }
                l[..end].chars().count() + 1
            });
            (line, column)
        }
    };
    let message = e.to_string();
    VocabularyError::Json {
        line,
        column,
        message: match message.rfind(" at line ") {
            Some(i) => message[..i].to_string(),
            None => message,
        },
    }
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

    /// Guards the position of a syntax error: serde_json counts bytes, so an error after
    /// a non-ASCII name was shown columns too far (found by `tests/robust_data.rs`).
    #[test]
    fn a_syntax_error_counts_its_column_in_characters() {
        let err = Vocabulary::from_json("{\n  \"catégories\": ࠀ}").unwrap_err();
        let VocabularyError::Json {
            line,
            column,
            message,
        } = err
        else {
            panic!("{err}");
        };
        assert_eq!((line, column), (2, 17), "{message}");
        // A line break in a string is at the end of its line, not on the next.
        let err =
            Vocabulary::from_json("{\n  \"categories\": [{\"id\": \"tablé\n\"}]}").unwrap_err();
        assert!(
            matches!(
                err,
                VocabularyError::Json {
                    line: 2,
                    column: 31,
                    ..
                }
            ),
            "{err}"
        );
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
        let v = Vocabulary::from_json(
            r#"{"categories": [{"id": "snack", "names": ["snack"]}],
                "kinds": [{"id": "chips", "category": "snack", "names": ["bag of chips"]}]}"#,
        )
        .expect("reads");
        assert_eq!(
            v.get("snack").map(|n| n.plurals.clone()),
            Some(vec!["snacks".into()])
        );
        assert_eq!(
            v.get("chips").map(|n| n.plurals.clone()),
            Some(vec!["bags of chips".into()])
        );
    }

    /// Each broken home and the error it must give.
    #[test]
    fn broken_homes_are_refused_with_the_reason() {
        let cases = [
            (
                r#"{"rooms": [{"id": "Kitchen", "names": ["kitchen"]}]}"#,
                "not an ASP constant",
            ),
            (
                r#"{"rooms": [{"id": "k1", "names": ["kitchen"]}, {"id": "k1", "names": ["den"]}]}"#,
                "twice",
            ),
            (r#"{"people": [{"id": "me", "names": ["Me"]}]}"#, "reserved"),
            (r#"{"people": [{"id": "carol", "names": []}]}"#, "no names"),
            (
                r#"{"people": [{"id": "carol", "names": ["..."]}]}"#,
                "no words",
            ),
            (
                r#"{"kinds": [{"id": "tea", "category": "drink", "names": ["tea"]}]}"#,
                "category",
            ),
            (
                r#"{"furniture": [{"id": "sofa1", "names": ["sofa"], "room": "den1"}]}"#,
                "room",
            ),
            (r#"{"rooms": [}"#, "1:"),
        ];
        for (json, needle) in cases {
            let e = Vocabulary::from_json(json).expect_err(json).to_string();
            assert!(e.contains(needle), "{json}: {e}");
        }
    }
}
