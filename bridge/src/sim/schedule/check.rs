//! Checking a schedule against the home: every kind, furniture, person, action and
//! number it names, with the path to a bad one.

use super::{ACTIONS, AnswerStyle, Effect, Rule, Sort, Trigger, signature};
use crate::sim::load::Checker;
use steward_core::DataError;
use steward_core::World;
use steward_core::home::{Home, Point2};

pub(super) fn rules(
    rules: &[Rule],
    file: &str,
    home: &Home,
    world: &World,
) -> Result<(), DataError> {
    let c = Checker { file };
    for (i, rule) in rules.iter().enumerate() {
        check_trigger(&c, &format!("rules[{i}].when"), &rule.when, home)?;
        if rule.then.is_empty() {
            return Err(c.invalid(
                format!("rules[{i}].then"),
                "a rule needs at least one effect",
            ));
        }
        for (j, effect) in rule.then.iter().enumerate() {
            check_effect(&c, &format!("rules[{i}].then[{j}]"), effect, home, world)?;
        }
    }
    Ok(())
}

fn check_trigger(c: &Checker, at: &str, t: &Trigger, home: &Home) -> Result<(), DataError> {
    match (&t.action, t.handovers) {
        (Some(_), Some(_)) => {
            return Err(c.invalid(at, "give either \"action\" or \"handovers\", not both"));
        }
        (None, None) => return Err(c.invalid(at, "give \"action\" or \"handovers\"")),
        (None, Some(0)) => return Err(c.invalid(format!("{at}.handovers"), "counts from 1")),
        (None, Some(_)) => {
            if !t.args.is_empty() {
                return Err(c.invalid(format!("{at}.args"), "a handover trigger takes no args"));
            }
        }
        (Some(action), None) => {
            let Some(sorts) = signature(action) else {
                let known: Vec<&str> = ACTIONS.iter().map(|(n, _)| *n).collect();
                return Err(c.invalid(
                    format!("{at}.action"),
                    format!(
                        "unknown action '{action}'; the domain's are {}",
                        known.join(", ")
                    ),
                ));
            };
            if t.args.len() > sorts.len() {
                return Err(c.invalid(
                    format!("{at}.args"),
                    format!("{action} takes {} argument(s)", sorts.len()),
                ));
            }
            for (k, (pattern, sort)) in t.args.iter().zip(sorts.iter()).enumerate() {
                if pattern != "*" && !pattern_fits(pattern, *sort, home) {
                    return Err(c.invalid(
                        format!("{at}.args[{k}]"),
                        format!("'{pattern}' is not a {sort:?} of the home (or '*')")
                            .to_lowercase(),
                    ));
                }
            }
        }
    }
    if t.nth == 0 {
        return Err(c.invalid(format!("{at}.nth"), "counts from 1"));
    }
    Ok(())
}

fn pattern_fits(pattern: &str, sort: Sort, home: &Home) -> bool {
    let place = |p: &str| home.is_place(p);
    match sort {
        // A thing is named by its kind, or by a symbol the reasoner may give it.
        Sort::Thing => home.kind(pattern).is_some() || steward_core::home::is_symbol(pattern),
        Sort::Person => home.person(pattern).is_some(),
        Sort::Place => place(pattern),
        Sort::Plane => home.planes().any(|(p, _, _)| p == pattern),
    }
}

/// Where in the schedule an effect is, to check the names it uses against the home.
struct Names<'a> {
    c: &'a Checker<'a>,
    at: &'a str,
    home: &'a Home,
}

impl Names<'_> {
    fn kind(&self, field: &str, k: &str) -> Result<(), DataError> {
        if self.home.kind(k).is_some() {
            Ok(())
        } else {
            Err(self.invalid(field, format!("unknown kind '{k}'")))
        }
    }

    fn furniture(&self, field: &str, f: &str) -> Result<(), DataError> {
        if self.home.furniture(f).is_some() {
            Ok(())
        } else {
            Err(self.invalid(field, format!("unknown furniture '{f}'")))
        }
    }

    fn person(&self, field: &str, p: &str) -> Result<(), DataError> {
        if self.home.person(p).is_some() {
            Ok(())
        } else {
            Err(self.invalid(field, format!("unknown person '{p}'")))
        }
    }

    fn invalid(&self, field: &str, message: impl Into<String>) -> DataError {
        self.c.invalid(format!("{}.{field}", self.at), message)
    }
}

fn check_effect(
    c: &Checker,
    at: &str,
    e: &Effect,
    home: &Home,
    world: &World,
) -> Result<(), DataError> {
    let n = Names { c, at, home };
    match e {
        Effect::Misname { .. } | Effect::Miss { .. } | Effect::Hide { .. } => check_vision(&n, e)?,
        Effect::FailGrasp { .. } | Effect::Hit { .. } | Effect::Unstick {} => {}
        Effect::Slip { kind: k } => k.iter().try_for_each(|k| n.kind("slip.kind", k))?,
        Effect::Move {
            object,
            kind: k,
            from,
            to,
            offset,
            plane,
        } => {
            check_moved(&n, object.as_deref(), k.as_deref(), world)?;
            check_move_to(&n, from.as_deref(), to, offset.as_ref(), *plane)?;
        }
        Effect::Answer {
            person: p,
            text,
            style,
            furniture: f,
        } => check_answer(
            &n,
            p.as_deref(),
            text.as_deref(),
            style.as_ref(),
            f.as_deref(),
        )?,
        Effect::Stand { at: f, .. } => n.furniture("stand.at", f)?,
        Effect::Fail { reason, action } => {
            if reason.trim().is_empty() {
                return Err(n.invalid("fail.reason", "say why it fails"));
            }
            if let Some(a) = action
                && signature(a).is_none()
            {
                return Err(n.invalid("fail.action", format!("unknown action '{a}'")));
            }
        }
        Effect::Silent {
            action: Some(a), ..
        } if signature(a).is_none() => {
            return Err(n.invalid("silent.action", format!("unknown action '{a}'")));
        }
        Effect::Silent { .. } => {}
        Effect::Say { person: p, text } => {
            n.person("say.person", p)?;
            if text.trim().is_empty() {
                return Err(n.invalid("say.text", "say something"));
            }
        }
        Effect::MovePerson { person: p, .. } => n.person("move_person.person", p)?,
    }
    Ok(())
}

/// A fault of the camera's: the kinds and furniture it names of the home, and a range
/// that is a length.
fn check_vision(n: &Names, e: &Effect) -> Result<(), DataError> {
    match e {
        Effect::Misname {
            kind: k,
            as_kind,
            on,
            ..
        } => {
            n.kind("misname.kind", k)?;
            n.kind("misname.as", as_kind)?;
            on.iter().try_for_each(|f| n.furniture("misname.on", f))?;
        }
        Effect::Miss { kind: k, on, .. } => {
            n.kind("miss.kind", k)?;
            on.iter().try_for_each(|f| n.furniture("miss.on", f))?;
        }
        Effect::Hide {
            kind: k, range, on, ..
        } => {
            n.kind("hide.kind", k)?;
            n.c.length(&format!("{}.hide.range", n.at), *range)?;
            on.iter().try_for_each(|f| n.furniture("hide.on", f))?;
        }
        _ => {}
    }
    Ok(())
}

/// A forced answer: its person and furniture of the home, and a text or a style.
fn check_answer(
    n: &Names,
    person: Option<&str>,
    text: Option<&str>,
    style: Option<&AnswerStyle>,
    furniture: Option<&str>,
) -> Result<(), DataError> {
    person
        .iter()
        .try_for_each(|p| n.person("answer.person", p))?;
    furniture
        .iter()
        .try_for_each(|f| n.furniture("answer.furniture", f))?;
    match (text, style) {
        (Some(t), None) if !t.trim().is_empty() => Ok(()),
        (None, Some(_)) => Ok(()),
        _ => Err(n.invalid("answer", "give either a \"text\" or a \"style\"")),
    }
}

/// What a `move` moves: one object of the world, or things of a kind of the home.
fn check_moved(
    n: &Names,
    object: Option<&str>,
    kind: Option<&str>,
    world: &World,
) -> Result<(), DataError> {
    match (object, kind) {
        (Some(o), None) => {
            if !world.objects.iter().any(|x| x.id == o) {
                return Err(n.invalid("move.object", format!("unknown object '{o}'")));
            }
            Ok(())
        }
        (None, Some(k)) => n.kind("move.kind", k),
        _ => Err(n.invalid("move", "name either \"object\" or \"kind\"")),
    }
}

/// Where a `move` takes things: furniture of the home, and a place on it that is there.
fn check_move_to(
    n: &Names,
    from: Option<&str>,
    to: &str,
    offset: Option<&Point2>,
    plane: Option<usize>,
) -> Result<(), DataError> {
    from.iter().try_for_each(|f| n.furniture("move.from", f))?;
    n.furniture("move.to", to)?;
    let f = n
        .home
        .furniture(to)
        .ok_or_else(|| n.invalid("move.to", "unknown furniture"))?;
    if let Some(o) = offset
        && (o.x.abs() > f.size.x / 2.0 || o.y.abs() > f.size.y / 2.0)
    {
        return Err(n.invalid(
            "move.offset",
            format!(
                "({}, {}) is off the {} ({} x {} m)",
                o.x, o.y, to, f.size.x, f.size.y
            ),
        ));
    }
    if let Some(p) = plane
        && p >= f.planes.len()
    {
        return Err(n.invalid(
            "move.plane",
            format!("{to} has {} plane(s), counted from 0", f.planes.len()),
        ));
    }
    Ok(())
}
