//! The clauses of a generator command as the checker reads them: split at "and" and
//! "then", each read by its verb and the slots after it ("from the ..." a source,
//! "to the ..." a destination, "in the ..." a room, "at" and "on" a location).

use super::words::{Item, Slot, Words};
use crate::goal::Look;

/// Who a clause is about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Who {
    Named(String),
    Looks(Look),
}

/// One clause of a command, with its slots.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Clause {
    Go {
        to: String,
    },
    FindObj {
        class: String,
        room: Option<String>,
    },
    FindPrs {
        look: Look,
        place: Option<String>,
    },
    FindThem {
        room: String,
    },
    Meet {
        name: String,
        place: Option<String>,
    },
    TakeIt,
    TakeFrom {
        class: String,
        from: String,
    },
    Place {
        on: String,
    },
    DeliverMe,
    DeliverTo {
        who: Who,
        room: String,
    },
    BringMe {
        class: String,
        from: String,
    },
    CountObj {
        class: String,
        on: String,
    },
    CountPrs {
        look: Look,
        room: String,
    },
    Extreme {
        superlative: String,
        class: String,
        on: String,
    },
    InfoToMe {
        info: String,
        at: String,
    },
    InfoRelay {
        info: String,
        from: String,
        to: String,
    },
    TalkTo {
        topic: String,
        look: Look,
        room: String,
    },
    Talk {
        topic: String,
    },
    AnswerOf {
        look: Look,
        room: String,
    },
    Answer,
    Greet {
        who: Who,
        room: String,
    },
    FollowThem {
        to: Option<String>,
    },
    FollowName {
        name: String,
        from: String,
        to: String,
    },
    FollowPrs {
        look: Look,
        at: String,
    },
    GuideThem {
        to: String,
    },
    Guide {
        who: Who,
        from: String,
        to: String,
    },
}

impl Clause {
    /// The clause's kind, as `categories.md` names the generator's rules.
    pub fn kind(&self) -> &'static str {
        match self {
            Clause::Go { .. } => "goTo",
            Clause::FindObj { .. } => "findObj",
            Clause::FindPrs { .. } => "findPrs",
            Clause::FindThem { .. } => "findThem",
            Clause::Meet { .. } => "meetName",
            Clause::TakeIt => "takeObj",
            Clause::TakeFrom { .. } => "takeObjFromPlcmt",
            Clause::Place { .. } => "placeObjOnPlcmt",
            Clause::DeliverMe => "deliverObjToMe",
            Clause::DeliverTo {
                who: Who::Named(_), ..
            } => "deliverObjToNameAtBeac",
            Clause::DeliverTo { .. } => "deliverObjToPrsInRoom",
            Clause::BringMe { .. } => "bringMeObjFromPlcmt",
            Clause::CountObj { .. } => "countObjOnPlcmt",
            Clause::CountPrs {
                look: Look::Dress { .. },
                ..
            } => "countClothPrsInRoom",
            Clause::CountPrs { .. } => "countPrsInRoom",
            Clause::Extreme { class, .. } if class == crate::domain::OBJECT => "tellObjPropOnPlcmt",
            Clause::Extreme { .. } => "tellCatPropOnPlcmt",
            Clause::InfoToMe { .. } => "tellPrsInfoInLoc",
            Clause::InfoRelay { .. } => "tellPrsInfoAtLocToPrsAtLoc",
            Clause::TalkTo { .. } => "talkInfoToGestPrsInRoom",
            Clause::Talk { .. } => "talkInfo",
            Clause::AnswerOf { .. } => "answerToGestPrsInRoom",
            Clause::Answer => "answerQuestion",
            Clause::Greet {
                who: Who::Named(_), ..
            } => "greetNameInRm",
            Clause::Greet { .. } => "greetClothDscInRm",
            Clause::FollowThem { to: None } => "followPrs",
            Clause::FollowThem { .. } => "followPrsToRoom",
            Clause::FollowName { .. } => "followNameFromBeacToRoom",
            Clause::FollowPrs { .. } => "followPrsAtLoc",
            Clause::GuideThem { .. } => "guidePrsToBeacon",
            Clause::Guide {
                who: Who::Named(_), ..
            } => "guideNameFromBeacToBeac",
            Clause::Guide {
                who: Who::Looks(Look::Dress { .. }),
                ..
            } => "guideClothPrsFromBeacToBeac",
            Clause::Guide { .. } => "guidePrsFromBeacToBeac",
        }
    }
}

/// The clauses of a command's words, or what could not be read.
pub(crate) fn clauses(words: &Words, all: &[String]) -> Result<Vec<Clause>, String> {
    all.split(|w| w == "and" || w == "then")
        .filter(|c| !c.is_empty())
        .map(|c| clause(words, c))
        .collect()
}

fn clause(words: &Words, c: &[String]) -> Result<Clause, String> {
    let text = c.join(" ");
    let (verb, n) = words
        .verb(c)
        .ok_or_else(|| format!("no verb the checker knows in '{text}'"))?;
    let s = Scan {
        items: words.scan(&c[n..]),
        text,
    };
    match verb.as_str() {
        "go" | "find" | "take" | "place" | "deliver" | "meet" => things(&verb, &s),
        "count" | "tellme" | "tell" | "answer" => talk(&verb, &s),
        "greet" | "follow" | "guide" => people(&verb, &s),
        other => Err(format!("the verb '{other}' in '{}' is no clause", s.text)),
    }
}

/// Going, finding, taking, placing, delivering, meeting: the robot's errands.
fn things(verb: &str, s: &Scan) -> Result<Clause, String> {
    Ok(match verb {
        "go" => Clause::Go {
            to: s.first_place()?,
        },
        "find" if s.has("them") => Clause::FindThem {
            room: s.place("in")?,
        },
        "find" => match (s.object(), s.look()) {
            (Some(class), _) => Clause::FindObj {
                class,
                room: s.place_after("in"),
            },
            (None, Some(look)) => Clause::FindPrs {
                look,
                place: s.place_after("in").or_else(|| s.place_after("at")),
            },
            _ => return Err(s.missing("thing or person")),
        },
        "meet" => Clause::Meet {
            name: s.person().ok_or_else(|| s.missing("name"))?,
            place: s.place_after("in").or_else(|| s.place_after("at")),
        },
        "take" if s.has("it") => Clause::TakeIt,
        "take" if s.has("them") || s.person().is_some() || s.look().is_some() => {
            return people("guide", s);
        }
        "take" => Clause::TakeFrom {
            class: s.need_object()?,
            from: s.place("from")?,
        },
        "place" => Clause::Place { on: s.place("on")? },
        "deliver" if s.has("it") && s.has("me") => Clause::DeliverMe,
        "deliver" if s.has("it") => Clause::DeliverTo {
            who: s.who()?,
            room: s.place("in")?,
        },
        _ => Clause::BringMe {
            class: s.need_object()?,
            from: s.place("from")?,
        },
    })
}

/// Counting, telling and answering.
fn talk(verb: &str, s: &Scan) -> Result<Clause, String> {
    Ok(match (verb, s.look()) {
        ("count", Some(look)) => Clause::CountPrs {
            look,
            room: s.place("in")?,
        },
        ("count", None) => Clause::CountObj {
            class: s.need_object()?,
            on: s.place("on")?,
        },
        ("tellme", _) => match (s.superlative(), s.info()) {
            (Some(superlative), _) => Clause::Extreme {
                superlative,
                class: s.need_object()?,
                on: s.place("on")?,
            },
            (None, Some(info)) => Clause::InfoToMe {
                info,
                at: s.first_place()?,
            },
            _ => return Err(s.missing("superlative or person information")),
        },
        ("tell", look) => match (s.info(), s.topic(), look) {
            (Some(info), _, _) => match s.places().as_slice() {
                [from, to] => Clause::InfoRelay {
                    info,
                    from: from.clone(),
                    to: to.clone(),
                },
                _ => return Err(s.missing("two places")),
            },
            (None, Some(topic), Some(look)) => Clause::TalkTo {
                topic,
                look,
                room: s.place("in")?,
            },
            (None, Some(topic), None) => Clause::Talk { topic },
            _ => return Err(s.missing("talk topic")),
        },
        (_, Some(look)) => Clause::AnswerOf {
            look,
            room: s.place("in")?,
        },
        (_, None) => Clause::Answer,
    })
}

/// Greeting, following and guiding a person.
fn people(verb: &str, s: &Scan) -> Result<Clause, String> {
    Ok(match verb {
        "greet" => Clause::Greet {
            who: s.who()?,
            room: s.place("in")?,
        },
        "follow" if s.has("them") => Clause::FollowThem {
            to: s.place_after("to"),
        },
        "follow" => match s.who()? {
            Who::Named(name) => Clause::FollowName {
                name,
                from: s.place("from")?,
                to: s.place("to")?,
            },
            Who::Looks(look) => Clause::FollowPrs {
                look,
                at: s.first_place()?,
            },
        },
        _ if s.has("them") => Clause::GuideThem { to: s.place("to")? },
        _ => Clause::Guide {
            who: s.who()?,
            from: s.place("from")?,
            to: s.place("to")?,
        },
    })
}

/// A clause's items, and the slots the checker looks for in them.
struct Scan {
    items: Vec<Item>,
    /// The clause, for what is missing from it.
    text: String,
}

impl Scan {
    fn missing(&self, what: &str) -> String {
        format!("no {what} in '{}'", self.text)
    }

    /// The room or location after a preposition, which the clause must have.
    fn place(&self, prep: &str) -> Result<String, String> {
        self.place_after(prep)
            .ok_or_else(|| self.missing(&format!("place after '{prep}'")))
    }

    fn need_object(&self) -> Result<String, String> {
        self.object().ok_or_else(|| self.missing("thing"))
    }

    /// The person named, or else described by how they look.
    fn who(&self) -> Result<Who, String> {
        match (self.person(), self.look()) {
            (Some(name), _) => Ok(Who::Named(name)),
            (None, Some(look)) => Ok(Who::Looks(look)),
            _ => Err(self.missing("person")),
        }
    }

    fn has(&self, word: &str) -> bool {
        self.items
            .iter()
            .any(|i| *i == Item::Word(word.to_string()))
    }

    fn slots(&self) -> impl Iterator<Item = &Slot> {
        self.items.iter().filter_map(|i| match i {
            Item::Slot(s) => Some(s),
            Item::Word(_) => None,
        })
    }

    fn object(&self) -> Option<String> {
        self.slots().find_map(|s| match s {
            Slot::Kind(k) | Slot::Category(k) => Some(k.clone()),
            Slot::Object => Some(crate::domain::OBJECT.to_string()),
            _ => None,
        })
    }

    fn person(&self) -> Option<String> {
        self.slots().find_map(|s| match s {
            Slot::Person(p) => Some(p.clone()),
            _ => None,
        })
    }

    /// A gesture or posture, or a colour before a garment.
    fn look(&self) -> Option<Look> {
        let slots: Vec<&Slot> = self.slots().collect();
        for (k, s) in slots.iter().enumerate() {
            match (s, slots.get(k + 1)) {
                (Slot::Gesture(g), _) => return Some(Look::Gesture(g.clone())),
                (Slot::Posture(p), _) => return Some(Look::Posture(p.clone())),
                (Slot::Colour(c), Some(Slot::Garment(g))) => {
                    return Some(Look::Dress {
                        colour: c.clone(),
                        garment: g.clone(),
                    });
                }
                _ => {}
            }
        }
        None
    }

    fn topic(&self) -> Option<String> {
        self.slots().find_map(|s| match s {
            Slot::Topic(t) => Some(t.clone()),
            _ => None,
        })
    }

    fn superlative(&self) -> Option<String> {
        self.slots().find_map(|s| match s {
            Slot::Superlative(t) => Some(t.clone()),
            _ => None,
        })
    }

    fn info(&self) -> Option<String> {
        self.slots().find_map(|s| match s {
            Slot::Info(t) => Some(t.clone()),
            _ => None,
        })
    }

    fn places(&self) -> Vec<String> {
        self.slots()
            .filter_map(|s| match s {
                Slot::Room(p) | Slot::Location(p) => Some(p.clone()),
                _ => None,
            })
            .collect()
    }

    fn first_place(&self) -> Result<String, String> {
        self.places()
            .into_iter()
            .next()
            .ok_or_else(|| self.missing("place"))
    }

    /// The room or location right after a preposition ("from the couch").
    fn place_after(&self, prep: &str) -> Option<String> {
        let items = &self.items;
        items.iter().enumerate().find_map(|(k, item)| {
            if *item != Item::Word(prep.to_string()) {
                return None;
            }
            let rest = items.get(k + 1..)?;
            rest.iter()
                .find(|i| !matches!(i, Item::Word(w) if w == "the" || w == "a" || w == "an"))
                .and_then(|i| match i {
                    Item::Slot(Slot::Room(p) | Slot::Location(p)) => Some(p.clone()),
                    _ => None,
                })
        })
    }
}
