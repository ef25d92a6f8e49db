//! Statements and fragments: answers to "where is the pepsi?" (a place, a place phrase,
//! "I don't know", "it is not on the cabinet", "the pepsi is on the end table"), who
//! the speaker is ("I am Alice"), and interjections (yes, no, hello, thanks, goodbye).
//!
//! An answer is about the object of the pending question when it says "it" or names
//! that object's kind (or category); a statement naming another kind is about the
//! context's instance of that kind (`{kind}1` when none is known).

use super::refer::{self, Head, Np, PlaceExpr, Pronoun};
use super::{Problem, Reader};
use crate::context::Question;
use crate::lf;
use crate::utterance::{Belief, Place, PlaceSort, Unsupported, Utterance};
use crate::vocabulary::{Class, Vocabulary};
use steward_grammar::Term;

/// The statements of a conjunction, in order.
fn conjuncts(t: &Term) -> Vec<&Term> {
    match super::shape(&t.as_predicate()) {
        Some((lf::AND | lf::THEN, [l, r])) => {
            let mut all = conjuncts(l);
            all.extend(conjuncts(r));
            all
        }
        _ => vec![t],
    }
}

/// A statement, `S[dcl]`.
pub(super) fn read(r: &mut Reader<'_>, t: &Term) -> Result<Utterance, Problem> {
    let parts = conjuncts(t);
    if let [only] = parts.as_slice()
        && let Some((lf::BE, [_, who])) = super::shape(&only.as_predicate())
    {
        return identity(r, who);
    }
    let mut facts = Vec::new();
    for part in parts {
        facts.extend(belief(r, part)?);
    }
    Ok(Utterance::Answer { facts })
}

/// "I am Alice": the speaker is a person of the home.
fn identity(r: &Reader<'_>, who: &Term) -> Result<Utterance, Problem> {
    let n = refer::np(who, r.vocab)?;
    match n.head {
        Head::Person(person) => Ok(Utterance::Identity { person }),
        _ => Err(Unsupported::Statement.into()),
    }
}

/// The beliefs one statement gives.
fn belief(r: &mut Reader<'_>, t: &Term) -> Result<Vec<Belief>, Problem> {
    match super::shape(&t.as_predicate()) {
        Some((lf::IS, [subject, where_])) => {
            // "It is not in the kitchen but in the dining room": places conjoined.
            let object = subject_object(r, subject)?;
            conjuncts(where_)
                .into_iter()
                .map(|w| located(&object, &refer::place_expr(w, r.vocab)?, r.vocab))
                .collect()
        }
        Some((lf::HAS, [who, thing])) => {
            let object = subject_object(r, thing)?;
            let person = refer::np(who, r.vocab)?;
            let place = match person.head {
                Head::Person(p) => Place {
                    symbol: p,
                    sort: PlaceSort::Person,
                },
                Head::Speaker => Place {
                    symbol: r.speaker()?,
                    sort: PlaceSort::Person,
                },
                _ => return Err(Unsupported::Statement.into()),
            };
            Ok(vec![Belief::At { object, place }])
        }
        Some((lf::DONTKNOW, [])) => match &r.ctx.question {
            Some(Question::WhereIs { object, .. }) => Ok(vec![Belief::NeedSearch {
                object: object.clone(),
            }]),
            _ => Err(Unsupported::NothingAsked.into()),
        },
        Some((lf::BE, _)) => Err(Unsupported::Statement.into()),
        _ => Err(Problem::Meaningless(t.to_string())),
    }
}

/// The belief that `object` is (or is not) at a place.
fn located(object: &str, p: &PlaceExpr, vocab: &Vocabulary) -> Result<Belief, Problem> {
    let place = refer::resolve_place(&p.place).ok_or_else(|| Problem::place(&p.place, vocab))?;
    let object = object.to_string();
    Ok(if p.negated {
        Belief::NotAt { object, place }
    } else {
        Belief::At { object, place }
    })
}

/// The symbol of the thing a statement is about.
fn subject_object(r: &Reader<'_>, subject: &Term) -> Result<String, Problem> {
    let n = refer::np(subject, r.vocab)?;
    let asked = match &r.ctx.question {
        Some(Question::WhereIs { object, kind }) => Some((object.as_str(), kind.as_str())),
        _ => None,
    };
    match &n.head {
        Head::Pronoun(p @ (Pronoun::It | Pronoun::Them)) => match asked {
            Some((object, _)) => Ok(object.to_string()),
            None => Err(Unsupported::NoReferent {
                word: p.word().to_string(),
            }
            .into()),
        },
        Head::Things(d) => {
            if let Some((object, kind)) = asked {
                let kinds_category = r.vocab.category_of(kind);
                if d.class == kind || kinds_category == Some(d.class.as_str()) {
                    return Ok(object.to_string());
                }
            }
            match r.vocab.class_of(&d.class) {
                Some(Class::Kind { .. }) => Ok(r.ctx.instance_of(&d.class)),
                // "The drink is in the kitchen" with no drink asked about: which one?
                _ => Err(Unsupported::NoReferent {
                    word: refer::describe(&n, r.vocab),
                }
                .into()),
            }
        }
        _ => Err(Unsupported::Statement.into()),
    }
}

/// The object of the pending where-question.
fn asked_object(r: &Reader<'_>) -> Option<String> {
    match &r.ctx.question {
        Some(Question::WhereIs { object, .. }) => Some(object.clone()),
        _ => None,
    }
}

/// A place on its own, `PP[loc]`: the answer to a where-question.
pub(super) fn place_fragment(r: &mut Reader<'_>, t: &Term) -> Result<Utterance, Problem> {
    let mut facts = Vec::new();
    for part in conjuncts(t) {
        let p = refer::place_expr(part, r.vocab)?;
        let Some(object) = asked_object(r) else {
            return Err(Unsupported::NothingAsked.into());
        };
        facts.push(located(&object, &p, r.vocab)?);
    }
    Ok(Utterance::Answer { facts })
}

/// A noun phrase on its own: a place answering a where-question ("the dining table";
/// a person: she has it), a name ("Alice": the speaker is Alice), or a thing, ordered
/// ("a coke, please") when the robot asked for an order or asked nothing.
pub(super) fn np_fragment(r: &mut Reader<'_>, t: &Term) -> Result<Utterance, Problem> {
    let n: Np = refer::np(t, r.vocab)?;
    let asked = asked_object(r);
    match (&n.head, asked) {
        (Head::Place(_) | Head::Person(_), Some(object)) => {
            let p = PlaceExpr {
                preposition: lf::AT.to_string(),
                place: n,
                negated: false,
            };
            Ok(Utterance::Answer {
                facts: vec![located(&object, &p, r.vocab)?],
            })
        }
        (Head::Person(person), None) => Ok(Utterance::Identity {
            person: person.clone(),
        }),
        (Head::Things(_) | Head::Many(_), None) => {
            if matches!(r.ctx.question, Some(Question::Name)) {
                return Err(Unsupported::Statement.into());
            }
            let order = Term::apply_all(
                Term::constant(lf::BRING),
                [t.clone(), Term::constant(lf::ME)],
            );
            super::command::read(r, &order)
        }
        (Head::Place(_), None) => Err(Unsupported::NothingAsked.into()),
        _ => Err(Unsupported::Statement.into()),
    }
}

/// An interjection, `S[intj]`.
pub(super) fn interjection(t: &Term) -> Result<Utterance, Problem> {
    match super::shape(&t.as_predicate()) {
        Some((lf::YES, [])) => Ok(Utterance::Affirm),
        Some((lf::NO, [])) => Ok(Utterance::Deny),
        Some((lf::HELLO, [])) => Err(Unsupported::Greeting.into()),
        Some((lf::THANKS, [])) => Err(Unsupported::Thanks.into()),
        Some((lf::BYE, [])) => Err(Unsupported::Farewell.into()),
        Some((lf::STOP, [])) => Ok(Utterance::Stop),
        _ => Err(Problem::Meaningless(t.to_string())),
    }
}
