//! What the executive can be asked about itself: what it waits for, believes, does
//! and plans.

use super::*;

impl Executive {
    /// Who the robot waits for, and about what: (person, thing).
    pub fn question(&self) -> Option<(String, String)> {
        let r = self.current.as_ref()?.running.as_ref()?;
        if r.answer.is_some() {
            return None;
        }
        r.asked.clone()
    }

    /// Whether an order is being served or waits.
    pub fn busy(&self) -> bool {
        self.current.is_some() || !self.orders.is_empty()
    }

    /// The belief state.
    pub fn state(&self) -> &State {
        &self.state
    }

    pub fn description(&self) -> &Description {
        &self.description
    }

    pub fn home(&self) -> &Home {
        &self.home
    }

    /// The thing symbols of a kind the robot has made or may make first.
    pub fn things_of(&self, kind: &str) -> Vec<String> {
        self.symbols
            .of_kind(kind)
            .map(|t| t.symbol.clone())
            .collect()
    }

    /// Which of the laws' names play the executive's roles.
    pub fn roles(&self) -> &Roles {
        &self.roles
    }

    /// What the robot tells people from, now.
    pub(crate) fn teller(&self) -> report::Teller<'_> {
        report::Teller {
            home: &self.home,
            roles: &self.roles,
            state: &self.state,
            people: &self.people,
            knowledge: &self.knowledge,
            symbols: &self.symbols,
        }
    }

    /// What the robot believes, one line a fact: where things are, which planes are
    /// where, what it still has to search.
    pub fn beliefs(&self) -> Vec<String> {
        let names = speech::Names {
            home: &self.home,
            roles: &self.roles,
        };
        let mut out = Vec::new();
        let role = |c: &steward_reasoner::asp::Term| {
            FluentRole::ALL
                .into_iter()
                .find(|r| self.roles.plays(c, *r))
        };
        for (c, v) in self.state.values() {
            let args: Vec<String> = c.args().iter().map(ToString::to_string).collect();
            let is_true = v.name() == Some("true");
            match (role(c), args.as_slice()) {
                (Some(FluentRole::BelievedAt), [o, l])
                    if is_true && self.home.room(l).is_none() =>
                {
                    out.push(format!("{o} is {}", names.at(l)))
                }
                (Some(FluentRole::BelievedAt), [o, l]) if is_true => {
                    out.push(format!("{o} is {} (not sure where)", names.at(l)))
                }
                (Some(FluentRole::PlaneBelieved), [p]) if is_true => {
                    let on = self
                        .symbols
                        .plane_of(p)
                        .map(|x| names.place(&x.furniture))
                        .unwrap_or_default();
                    out.push(format!("{p} is a plane of {on}"))
                }
                (Some(FluentRole::BelievedDistance), [o, d]) if is_true => {
                    out.push(format!("{o} is at distance {d}"))
                }
                (Some(FluentRole::NeedsSearch), [o]) if is_true => {
                    out.push(format!("{o} must be searched for"))
                }
                (Some(FluentRole::Searched), [o, f]) if is_true => {
                    out.push(format!("{o} is not {}", names.at(f)))
                }
                (Some(FluentRole::RobotAt), []) => {
                    out.push(format!("I am at {}", names.place(&v.to_string())))
                }
                _ => {}
            }
        }
        out
    }

    /// Whether the rest of a plan is checked in the background.
    pub fn validates(&self) -> bool {
        self.validator.is_some()
    }

    /// What the executive is doing now.
    pub fn phase(&self) -> Phase {
        match self.presence {
            Presence::Away => return Phase::RobotAway,
            Presence::Resyncing { until } => return Phase::Resyncing { until },
            Presence::Here => {}
        }
        let Some(c) = &self.current else {
            return match self.orders.front() {
                Some(o) => Phase::Planning { order: o.id },
                None => Phase::Idle,
            };
        };
        let Some(r) = &c.running else {
            return Phase::Planning { order: c.order.id };
        };
        if let (Some(why), Some(since)) = (&r.cancelled_because, r.cancelled_at) {
            return Phase::Cancelling {
                order: c.order.id,
                action: r.call.clone(),
                since,
                why: why.clone(),
            };
        }
        let awaiting = match &r.asked {
            Some((person, thing)) if r.answer.is_none() => Awaiting::Answer {
                person: person.clone(),
                thing: thing.clone(),
            },
            _ => Awaiting::Result,
        };
        Phase::Acting {
            order: c.order.id,
            action: r.call.clone(),
            awaiting,
        }
    }

    /// The order being served and the step of its plan the robot is at, if any.
    pub fn doing(&self) -> Option<Doing> {
        let c = self.current.as_ref()?;
        let (step, action) = c.plan.steps().find(|(i, _)| *i >= c.step)?;
        Some(Doing {
            order: c.order.id,
            speaker: c.order.speaker.clone(),
            text: c.order.text.clone(),
            step,
            action: action.clone(),
        })
    }

    /// The plan being carried out, one action a line, the current one marked.
    pub fn plan_lines(&self) -> Vec<String> {
        let Some(c) = &self.current else {
            return vec![];
        };
        let mut out = vec![format!(
            "order {} ({}): {}",
            c.order.id, c.order.speaker, c.order.text
        )];
        for (i, a) in c.plan.steps() {
            let mark = if i == c.step {
                "->"
            } else if i < c.step {
                "ok"
            } else {
                "  "
            };
            out.push(format!("{mark} {i:>2}  {a}"));
        }
        for o in &self.orders {
            out.push(format!("then order {} ({}): {}", o.id, o.speaker, o.text));
        }
        out
    }
}
