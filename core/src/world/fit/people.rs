//! The people of a world made for needs: each need's people at its site with its looks
//! and name, the bystanders who match nothing asked there, the operator at the start.

use super::{OPERATOR_AHEAD, SPACING, STANDOFF};
use crate::data::DataError;
use crate::home::{AT_MARGIN, Home, Location, Pose2, RobotStart};
use crate::world::generate::{
    COLOURS, Draw, GARMENTS, GESTURES, GUEST_NAMES, POSTURES, before_at, room_middle,
};
use crate::world::needs::{NEEDS, check_site};
use crate::world::{Clothing, Look, Needs, OPERATOR, PersonNeed, PersonTruth, look_term};
use std::collections::BTreeMap;

/// The people of a world made for needs: those asked for, the bystanders, the operator.
pub(in crate::world) fn people(
    home: &Home,
    draw: &mut Draw,
    needs: &Needs,
    start: &RobotStart,
) -> Result<Vec<PersonTruth>, DataError> {
    let mut crowd = Crowd {
        home,
        draw,
        out: Vec::new(),
        at: BTreeMap::new(),
        visitors: 0,
        names: needs.people.iter().filter_map(|p| p.name.clone()).collect(),
    };
    for (i, need) in needs.people.iter().enumerate() {
        check_site(home, &need.at, &format!("people[{i}].at"))?;
        if let Some(then) = &need.then {
            check_site(home, then, &format!("people[{i}].then"))?;
        }
        let asked: Vec<Look> = asked_at(home, needs, &need.at)
            .into_iter()
            .filter(|l| !need.looks.contains(l))
            .collect();
        for _ in 0..need.count {
            crowd.add(need, &asked, i)?;
        }
    }
    let mut sites: Vec<&str> = needs.people.iter().map(|p| p.at.as_str()).collect();
    sites.dedup();
    for site in sites {
        let asked = asked_at(home, needs, site);
        let nobody = PersonNeed::anyone(site);
        for _ in 0..needs.bystanders {
            crowd.add(&nobody, &asked, usize::MAX)?;
        }
    }
    if needs.operator {
        if !home.guests {
            return Err(DataError::invalid(
                NEEDS,
                "operator",
                "the arena has no guests, so no operator can wait at the start",
            ));
        }
        let (c, s) = (start.pose.theta.cos(), start.pose.theta.sin());
        crowd.out.push(PersonTruth {
            id: OPERATOR.to_string(),
            name: Some("Operator".into()),
            pose: Pose2 {
                x: start.pose.x + OPERATOR_AHEAD * c,
                y: start.pose.y + OPERATOR_AHEAD * s,
                theta: start.pose.theta + std::f64::consts::PI,
            },
            gesture: None,
            posture: None,
            clothes: Vec::new(),
            then: None,
        });
    }
    Ok(crowd.out)
}

/// Every look some need asks for at a site, or at a site it is in or holds (a room
/// and its locations): a count in a room counts the people at its locations.
fn asked_at(home: &Home, needs: &Needs, site: &str) -> Vec<Look> {
    let room_of = |s: &str| home.location(s).map_or(s.to_string(), |l| l.room.clone());
    let related = |s: &str| {
        s == site
            || (home.location(s).is_some() != home.location(site).is_some()
                && room_of(s) == room_of(site))
    };
    needs
        .people
        .iter()
        .filter(|p| related(&p.at))
        .flat_map(|p| p.looks.iter().cloned())
        .collect()
}

/// The people made so far, and how many stand at each location.
struct Crowd<'a, 'd> {
    home: &'a Home,
    draw: &'d mut Draw,
    out: Vec<PersonTruth>,
    at: BTreeMap<String, usize>,
    visitors: usize,
    /// The names the needs ask for: nobody else gives them.
    names: Vec<String>,
}

impl Crowd<'_, '_> {
    /// One person for a need (need `i`; `usize::MAX` for a bystander), with the need's
    /// looks and, drawn, others none of `avoid`.
    fn add(&mut self, need: &PersonNeed, avoid: &[Look], i: usize) -> Result<(), DataError> {
        let (id, name) = self.who(need, i)?;
        let gesture = self.gesture(need, avoid);
        let posture = self.posture(need, avoid);
        let clothes = self.clothes(need, avoid);
        let pose = self.stand(&need.at);
        let then = need.then.as_deref().map(|s| self.stand(s));
        self.out.push(PersonTruth {
            id,
            name,
            pose,
            gesture,
            posture,
            clothes,
            then,
        });
        Ok(())
    }

    /// The person's id, and the name a guest gives.
    fn who(&mut self, need: &PersonNeed, i: usize) -> Result<(String, Option<String>), DataError> {
        let home = self.home;
        let taken = |out: &[PersonTruth], id: &str| out.iter().any(|p| p.id == id);
        if let Some(n) = &need.name {
            let known = home
                .people
                .iter()
                .find(|p| p.id == *n || p.names.iter().any(|m| m.eq_ignore_ascii_case(n)));
            return match known {
                Some(p) if taken(&self.out, &p.id) => Err(DataError::invalid(
                    NEEDS,
                    format!("people[{i}].name"),
                    format!("{} is needed twice", p.id),
                )),
                Some(p) => Ok((p.id.clone(), None)),
                None if home.guests => Ok((self.visitor(), Some(n.clone()))),
                None => Err(DataError::invalid(
                    NEEDS,
                    format!("people[{i}].name"),
                    format!("'{n}' is nobody of {}, which has no guests", home.name),
                )),
            };
        }
        if home.guests {
            let names: Vec<&str> = GUEST_NAMES
                .iter()
                .copied()
                .filter(|g| !self.names.iter().any(|n| n.eq_ignore_ascii_case(g)))
                .filter(|g| {
                    !home
                        .people
                        .iter()
                        .any(|p| p.names.iter().any(|m| m.eq_ignore_ascii_case(g)))
                })
                .collect();
            let name = if names.is_empty() {
                "Guest".to_string()
            } else {
                names[self.draw.below(names.len())].to_string()
            };
            return Ok((self.visitor(), Some(name)));
        }
        let free = home.people.iter().find(|p| {
            !taken(&self.out, &p.id)
                && !self.names.iter().any(|n| *n == p.id || p.names.contains(n))
        });
        free.map(|p| (p.id.clone(), None)).ok_or_else(|| {
            DataError::invalid(
                NEEDS,
                "people",
                format!(
                    "{} has no guests and too few people for the needs",
                    home.name
                ),
            )
        })
    }

    /// A guest's symbol not used in the arena: `visitor1`, ... (not `guest1`, the
    /// executive's own symbols for people it has not identified).
    fn visitor(&mut self) -> String {
        loop {
            self.visitors += 1;
            let id = format!("visitor{}", self.visitors);
            if !self.home.is_place(&id)
                && self.home.kind_of(&id).is_none()
                && self.home.category(&id).is_none()
            {
                return id;
            }
        }
    }

    fn gesture(&mut self, need: &PersonNeed, avoid: &[Look]) -> Option<String> {
        let asked = need.looks.iter().find_map(|l| match l {
            Look::Gesture(g) => Some(g.clone()),
            _ => None,
        });
        let avoided = |w: &str| avoid.contains(&Look::Gesture(look_term(w)));
        self.word(asked, GESTURES, avoided)
    }

    fn posture(&mut self, need: &PersonNeed, avoid: &[Look]) -> Option<String> {
        let asked = need.looks.iter().find_map(|l| match l {
            Look::Posture(p) => Some(p.clone()),
            _ => None,
        });
        let avoided = |w: &str| avoid.contains(&Look::Posture(look_term(w)));
        self.word(asked, POSTURES, avoided)
    }

    /// The asked word, as the world writes it ("raising the left arm" for
    /// `raisingleft`), or one drawn of those not avoided.
    fn word(
        &mut self,
        asked: Option<String>,
        words: &[&str],
        avoided: impl Fn(&str) -> bool,
    ) -> Option<String> {
        if let Some(t) = asked {
            let term = look_term(&t);
            let written = words.iter().find(|w| look_term(w) == term);
            return Some(written.map_or(t, |w| w.to_string()));
        }
        let free: Vec<&str> = words.iter().copied().filter(|w| !avoided(w)).collect();
        (!free.is_empty()).then(|| free[self.draw.below(free.len())].to_string())
    }

    fn clothes(&mut self, need: &PersonNeed, avoid: &[Look]) -> Vec<Clothing> {
        let asked: Vec<Clothing> = need
            .looks
            .iter()
            .filter_map(|l| match l {
                Look::Dress { colour, garment } => Some(Clothing {
                    colour: written(COLOURS, colour),
                    garment: written(GARMENTS, garment),
                }),
                _ => None,
            })
            .collect();
        if !asked.is_empty() {
            return asked;
        }
        let colour = self.draw.pick(COLOURS).to_string();
        let garments: Vec<&str> = GARMENTS
            .iter()
            .copied()
            .filter(|g| {
                !avoid.contains(&Look::Dress {
                    colour: look_term(&colour),
                    garment: look_term(g),
                })
            })
            .collect();
        if garments.is_empty() {
            return Vec::new();
        }
        let garment = garments[self.draw.below(garments.len())].to_string();
        vec![Clothing { colour, garment }]
    }

    /// A pose at a site: in front of a location (people side by side), or for a room at
    /// one of its locations (beacons first), kept inside the room.
    fn stand(&mut self, site: &str) -> Pose2 {
        let home = self.home;
        let (l, room) = match home.location(site) {
            Some(l) => (Some(l), home.room(&l.room)),
            None => {
                let here: Vec<&Location> =
                    home.locations.iter().filter(|l| l.room == site).collect();
                let beacons: Vec<&Location> = here.iter().copied().filter(|l| l.beacon).collect();
                let pool = if beacons.is_empty() { here } else { beacons };
                let l = (!pool.is_empty()).then(|| pool[self.draw.below(pool.len())]);
                (l, home.room(site))
            }
        };
        let Some(l) = l else {
            return room.map_or_else(
                || room_middle(home),
                |r| Pose2 {
                    x: (r.min.x + r.max.x) / 2.0,
                    y: (r.min.y + r.max.y) / 2.0,
                    theta: 0.0,
                },
            );
        };
        let slot = self.at.get(&l.id).copied().unwrap_or(0);
        let inside = |mut pose: Pose2| {
            if let Some(r) = room {
                pose.x = pose
                    .x
                    .clamp(r.min.x + 0.3, (r.max.x - 0.3).max(r.min.x + 0.3));
                pose.y = pose
                    .y
                    .clamp(r.min.y + 0.3, (r.max.y - 0.3).max(r.min.y + 0.3));
            }
            pose
        };
        // As a referee places them: before the location, and nearer it than any other,
        // so that whoever sees them there takes them to be at it (an exit beside a
        // shelf: half a metre before the exit is nearer the shelf's corner).
        let there = |pose: &Pose2| home.site_at(pose.x, pose.y, AT_MARGIN) == Some(l.id.as_str());
        let tries = [STANDOFF, 0.3, 0.15]
            .into_iter()
            .flat_map(|standoff| (slot..slot + 4).map(move |k| (standoff, k)));
        let (pose, used) = tries
            .map(|(standoff, k)| (inside(before_at(l, k, standoff, SPACING)), k))
            .find(|(pose, _)| there(pose))
            .unwrap_or_else(|| (inside(before_at(l, slot, STANDOFF, SPACING)), slot));
        self.at.insert(l.id.clone(), used + 1);
        pose
    }
}

/// A term's words as the world writes them ("t shirt" for `tshirt`), or the term.
fn written(words: &[&str], term: &str) -> String {
    let t = look_term(term);
    words
        .iter()
        .find(|w| look_term(w) == t)
        .map_or(t, |w| w.to_string())
}
