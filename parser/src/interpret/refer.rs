//! Reading noun phrases and places in a logical form: `a(pepsi)`, `the(kitchen1)`,
//! `loc(a(coke), from(the(sidetable1)))`, `me`, `it`, `and(a(coke), a(pepsi))`,
//! `on(the(diningtable1))`, `not(in(kitchen1))`; people described,
//! `the(desc(person, gesture(waving)))`, and what is said of them, `info(name, NP)`,
//! `questionof(NP)`; topics, `topic(time)`; superlatives, `the(most(heaviest, drink))`.

use super::Problem;
use crate::goal::Look;
use crate::lf;
use crate::utterance::{Place, PlaceSort, Unsupported};
use crate::vocabulary::{Class, Vocabulary};
use steward_grammar::Term;

/// A pronoun.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Pronoun {
    /// "it": the last thing mentioned.
    It,
    /// "them": the last things mentioned.
    Them,
    /// "him", "her": the last person mentioned.
    Person,
}

impl Pronoun {
    pub(crate) fn word(self) -> &'static str {
        match self {
            Pronoun::It => "it",
            Pronoun::Them => "them",
            Pronoun::Person => "him or her",
        }
    }
}

/// A description of things: of a kind or a category, maybe excluding some.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Description {
    /// A kind or category symbol.
    pub class: String,
    /// Kinds or categories excluded ("a drink other than coke").
    pub except: Vec<String>,
    pub definite: bool,
    pub plural: bool,
    /// "the heaviest": the one that is most so (a symbol of the lexicon's).
    pub superlative: Option<String>,
}

/// The sorts a variable may range over.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Sort {
    Person,
    Room,
    Furniture,
}

impl Sort {
    pub(crate) fn predicate(self) -> &'static str {
        match self {
            Sort::Person => crate::domain::SORT_PERSON,
            Sort::Room => crate::domain::SORT_ROOM,
            Sort::Furniture => crate::domain::SORT_FURNITURE,
        }
    }
}

/// What a noun phrase refers to.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Head {
    /// "me", "I".
    Speaker,
    /// "you".
    Robot,
    Pronoun(Pronoun),
    Person(String),
    Place(Place),
    Things(Description),
    /// "someone", "a room": any of a sort.
    Any(Sort),
    /// "and(x, y)".
    Many(Vec<Np>),
    /// Something the laws can tell: `topic(time)`.
    Topic(String),
    /// Something else to talk about: a question to answer, "a joke", "your name".
    Talk(String),
    /// What can be told of a person: their name, pose or gesture.
    Info {
        what: String,
        about: Box<Np>,
    },
    /// The question a person asks: "the quiz of the person in the office".
    QuestionOf(Box<Np>),
}

/// A restriction on where a thing is: "from the side table".
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Restriction {
    pub preposition: String,
    pub place: Place,
}

/// A noun phrase read: what it refers to, and where.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Np {
    pub head: Head,
    pub restrictions: Vec<Restriction>,
    /// How a person looks ("the waving person"), in the order said.
    pub looks: Vec<Look>,
    /// The logical form it was read from, for identity of descriptions.
    pub term: Term,
}

/// A place expression read: `on(the(diningtable1))`, maybe negated.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct PlaceExpr {
    pub preposition: String,
    pub place: Np,
    pub negated: bool,
}

fn meaningless(t: &Term) -> Problem {
    Problem::Meaningless(t.to_string())
}

fn place_of(symbol: &str, vocab: &Vocabulary) -> Option<Place> {
    let sort = match vocab.class_of(symbol)? {
        Class::Room => PlaceSort::Room,
        Class::Furniture { .. } => PlaceSort::Furniture,
        Class::Waypoint { .. } => PlaceSort::Waypoint,
        Class::Person => PlaceSort::Person,
        _ => return None,
    };
    Some(Place {
        symbol: symbol.to_string(),
        sort,
    })
}

/// Reads a noun phrase.
pub(crate) fn np(t: &Term, vocab: &Vocabulary) -> Result<Np, Problem> {
    let simple = |head| {
        Ok(Np {
            head,
            restrictions: Vec::new(),
            looks: Vec::new(),
            term: t.clone(),
        })
    };
    let Some((name, args)) = t.as_predicate() else {
        return Err(meaningless(t));
    };
    match (name, args.as_slice()) {
        (lf::ME | lf::I, []) => simple(Head::Speaker),
        (lf::YOU, []) => simple(Head::Robot),
        (lf::IT, []) => simple(Head::Pronoun(Pronoun::It)),
        (lf::THEM, []) => simple(Head::Pronoun(Pronoun::Them)),
        (lf::HIM | lf::HER, []) => simple(Head::Pronoun(Pronoun::Person)),
        (topic, _) if lf::TOPICS.contains(&topic) => simple(Head::Talk(topic.to_string())),
        (lf::HELLO, []) => simple(Head::Talk(lf::HELLO.to_string())),
        (lf::TOPIC, [topic]) => simple(Head::Topic(data(topic)?)),
        (lf::INFO, [what, about]) => simple(Head::Info {
            what: data(what)?,
            about: Box::new(np(about, vocab)?),
        }),
        (lf::QUESTIONOF, [who]) => simple(Head::QuestionOf(Box::new(np(who, vocab)?))),
        // "What is the biggest object": the object.
        (lf::WHICH, [x]) => np(x, vocab),
        (symbol, []) => match vocab.class_of(symbol) {
            Some(Class::Person) => simple(Head::Person(symbol.to_string())),
            Some(Class::Room | Class::Furniture { .. } | Class::Waypoint { .. }) => {
                match place_of(symbol, vocab) {
                    Some(p) => simple(Head::Place(p)),
                    None => Err(meaningless(t)),
                }
            }
            _ => Err(meaningless(t)),
        },
        // "Two cokes": as many indefinite things, each a thing of its own (a conjunction
        // of the same indefinite twice is two things, `Builder::things`).
        (lf::NUMBER, [count, noun]) => simple(number(t, count, noun, vocab)?),
        (det @ (lf::A | lf::THE | lf::ALL), [noun]) => {
            let (head, looks) = noun_head(noun, det, vocab)?;
            Ok(Np {
                looks,
                ..simple(head)?
            })
        }
        (lf::LOC, [inner, place]) => located(t, inner, place, vocab),
        (lf::AND, [l, r]) => simple(conjunction(l, r, vocab)?),
        _ => Err(meaningless(t)),
    }
}

/// `number(two, coke)`: so many things, each an indefinite thing of its own.
fn number(t: &Term, count: &Term, noun: &Term, vocab: &Vocabulary) -> Result<Head, Problem> {
    let word = data(count)?;
    let k = lf::NUMBERS
        .iter()
        .find(|(w, _)| *w == word)
        .map(|(_, k)| *k)
        .ok_or_else(|| meaningless(t))?;
    let one = Term::app(Term::constant(lf::A), noun.clone());
    let (head, looks) = noun_head(noun, lf::A, vocab)?;
    if !matches!(head, Head::Things(_)) {
        return Err(Problem::argument(
            &word,
            "I can take a number of things, but not of people: name each person",
        ));
    }
    let item = Np {
        head,
        restrictions: Vec::new(),
        looks,
        term: one,
    };
    Ok(Head::Many(vec![item; k]))
}

/// `loc(NP, PLACE)`: the noun phrase, restricted to the place.
fn located(t: &Term, inner: &Term, place: &Term, vocab: &Vocabulary) -> Result<Np, Problem> {
    let mut base = np(inner, vocab)?;
    // "The name of the person, in the kitchen": the person is in the kitchen.
    let mut target = &mut base;
    while let Head::Info { about: inner, .. } | Head::QuestionOf(inner) = &mut target.head {
        target = inner;
    }
    let p = place_expr(place, vocab)?;
    if p.negated {
        return Err(Problem::Unsupported(Unsupported::Statement));
    }
    let place = resolve_place(&p.place).ok_or_else(|| Problem::place(&p.place, vocab))?;
    target.restrictions.push(Restriction {
        preposition: p.preposition,
        place,
    });
    base.term = t.clone();
    Ok(base)
}

/// `and(x, y)`: the things and people of both sides, a side that is itself a list
/// (with nothing said of where) flattened into it.
fn conjunction(l: &Term, r: &Term, vocab: &Vocabulary) -> Result<Head, Problem> {
    let mut all = Vec::new();
    for side in [l, r] {
        let n = np(side, vocab)?;
        match n.head {
            Head::Many(items) if n.restrictions.is_empty() => all.extend(items),
            _ => all.push(n),
        }
    }
    Ok(Head::Many(all))
}

/// A symbol of the lexicon's, where the laws' words stand (`topic(time)`).
fn data(t: &Term) -> Result<String, Problem> {
    match t.as_predicate() {
        Some((name, args)) if args.is_empty() && steward_asp::is_constant(name) => {
            Ok(name.to_string())
        }
        _ => Err(meaningless(t)),
    }
}

/// How a person looks: `gesture(waving)`, `posture(sitting)`,
/// `dress(red, garment(tshirt))`.
fn look(t: &Term) -> Result<Look, Problem> {
    match super::shape(&t.as_predicate()) {
        Some((lf::GESTURE, [g])) => Ok(Look::Gesture(data(g)?)),
        Some((lf::POSTURE, [p])) => Ok(Look::Posture(data(p)?)),
        Some((lf::DRESS, [colour, garment])) => match super::shape(&garment.as_predicate()) {
            Some((lf::GARMENT, [g])) => Ok(Look::Dress {
                colour: data(colour)?,
                garment: data(g)?,
            }),
            _ => Err(meaningless(t)),
        },
        _ => Err(meaningless(t)),
    }
}

/// A noun under a determiner (`a`, `the`, `all`): what it is and how a person it
/// describes looks.
pub(crate) fn noun(
    noun: &Term,
    det: &str,
    vocab: &Vocabulary,
) -> Result<(Head, Vec<Look>), Problem> {
    noun_head(noun, det, vocab)
}

/// The head of `a(noun)`, `the(noun)` or `all(noun)`, and how a person it describes
/// looks.
fn noun_head(noun: &Term, det: &str, vocab: &Vocabulary) -> Result<(Head, Vec<Look>), Problem> {
    let Some((name, args)) = noun.as_predicate() else {
        return Err(meaningless(noun));
    };
    let plural = det == lf::ALL;
    let things = |class: &str| {
        Head::Things(Description {
            class: class.to_string(),
            except: Vec::new(),
            definite: det != lf::A,
            plural,
            superlative: None,
        })
    };
    let head = match (name, args.as_slice()) {
        (lf::PERSON, []) => Head::Any(Sort::Person),
        (lf::ROOM, []) => Head::Any(Sort::Room),
        (lf::FURNITURE, []) => Head::Any(Sort::Furniture),
        (lf::OBJECT, []) => things(lf::OBJECT),
        (lf::DESC, [base, l]) => {
            let (head, mut looks) = noun_head(base, det, vocab)?;
            if head != Head::Any(Sort::Person) {
                return Err(meaningless(noun));
            }
            looks.push(look(l)?);
            return Ok((head, looks));
        }
        (lf::MOST, [superlative, base]) => match noun_head(base, det, vocab)? {
            (Head::Things(mut d), looks) if d.superlative.is_none() => {
                d.superlative = Some(data(superlative)?);
                return Ok((Head::Things(d), looks));
            }
            _ => return Err(meaningless(noun)),
        },
        (lf::EXCEPT, [base, excluded]) => {
            let (Head::Things(mut d), looks) = noun_head(base, det, vocab)? else {
                return Err(meaningless(noun));
            };
            let ex = np(excluded, vocab)?;
            match ex.head {
                Head::Things(e) if e.except.is_empty() => d.except.push(e.class),
                _ => return Err(meaningless(noun)),
            }
            return Ok((Head::Things(d), looks));
        }
        (topic, []) if lf::TOPICS.contains(&topic) => Head::Talk(topic.to_string()),
        (symbol, []) => match vocab.class_of(symbol) {
            Some(Class::Kind { .. } | Class::Category) => things(symbol),
            Some(Class::Room | Class::Furniture { .. } | Class::Waypoint { .. }) if !plural => {
                place_of(symbol, vocab)
                    .map(Head::Place)
                    .ok_or_else(|| meaningless(noun))?
            }
            _ => return Err(meaningless(noun)),
        },
        _ => return Err(meaningless(noun)),
    };
    Ok((head, Vec::new()))
}

/// Reads a place expression: `on(np)`, `in(np)`, `at(np)`, `from(np)`, `with(np)`,
/// `not(...)`; a bare noun phrase is a place `at` it.
pub(crate) fn place_expr(t: &Term, vocab: &Vocabulary) -> Result<PlaceExpr, Problem> {
    match super::shape(&t.as_predicate()) {
        Some((lf::NOT, [inner])) => {
            let mut p = place_expr(inner, vocab)?;
            p.negated = !p.negated;
            Ok(p)
        }
        Some((prep @ (lf::ON | lf::IN | lf::AT | lf::FROM | lf::WITH), [inner])) => Ok(PlaceExpr {
            preposition: prep.to_string(),
            place: np(inner, vocab)?,
            negated: false,
        }),
        _ => Ok(PlaceExpr {
            preposition: lf::AT.to_string(),
            place: np(t, vocab)?,
            negated: false,
        }),
    }
}

/// The place a noun phrase names, when it names one symbol: a room, a piece of
/// furniture or a person.
pub(crate) fn resolve_place(n: &Np) -> Option<Place> {
    match &n.head {
        Head::Place(p) => Some(p.clone()),
        Head::Person(p) => Some(Place {
            symbol: p.clone(),
            sort: PlaceSort::Person,
        }),
        _ => None,
    }
}

/// A noun phrase in words, for what the robot says back: "the pepsi", "Alice".
pub(crate) fn describe(n: &Np, vocab: &Vocabulary) -> String {
    let name = |s: &str| vocab.get(s).map_or(s.to_string(), |n| n.name().to_string());
    match &n.head {
        Head::Speaker => "you".to_string(),
        Head::Robot => "me".to_string(),
        Head::Pronoun(p) => p.word().to_string(),
        Head::Person(p) => name(p),
        Head::Place(p) => format!("the {}", name(&p.symbol)),
        Head::Things(d) => {
            let noun = if d.plural {
                vocab
                    .get(&d.class)
                    .and_then(|n| n.plurals.first().cloned())
                    .unwrap_or_else(|| name(&d.class))
            } else {
                name(&d.class)
            };
            let det = if d.definite || d.plural { "the" } else { "a" };
            let noun = match &d.superlative {
                Some(most) => format!("{most} {noun}"),
                None => noun,
            };
            let mut s = format!("{det} {noun}");
            for e in &d.except {
                s.push_str(&format!(" other than {}", name(e)));
            }
            s
        }
        Head::Any(Sort::Person) => "someone".to_string(),
        Head::Any(Sort::Room) => "a room".to_string(),
        Head::Any(Sort::Furniture) => "a piece of furniture".to_string(),
        Head::Many(items) => items
            .iter()
            .map(|i| describe(i, vocab))
            .collect::<Vec<_>>()
            .join(" and "),
        Head::Topic(t) | Head::Talk(t) => t.clone(),
        Head::Info { what, about } => format!("the {what} of {}", describe(about, vocab)),
        Head::QuestionOf(who) => format!("the question of {}", describe(who, vocab)),
    }
}
