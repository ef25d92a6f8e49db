//! Answers to questions people ask the robot, from what it believes.

use steward_executive::speech::Names;
use steward_executive::{Executive, FluentRole};
use steward_parser::{Query, Referent};

/// The thing symbols a referent may mean.
fn things(r: &Referent, exec: &Executive) -> Vec<String> {
    match r {
        Referent::Object(o) => vec![o.clone()],
        Referent::Kind(k) => exec.things_of(k),
        Referent::Category(c) => exec
            .home()
            .kinds
            .iter()
            .filter(|k| &k.category == c)
            .flat_map(|k| exec.things_of(&k.id))
            .collect(),
        _ => vec![],
    }
}

fn what(r: &Referent, exec: &Executive) -> String {
    let names = Names {
        home: exec.home(),
        roles: exec.roles(),
    };
    match r {
        Referent::Object(o) | Referent::Kind(o) => format!("the {}", names.kind(o)),
        Referent::Category(c) => format!("a {c}"),
        Referent::Person(p) => names.person(p),
        Referent::Place(p) => names.place(&p.symbol),
        Referent::Speaker => "you".into(),
        Referent::Robot => "me".into(),
    }
}

/// Where the robot believes a thing is: furniture before rooms.
fn whereabouts(thing: &str, exec: &Executive) -> Option<String> {
    let names = Names {
        home: exec.home(),
        roles: exec.roles(),
    };
    let mut rooms = None;
    for (c, v) in exec.state().values() {
        if !exec.roles().plays(c, FluentRole::BelievedAt) || v.name() != Some("true") {
            continue;
        }
        let args = c.args();
        if args.first().map(ToString::to_string).as_deref() != Some(thing) {
            continue;
        }
        let Some(place) = args.get(1).map(ToString::to_string) else {
            continue;
        };
        if exec.home().room(&place).is_some() {
            rooms.get_or_insert(names.at(&place));
        } else {
            return Some(names.at(&place));
        }
    }
    rooms
}

pub fn answer(q: &Query, exec: &Executive, _speaker: &str) -> String {
    let names = Names {
        home: exec.home(),
        roles: exec.roles(),
    };
    match q {
        Query::WhereIs { what: r } => {
            let found: Vec<String> = things(r, exec)
                .iter()
                .filter_map(|t| whereabouts(t, exec))
                .collect();
            match found.first() {
                Some(at) => format!("I believe {} is {at}.", what(r, exec)),
                None => format!("I do not know where {} is.", what(r, exec)),
            }
        }
        Query::WhereAreYou => match exec.state().get(&exec.roles().robot_at()) {
            Some(p) => format!("I am at {}.", names.place(&p.to_string())),
            None => "I do not know where I am.".into(),
        },
        Query::WhatDoing => match exec.doing() {
            Some(d) => format!(
                "I am serving order {} ({}): {}: now {} {}.",
                d.order, d.speaker, d.text, d.step, d.action
            ),
            None if exec.busy() => "I am about to start an order.".into(),
            None => "Nothing. What can I do for you?".into(),
        },
        Query::WhatKnow { .. } => {
            let b = exec.beliefs();
            if b.is_empty() {
                "Nothing yet.".into()
            } else {
                format!("I know that {}.", b.join("; "))
            }
        }
        Query::WhatCanDo => super::English::of(exec).can_do(),
        Query::WhoAreYou => "I am steward, a service robot.".into(),
        Query::Holding { what: r } => {
            let held: Vec<String> = things(r, exec)
                .into_iter()
                .filter(|t| {
                    exec.state().values().any(|(c, v)| {
                        exec.roles().plays(c, FluentRole::Located)
                            && c.args().first().map(ToString::to_string).as_deref()
                                == Some(t.as_str())
                            && v.name().is_some_and(|h| exec.roles().is_carrier(h))
                    })
                })
                .collect();
            if held.is_empty() {
                format!("No, I do not have {}.", what(r, exec))
            } else {
                format!("Yes, I have {}.", what(r, exec))
            }
        }
        Query::Seen { what: r } => {
            let seen = things(r, exec).iter().find_map(|t| whereabouts(t, exec));
            match seen {
                Some(at) => format!("Yes: {} is {at}.", what(r, exec)),
                None => format!("No, I have not seen {}.", what(r, exec)),
            }
        }
        _ => "I cannot answer that yet.".into(),
    }
}
