//! What the robot forgets when an order ends: where it did not find things and what it
//! searched (always), and without memory across orders all it learned of the world.

use super::*;

impl Executive {
    /// What was searched, and where things were not found, belong to the order that
    /// searched: people move things between orders, and a look that found no pepsi on
    /// the end table for Alice says nothing of it when Bob says it is there now. Where
    /// things were seen stays (with memory). Whether anything was forgotten.
    fn forget_the_search(&mut self) -> bool {
        let searched: Vec<Term> = self
            .state
            .values()
            .filter(|(c, v)| self.roles.plays(c, FluentRole::Searched) && v.name() == Some("true"))
            .map(|(c, _)| c.clone())
            .collect();
        let not_found: Vec<(Term, Term)> = self
            .state
            .exclusions()
            .filter(|(c, v)| {
                self.roles.plays(c, FluentRole::Located)
                    && v.name().is_some_and(|h| self.home.location(h).is_some())
            })
            .cloned()
            .collect();
        self.reset(&searched);
        let forgot = !searched.is_empty() || !not_found.is_empty();
        for (c, v) in not_found {
            self.state.include(&c, &v);
        }
        forgot
    }

    /// Without memory across orders, what the robot learned is forgotten when an order
    /// ends: where things and people are, planes, distances, what was searched. What the
    /// robot knows of itself (where it is, what it carries) stays.
    pub(super) fn between_orders(&mut self) {
        let forgot = self.forget_the_search();
        if self.config.remember {
            if forgot {
                self.reclose();
            }
            return;
        }
        let learned = [
            FluentRole::Located,
            FluentRole::BelievedAt,
            FluentRole::PlaneThere,
            FluentRole::PlaneBelieved,
            FluentRole::Distance,
            FluentRole::BelievedDistance,
            FluentRole::NeedsSearch,
            FluentRole::Searched,
            FluentRole::PersonAt,
            FluentRole::BelievedPersonAt,
            FluentRole::Looks,
            FluentRole::BelievedLooks,
            FluentRole::Identified,
            FluentRole::Observed,
            FluentRole::LookedAt,
            FluentRole::Surveyed,
        ];
        let carried = |c: &Term, v: &Term| {
            v.name().is_some_and(|h| self.roles.is_carrier(h))
                || c.args()
                    .get(1)
                    .and_then(Term::name)
                    .is_some_and(|h| self.roles.is_carrier(h))
        };
        let forget: Vec<Term> = self
            .state
            .values()
            .filter(|(c, v)| learned.iter().any(|r| self.roles.plays(c, *r)) && !carried(c, v))
            .map(|(c, _)| c.clone())
            .collect();
        self.reset(&forget);
        let excluded: Vec<(Term, Term)> = self
            .state
            .exclusions()
            .filter(|(c, _)| learned.iter().any(|r| self.roles.plays(c, *r)))
            .cloned()
            .collect();
        for (c, _) in excluded {
            if self.state.get(&c).is_none() {
                self.state.forget(&c);
            }
        }
        self.reclose();
    }

    /// Each of `fluents` back to its initial value, or open where it has none.
    fn reset(&mut self, fluents: &[Term]) {
        let initial = State::initial_shared(&self.description);
        for c in fluents {
            match initial.get(c) {
                Some(v) => self.state.set(c.clone(), v.clone()),
                None => self.state.forget(c),
            }
        }
    }

    /// What static laws derived from what was forgotten goes with it, and the state is
    /// closed again.
    fn reclose(&mut self) {
        self.forget_derived();
        if let Err(e) = self.apply(&State::new(), &BTreeSet::new(), None) {
            self.notes.push(Note::Problem(e));
        }
    }
}
