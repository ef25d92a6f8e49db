//! The executive's memory: a snapshot of what it learned and still owes, and the
//! restoring of one at start. A memory is checked whole against the home and the laws
//! before any of it is taken, so a memory that does not fit changes nothing.

use super::roles::FluentRole;
use super::symbols::{Plane, Symbols, Thing};
use super::{ExecError, Executive, Note};
use crate::memory::{FORM, Memory, OrderMemory, PersonMemory, PlaneMemory, ThingMemory};
use nalgebra::Point3;
use steward_reasoner::asp::Term;
use steward_reasoner::bc::Description;
use steward_reasoner::goal::{Goal, parse_facts};
use steward_reasoner::state::{State, show};

/// What a restored memory brought back, for the person told at start.
#[derive(Debug, Clone, PartialEq)]
pub struct Restored {
    pub beliefs: usize,
    pub symbols: usize,
    /// The orders still owed: (id, speaker, what they said).
    pub orders: Vec<(u64, String, String)>,
}

impl Executive {
    /// A snapshot of what the robot learned and the orders it still owes.
    pub fn memory(&self) -> Memory {
        let mut beliefs: Vec<String> = self
            .state
            .values()
            .map(|(c, v)| fact(&self.description, c, v, true))
            .collect();
        beliefs.extend(
            self.state
                .exclusions()
                .map(|(c, v)| fact(&self.description, c, v, false)),
        );
        let running = self.current.as_ref().and_then(|c| c.running.as_ref());
        let answers = self.pending_answer();
        let orders = self
            .current
            .iter()
            .map(|c| &c.order)
            .chain(self.orders.iter())
            .map(|o| OrderMemory {
                id: o.id,
                speaker: o.speaker.clone(),
                text: o.text.clone(),
                goal: o.asked_for.clone(),
            })
            .collect();
        Memory {
            steward_memory: FORM,
            home: self.home.name.clone(),
            beliefs,
            things: self.things_memory(),
            planes: self.planes_memory(),
            orders,
            next_order: self.next_order,
            next_action: self.next_action,
            running: running.map(|r| r.id.0),
            running_call: running.map(|r| r.call.to_string()),
            answers,
            people: self
                .strangers
                .iter()
                .map(|p| PersonMemory {
                    symbol: p.id.clone(),
                    name: p.names.first().cloned().unwrap_or_else(|| p.id.clone()),
                    heard_as: self.people.track(&p.id).map(str::to_string),
                })
                .collect(),
            // The conversation's, added by it: the executive knows no parser.
            words: Vec::new(),
        }
    }

    /// An answer heard while its question's action has not ended yet, as facts: a
    /// steward killed before the action's result must not ask again. With it, that the
    /// question was asked, as its action's effect would have said.
    fn pending_answer(&self) -> Vec<String> {
        let running = self.current.as_ref().and_then(|c| c.running.as_ref());
        let mut answers: Vec<String> = running
            .and_then(|r| r.answer.as_ref())
            .map(|a| {
                a.values()
                    .map(|(c, v)| fact(&self.description, c, v, true))
                    .chain(
                        a.exclusions()
                            .map(|(c, v)| fact(&self.description, c, v, false)),
                    )
                    .collect()
            })
            .unwrap_or_default();
        if let Some((person, thing)) = running
            .filter(|r| r.answer.is_some())
            .and_then(|r| r.asked.as_ref())
            && let Some(c) = self.roles.term(FluentRole::Asked, &[thing, person])
        {
            answers.push(format!("{c}."));
        }
        answers
    }

    /// The things the robot has symbols for, as remembered.
    fn things_memory(&self) -> Vec<ThingMemory> {
        self.symbols
            .things
            .iter()
            .map(|t| ThingMemory {
                symbol: t.symbol.clone(),
                kind: t.kind.clone(),
                position: t.position.map(|p| [p.x, p.y, p.z]),
                spread: t.spread.is_finite().then_some(t.spread),
                votes: t.votes,
            })
            .collect()
    }

    /// The planes the robot has symbols for, as remembered.
    fn planes_memory(&self) -> Vec<PlaneMemory> {
        self.symbols
            .planes
            .iter()
            .map(|p| PlaneMemory {
                symbol: p.symbol.clone(),
                furniture: p.furniture.clone(),
                height: p.height,
                seen: p.seen,
            })
            .collect()
    }

    /// Takes back what a memory holds, in place of what the executive knows: its
    /// symbols, beliefs and open orders. The orders wait until the robot said where it
    /// stands, then are served in turn. A memory that does not fit this home or these
    /// laws is refused whole, saying what does not fit, and nothing changes.
    pub fn restore(&mut self, m: &Memory) -> Result<Restored, ExecError> {
        let unfit = |why: String| ExecError::Memory(why);
        if m.home != self.home.name {
            return Err(unfit(format!(
                "it was learned in the home '{}', and this is '{}'",
                m.home, self.home.name
            )));
        }
        let strangers = strangers_of(m, &self.home).map_err(unfit)?;
        let home = super::strangers::with_strangers(&self.home, &strangers);
        let symbols = self.symbols_of(m).map_err(unfit)?;
        let extra = symbols.beyond(&home);
        let description = steward_reasoner::domain::described(&home, &self.laws, &extra)
            .map_err(|e| unfit(format!("its symbols do not fit the laws: {e}")))?;
        let state = beliefs_of(m, &description, &self.roles, &home.robot.start).map_err(unfit)?;
        check_orders(m, &description, &home).map_err(unfit)?;
        let told = answers_of(m, &description).map_err(unfit)?;

        // All of it fits: take it.
        if let Some(r) = self.current.take().and_then(|c| c.running) {
            let _ = self.robot.cancel(r.id);
        }
        // What the robot was doing for the steward that saved this memory.
        let left = m.running.map(steward_core::robot::ActionId);
        if let Some(id) = left {
            let _ = self.robot.cancel_left(id);
        }
        self.orders.clear();
        self.home = home;
        self.strangers = strangers;
        for p in &m.people {
            if let Some(t) = &p.heard_as {
                self.people.bind(t, &p.symbol);
            }
        }
        self.made = symbols.made;
        self.symbols = symbols;
        self.description = description;
        self.state = state;
        self.cache.clear();
        self.generation += 1;
        self.last_learned.clear();
        let mut restored = Restored {
            beliefs: m.beliefs.len(),
            symbols: self.symbols.made,
            orders: Vec::new(),
        };
        restored.orders = self.take_back_orders(&m.orders);
        // A fresh symbol an order needed changes the domain once more.
        self.remake_domain();
        let highest = m.orders.iter().map(|o| o.id + 1).max().unwrap_or(1);
        self.next_order = m.next_order.max(highest).max(1);
        self.next_action = self.next_action.max(m.next_action);
        // An answer heard before the saving steward's question had ended: told now,
        // as it would have been then, so that the question is not asked again.
        if !told.is_empty() {
            let lines = told.values().map(|(c, v)| show(c, v)).collect();
            self.learn(&told, lines);
        }
        // The robot may have moved, or been restarted, or finished the action it was
        // doing, while the executive was down: its word is taken over the memory's.
        let done = self.take_robots_word(left, m.running_call.as_deref());
        if let Some(served) = done {
            restored.orders.retain(|(id, _, _)| *id != served);
        }
        Ok(restored)
    }

    /// Queues the orders of a memory, each read against the laws; one that cannot be
    /// is a problem said, not an error. Returns those taken: (id, speaker, text).
    fn take_back_orders(&mut self, orders: &[OrderMemory]) -> Vec<(u64, String, String)> {
        let mut taken = Vec::new();
        for o in orders {
            let rename = |n: &str| self.roles.rename(n);
            let goal =
                steward_reasoner::goal::Goal::parse_named(&o.goal, &self.description, &rename)
                    .map_err(super::ExecError::Goal);
            match goal.and_then(|g| self.make_order(o.id, g, &o.speaker, &o.text)) {
                Ok(mut order) => {
                    // The first was being served: what it asked is still asked.
                    order.resumed = taken.is_empty();
                    taken.push((o.id, o.speaker.clone(), o.text.clone()));
                    self.orders.push_back(order);
                }
                Err(e) => self.notes.push(Note::Problem(format!(
                    "order {} ({:?}) could not be taken back: {e}",
                    o.id, o.text
                ))),
            }
        }
        taken
    }

    /// The symbols of a memory, each checked against the home.
    fn symbols_of(&self, m: &Memory) -> Result<Symbols, String> {
        let mut symbols = Symbols::from_home(&self.home);
        let base = symbols.clone();
        let mut things = Vec::new();
        for t in &m.things {
            if self.home.kind(&t.kind).is_none() {
                return Err(format!(
                    "{} is of a kind '{}' this home has not",
                    t.symbol, t.kind
                ));
            }
            check_symbol(&t.symbol)?;
            let position = match t.position {
                Some(p) if p.iter().all(|x| x.is_finite()) => Some(Point3::new(p[0], p[1], p[2])),
                Some(p) => return Err(format!("{} is at {p:?}, which is not a place", t.symbol)),
                None => None,
            };
            let spread = match t.spread {
                Some(s) if s.is_finite() && s >= 0.0 => s,
                Some(s) => return Err(format!("{} has a spread of {s}", t.symbol)),
                None => f64::INFINITY,
            };
            if things.iter().any(|x: &Thing| x.symbol == t.symbol) {
                return Err(format!("{} is in it twice", t.symbol));
            }
            things.push(Thing {
                symbol: t.symbol.clone(),
                kind: t.kind.clone(),
                position,
                spread,
                votes: t.votes,
                misnamed: Default::default(),
            });
        }
        let mut planes = Vec::new();
        for p in &m.planes {
            if self.home.furniture(&p.furniture).is_none() {
                return Err(format!(
                    "{} is a plane of '{}', which this home has not",
                    p.symbol, p.furniture
                ));
            }
            check_symbol(&p.symbol)?;
            if !p.height.is_finite() {
                return Err(format!("{} has a height of {}", p.symbol, p.height));
            }
            if planes.iter().any(|x: &Plane| x.symbol == p.symbol) {
                return Err(format!("{} is in it twice", p.symbol));
            }
            planes.push(Plane {
                symbol: p.symbol.clone(),
                furniture: p.furniture.clone(),
                height: p.height,
                seen: p.seen,
            });
        }
        // The home's own symbols stay, whatever the memory says of them.
        for t in &base.things {
            if !things.iter().any(|x| x.symbol == t.symbol) {
                things.push(t.clone());
            }
        }
        for p in &base.planes {
            if !planes.iter().any(|x| x.symbol == p.symbol) {
                planes.push(p.clone());
            }
        }
        symbols.things = things;
        symbols.planes = planes;
        let made = symbols.beyond(&self.home);
        symbols.made = made.things.len() + made.planes.len();
        Ok(symbols)
    }
}

/// A symbol steward could have made: a lower-case ASP constant.
fn check_symbol(s: &str) -> Result<(), String> {
    let mut chars = s.chars();
    let ok = chars.next().is_some_and(|c| c.is_ascii_lowercase())
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if ok {
        Ok(())
    } else {
        Err(format!("{s:?} is not a symbol steward makes"))
    }
}

/// A fluent's value as a fact the goal reader reads back: `gripperempty.`,
/// `-gripperempty.`, `roboloc(kitchen1).`, and for an excluded value
/// `-objloc(pepsi1,gripper).`.
fn fact(d: &Description, fluent: &Term, value: &Term, holds: bool) -> String {
    let name = fluent.name().unwrap_or_default();
    let boolean = d
        .constant(name, fluent.args().len())
        .is_some_and(|c| c.is_boolean(d));
    if boolean {
        let is_true = (value.name() == Some("true")) == holds;
        return format!("{}{fluent}.", if is_true { "" } else { "-" });
    }
    let mut args = fluent.args().to_vec();
    args.push(value.clone());
    format!(
        "{}{}.",
        if holds { "" } else { "-" },
        Term::app(name.to_string(), args)
    )
}

/// The belief state of a memory: the domain's initial state, where the robot starts, and
/// then every belief, each read against the laws.
fn beliefs_of(
    m: &Memory,
    d: &Description,
    roles: &super::Roles,
    start: &str,
) -> Result<State, String> {
    let mut state = State::initial(d);
    state.set(roles.robot_at(), Term::sym(start.to_string()));
    for (i, b) in m.beliefs.iter().enumerate() {
        let facts =
            parse_facts(b, d).map_err(|e| format!("belief {} ({b:?}): {}", i + 1, e.message))?;
        if facts.len() != 1 {
            return Err(format!("belief {} ({b:?}) is not one fact", i + 1));
        }
        state.apply(d, &facts[0]);
    }
    Ok(state)
}

/// Each order of a memory reads as a goal of these laws, given by a person of this home.
fn check_orders(
    m: &Memory,
    description: &Description,
    home: &steward_core::home::Home,
) -> Result<(), String> {
    for o in &m.orders {
        Goal::parse(&o.goal, description)
            .map_err(|e| format!("order {} ({:?}): {e}", o.id, o.text))?;
        if home.person(&o.speaker).is_none() {
            return Err(format!(
                "order {} was given by '{}', who is not of this home",
                o.id, o.speaker
            ));
        }
    }
    Ok(())
}

/// The answers a memory kept (heard before their question's action had ended), as
/// facts of these laws.
fn answers_of(m: &Memory, description: &Description) -> Result<State, String> {
    let mut told = State::new();
    for (i, b) in m.answers.iter().enumerate() {
        let facts = parse_facts(b, description)
            .map_err(|e| format!("answer {} ({b:?}): {}", i + 1, e.message))?;
        for f in &facts {
            told.apply(description, f);
        }
    }
    Ok(told)
}

/// The people of a memory whom the arena does not know, each with a symbol that fits.
fn strangers_of(
    m: &Memory,
    home: &steward_core::home::Home,
) -> Result<Vec<steward_core::home::Person>, String> {
    let mut out: Vec<steward_core::home::Person> = Vec::new();
    if m.people.len() > super::strangers::MAX_STRANGERS {
        return Err(format!(
            "people: {} listed, more than the {} a run may meet",
            m.people.len(),
            super::strangers::MAX_STRANGERS
        ));
    }
    for p in &m.people {
        let fits = super::strangers::symbol_for(&p.symbol).as_deref() == Some(p.symbol.as_str());
        if !fits || p.name.trim().is_empty() {
            return Err(format!(
                "people: '{}' ({:?}) is not a person's symbol and name",
                p.symbol, p.name
            ));
        }
        if home.person(&p.symbol).is_some() || out.iter().any(|o| o.id == p.symbol) {
            return Err(format!(
                "people: '{}' is a person of the arena, or listed twice",
                p.symbol
            ));
        }
        out.push(steward_core::home::Person {
            id: p.symbol.clone(),
            names: vec![p.name.clone()],
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ExecConfig;
    use crate::testing::Still;
    use steward_core::home::Home;

    fn executive() -> Executive {
        let config = ExecConfig {
            validate: false,
            ..ExecConfig::default()
        };
        Executive::new(Home::paper(), Default::default(), Box::new(Still), config)
            .expect("the paper's domain")
    }

    #[test]
    fn a_memory_restored_is_the_memory_taken() {
        let mut a = executive();
        a.order_text(
            "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1).",
            "alice",
            "bring me a pepsi",
        )
        .unwrap();
        a.order_text(
            "goal(1) :- obtained(O,bob,maxstep), coke(O).\n:- not goal(1).",
            "bob",
            "bring me a coke",
        )
        .unwrap();
        a.symbols.sighting(
            "water",
            Point3::new(8.2, 3.3, 0.6),
            0.02,
            &[],
            crate::symbols::Look::Deliberate,
        );
        a.symbols.sighting(
            "water",
            Point3::new(6.0, 2.0, 0.8),
            0.05,
            &[],
            crate::symbols::Look::Deliberate,
        );
        a.symbols.plane("cabinet1", 0.8);
        a.remake_domain();
        a.tell_text("believeobjloc(water2,diningtable1).", "alice")
            .unwrap();
        let m = a.memory();
        assert_eq!(m.orders.len(), 2);
        assert!(m.things.iter().any(|t| t.symbol == "water2"));

        let mut b = executive();
        let r = b.restore(&m).unwrap();
        assert_eq!(r.orders.len(), 2);
        assert_eq!(r.symbols, 2);
        // The first order's first action was started, and is cancelled, not taken back:
        // the restored executive starts it again once the robot said where it is.
        assert_eq!(m.running, Some(1));
        assert_eq!(m.running_call.as_deref(), Some("askobjloc(pepsi1,alice)"));
        // Alice's answer came while her question's action ran: kept apart, and told to
        // the restored executive, which believes it (with what follows from it).
        let answer = "believeobjloc(water2,diningtable1).".to_string();
        let asked = "asked(pepsi1,alice).".to_string();
        assert_eq!(m.answers, vec![answer.clone(), asked.clone()]);
        assert!(!m.beliefs.contains(&answer));
        let restored = b.memory();
        assert!(restored.beliefs.contains(&answer), "{restored:?}");
        // The order taken back is no new order: what it asked stays asked.
        assert!(restored.beliefs.contains(&asked), "{restored:?}");
        let m = Memory {
            running: None,
            running_call: None,
            answers: Vec::new(),
            beliefs: Vec::new(),
            ..m
        };
        assert_eq!(
            Memory {
                beliefs: Vec::new(),
                ..restored
            },
            m
        );
        assert!(b.busy());
        // The next order gets a number of its own.
        assert_eq!(
            b.order_text(
                "goal(1) :- obtained(O,alice,maxstep), water(O).\n:- not goal(1).",
                "alice",
                "water"
            )
            .unwrap(),
            3
        );
    }

    #[test]
    fn a_memory_that_does_not_fit_changes_nothing() {
        let mut a = executive();
        a.order_text(
            "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1).",
            "alice",
            "bring me a pepsi",
        )
        .unwrap();
        let before = a.memory();
        let mut m = before.clone();
        m.orders[0].goal =
            "goal(1) :- obtained(O,carol,maxstep), pepsi(O).\n:- not goal(1).".into();
        m.beliefs.push("believeobjloc(pepsi1,endtable1).".into());
        let e = a.restore(&m).unwrap_err();
        assert!(e.to_string().contains("order 1"), "{e}");
        let mut m = before.clone();
        m.things.push(ThingMemory {
            symbol: "Pepsi 9".into(),
            kind: "pepsi".into(),
            position: None,
            spread: None,
            votes: 0,
        });
        let e = a.restore(&m).unwrap_err();
        assert!(e.to_string().contains("not a symbol"), "{e}");
        assert_eq!(a.memory(), before);
    }
}
