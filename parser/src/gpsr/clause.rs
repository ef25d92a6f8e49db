//! The clauses of a generator command as the checker reads them: split at "and" and
//! "then", each read by its verb and the slots after it ("from the ..." a source,
//! "to the ..." a destination, "in the ..." a room, "at" and "on" a location).

use super::words::{Item, Slot, Words};
use crate::goal::Look;

/// Who a clause is about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Who {
    Named(String),
    Looks(Look),
}

/// One clause of a command, with its slots.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Clause {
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
    pub(crate) fn kind(&self) -> &'static str {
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
    let s = Scan(words.scan(&c[n..]));
    let missing = |what: &str| format!("no {what} in '{text}'");
    let place = |prep: &str| {
        s.place_after(prep)
            .ok_or_else(|| missing(&format!("place after '{prep}'")))
    };
    let who = || match (s.person(), s.look()) {
        (Some(name), _) => Ok(Who::Named(name)),
        (None, Some(look)) => Ok(Who::Looks(look)),
        _ => Err(missing("person")),
    };
    Ok(match verb.as_str() {
        "go" => Clause::Go {
            to: s.first_place().ok_or_else(|| missing("place"))?,
        },
        "find" if s.has("them") => Clause::FindThem { room: place("in")? },
        "find" => match (s.object(), s.look()) {
            (Some(class), _) => Clause::FindObj {
                class,
                room: s.place_after("in"),
            },
            (None, Some(look)) => Clause::FindPrs {
                look,
                place: s.place_after("in").or_else(|| s.place_after("at")),
            },
            _ => return Err(missing("thing or person")),
        },
        "meet" => Clause::Meet {
            name: s.person().ok_or_else(|| missing("name"))?,
            place: s.place_after("in").or_else(|| s.place_after("at")),
        },
        "take" if s.has("it") => Clause::TakeIt,
        "take" | "guide" if s.has("them") => Clause::GuideThem { to: place("to")? },
        "take" | "guide" if s.person().is_some() || s.look().is_some() => Clause::Guide {
            who: who()?,
            from: place("from")?,
            to: place("to")?,
        },
        "take" => Clause::TakeFrom {
            class: s.object().ok_or_else(|| missing("thing"))?,
            from: place("from")?,
        },
        "place" => Clause::Place { on: place("on")? },
        "deliver" if s.has("it") && s.has("me") => Clause::DeliverMe,
        "deliver" if s.has("it") => Clause::DeliverTo {
            who: who()?,
            room: place("in")?,
        },
        "deliver" => Clause::BringMe {
            class: s.object().ok_or_else(|| missing("thing"))?,
            from: place("from")?,
        },
        "count" => match s.look() {
            Some(look) => Clause::CountPrs {
                look,
                room: place("in")?,
            },
            None => Clause::CountObj {
                class: s.object().ok_or_else(|| missing("thing"))?,
                on: place("on")?,
            },
        },
        "tellme" => match (s.superlative(), s.info()) {
            (Some(superlative), _) => Clause::Extreme {
                superlative,
                class: s.object().ok_or_else(|| missing("thing"))?,
                on: place("on")?,
            },
            (None, Some(info)) => Clause::InfoToMe {
                info,
                at: s.first_place().ok_or_else(|| missing("place"))?,
            },
            _ => return Err(missing("superlative or person information")),
        },
        "tell" => match (s.info(), s.topic(), s.look()) {
            (Some(info), _, _) => {
                let places = s.places();
                match places.as_slice() {
                    [from, to] => Clause::InfoRelay {
                        info,
                        from: from.clone(),
                        to: to.clone(),
                    },
                    _ => return Err(missing("two places")),
                }
            }
            (None, Some(topic), Some(look)) => Clause::TalkTo {
                topic,
                look,
                room: place("in")?,
            },
            (None, Some(topic), None) => Clause::Talk { topic },
            _ => return Err(missing("talk topic")),
        },
        "answer" => match s.look() {
            Some(look) => Clause::AnswerOf {
                look,
                room: place("in")?,
            },
            None => Clause::Answer,
        },
        "greet" => Clause::Greet {
            who: who()?,
            room: place("in")?,
        },
        "follow" if s.has("them") => Clause::FollowThem {
            to: s.place_after("to"),
        },
        "follow" => match (s.person(), s.look()) {
            (Some(name), _) => Clause::FollowName {
                name,
                from: place("from")?,
                to: place("to")?,
            },
            (None, Some(look)) => Clause::FollowPrs {
                look,
                at: s.first_place().ok_or_else(|| missing("place"))?,
            },
            _ => return Err(missing("person")),
        },
        other => return Err(format!("the verb '{other}' in '{text}' is no clause")),
    })
}

/// A clause's items, and the slots the checker looks for in them.
struct Scan(Vec<Item>);

impl Scan {
    fn has(&self, word: &str) -> bool {
        self.0.iter().any(|i| *i == Item::Word(word.to_string()))
    }

    fn slots(&self) -> impl Iterator<Item = &Slot> {
        self.0.iter().filter_map(|i| match i {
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

    fn first_place(&self) -> Option<String> {
        self.places().into_iter().next()
    }

    /// The room or location right after a preposition ("from the couch").
    fn place_after(&self, prep: &str) -> Option<String> {
        let items = &self.0;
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
