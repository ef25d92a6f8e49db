//! Questions to the robot, `S[wh]` and `S[q]`: their content, structured, for the
//! executive to answer from what the robot knows.

use super::refer::{self, Head, Np, Pronoun};
use super::{Problem, Reader};
use crate::context::Question;
use crate::lf;
use crate::utterance::{Query, Referent, Unsupported, Utterance};
use steward_grammar::Term;

pub(super) fn read(r: &Reader<'_>, t: &Term) -> Result<Utterance, Problem> {
    let Some((head, args)) = t.as_predicate() else {
        return Err(Problem::Meaningless(t.to_string()));
    };
    let q = match (head, args.as_slice()) {
        (lf::WHEREIS, [x]) => {
            let n = refer::np(x, r.vocab)?;
            match n.head {
                Head::Robot => Query::WhereAreYou,
                _ => Query::WhereIs {
                    what: referent(r, &n)?,
                },
            }
        }
        (lf::DOING, []) => Query::WhatDoing,
        (lf::KNOWLEDGE, []) => Query::WhatKnow { about: None },
        (lf::KNOWLEDGE, [x]) => Query::WhatKnow {
            about: Some(referent(r, &refer::np(x, r.vocab)?)?),
        },
        (lf::ABILITIES, []) => Query::WhatCanDo,
        (lf::IDENTITY, []) => Query::WhoAreYou,
        (lf::HAVE, [x]) => Query::Holding {
            what: referent(r, &refer::np(x, r.vocab)?)?,
        },
        (lf::SEEN, [x]) => Query::Seen {
            what: referent(r, &refer::np(x, r.vocab)?)?,
        },
        (lf::ISAT, [x, l]) => {
            let what = referent(r, &refer::np(x, r.vocab)?)?;
            let p = refer::place_expr(l, r.vocab)?;
            let place =
                refer::resolve_place(&p.place).ok_or_else(|| Problem::place(&p.place, r.vocab))?;
            Query::IsAt {
                what,
                place,
                negated: p.negated,
            }
        }
        (lf::COUNT, [n, rest @ ..]) => {
            let what = counted(r, n)?;
            let place = match rest {
                [] => None,
                [l] => {
                    let p = refer::place_expr(l, r.vocab)?;
                    Some(
                        refer::resolve_place(&p.place)
                            .ok_or_else(|| Problem::place(&p.place, r.vocab))?,
                    )
                }
                _ => return Err(Problem::Meaningless(t.to_string())),
            };
            Query::HowMany { what, place }
        }
        _ => return Err(Problem::Meaningless(t.to_string())),
    };
    Ok(Utterance::Question(q))
}

/// What `howmany(noun)` counts.
fn counted(r: &Reader<'_>, t: &Term) -> Result<Referent, Problem> {
    match super::shape(&t.as_predicate()) {
        Some((lf::HOWMANY, [noun])) => {
            let as_np = Term::app(Term::constant(lf::ALL), (*noun).clone());
            referent(r, &refer::np(&as_np, r.vocab)?)
        }
        _ => Err(Problem::Meaningless(t.to_string())),
    }
}

/// What a noun phrase in a question is about.
fn referent(r: &Reader<'_>, n: &Np) -> Result<Referent, Problem> {
    Ok(match &n.head {
        Head::Speaker => Referent::Speaker,
        Head::Robot => Referent::Robot,
        Head::Person(p) => Referent::Person(p.clone()),
        Head::Place(p) => Referent::Place(p.clone()),
        Head::Things(d) => match r.vocab.class_of(&d.class) {
            Some(crate::vocabulary::Class::Category) => Referent::Category(d.class.clone()),
            _ => Referent::Kind(d.class.clone()),
        },
        Head::Pronoun(p @ (Pronoun::It | Pronoun::Them)) => match &r.ctx.question {
            Some(Question::WhereIs { object, .. }) => Referent::Object(object.clone()),
            _ => {
                return Err(Unsupported::NoReferent {
                    word: p.word().to_string(),
                }
                .into());
            }
        },
        Head::Any(refer::Sort::Person) => Referent::Category(lf::PERSON.to_string()),
        Head::Any(refer::Sort::Room) => Referent::Category(lf::ROOM.to_string()),
        Head::Any(refer::Sort::Furniture) => Referent::Category(lf::FURNITURE.to_string()),
        _ => return Err(Unsupported::Statement.into()),
    })
}
