//! The judge on things: found, taken, placed, delivered, counted and compared, from
//! where they stood at the start and where they ended.

use super::{Judge, Judged, Who};
use crate::sim::world::Whereabouts;

impl Judge<'_> {
    /// The things of a class on a placement at the start (ids and kinds).
    pub(super) fn things_on(&self, class: &str, on: &str) -> Vec<(String, String)> {
        self.before
            .objects
            .iter()
            .filter(|o| o.on == on && self.in_class(&o.kind, class))
            .map(|o| (o.id.clone(), o.kind.clone()))
            .collect()
    }

    /// Whether a placement is a site or in it.
    pub(super) fn on_site(&self, placement: &str, site: &str) -> bool {
        placement == site
            || self
                .home
                .location(placement)
                .is_some_and(|l| l.room == site)
    }

    pub(super) fn find(&self, class: &str, at: Option<&str>) -> Judged {
        let seen = self.before.objects.iter().any(|o| {
            self.in_class(&o.kind, class)
                && at.is_none_or(|s| self.on_site(&o.on, s))
                && (self.visited(&o.on) || self.moved(&o.id))
        });
        Judged::when(seen, || match at {
            Some(s) => format!("the robot never went to where a {class} is at {s}"),
            None => format!("the robot never went to where a {class} is"),
        })
    }

    /// Whether a thing left the placement it started on: the robot grasped it (and may
    /// have put it back there), or it ended elsewhere.
    pub(super) fn moved(&self, id: &str) -> bool {
        if self.end.record.grasped.iter().any(|g| g == id) {
            return true;
        }
        let start = self
            .before
            .objects
            .iter()
            .find(|o| o.id == id)
            .map(|o| o.on.as_str());
        match self.end.object(id).map(|o| &o.location) {
            Some(Whereabouts::On { furniture, .. }) => Some(furniture.as_str()) != start,
            Some(_) => true,
            None => false,
        }
    }

    pub(super) fn take(&self, class: &str, from: Option<&str>) -> Judged {
        let taken = self.before.objects.iter().any(|o| {
            self.in_class(&o.kind, class)
                && from.is_none_or(|s| self.on_site(&o.on, s))
                && self.moved(&o.id)
        });
        Judged::when(taken, || format!("no {class} was taken"))
    }

    pub(super) fn place(&self, class: &str, on: &str) -> Judged {
        let placed = self.end.objects.iter().any(|o| {
            self.in_class(&o.kind, class)
                && matches!(&o.location, Whereabouts::On { furniture, .. } if furniture == on)
                && self.moved(&o.id)
        });
        Judged::when(placed, || format!("no {class} was put on {on}"))
    }

    pub(super) fn deliver(&self, class: &str, to: &Who) -> Judged {
        let whom = self.who(to);
        let right = self
            .end
            .deliveries
            .iter()
            .any(|d| whom.contains(&d.person) && self.in_class(&d.kind, class));
        if right {
            return Judged::yes();
        }
        match self
            .end
            .deliveries
            .iter()
            .find(|d| self.in_class(&d.kind, class))
        {
            Some(d) => Judged::no(format!(
                "the {} went to {}, not {}",
                d.kind,
                d.person,
                Self::shown(to)
            )),
            None => Judged::no(format!("no {class} was delivered to {}", Self::shown(to))),
        }
    }

    /// The kinds of the things of a class on a placement with the superlative's value.
    pub(super) fn extreme(&self, superlative: &str, class: &str, on: &str) -> Option<Vec<String>> {
        let (property, most) = steward_core::home::superlative(superlative)?;
        let value = |kind: &str| self.home.number(kind, property);
        let found: Vec<(f64, String)> = self
            .things_on(class, on)
            .into_iter()
            .filter_map(|(_, k)| value(&k).map(|v| (v, k)))
            .collect();
        let best = found
            .iter()
            .map(|(v, _)| *v)
            .reduce(|a, b| if (b > a) == most { b } else { a })?;
        let mut kinds: Vec<String> = found
            .into_iter()
            .filter(|(v, _)| *v == best)
            .map(|(_, k)| k)
            .collect();
        kinds.dedup();
        Some(kinds)
    }
}
