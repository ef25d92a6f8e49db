//! The contract between the executive and its laws: the few names the executive must
//! know, by the role each plays, checked once against the description when the
//! executive is made. The executive never spells a name of the serve-drink domain; it
//! asks its `Roles` for the constant that plays a role ("the action that looks for a
//! thing", "the fluent of where a thing is").
//!
//! A description gives each role a name by declaring it (`:- roles goto :: moveto.`,
//! see `docs/bc.md`), or by the convention that a constant with the role's own name and
//! shape plays it. An action's role is also the verb the robot knows it by
//! (`docs/protocol.md`): a domain's `goto(P)` reaches the robot as `moveto`.

mod kinds;
pub use kinds::{ActionRole, FluentRole, ObjectRole};

use std::collections::BTreeMap;
use std::fmt;
use steward_reasoner::asp::Term;
use steward_reasoner::bc::model::RoleDecl;
use steward_reasoner::bc::{ConstKind, Description};

/// Why a description does not fit the executive.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum RoleError {
    #[error("{at}: there is no role '{role}'; the roles are: {known}")]
    UnknownRole {
        at: String,
        role: String,
        known: String,
    },
    #[error("{at}: {name} cannot play the role {role}: {why}")]
    Misfit {
        at: String,
        name: String,
        role: String,
        why: String,
    },
    #[error(
        "the laws have no {what} (the role {role}): declare the constant that plays it with ':- roles NAME :: {role}.'"
    )]
    Missing { role: String, what: String },
}

/// The names of the laws the executive uses, by role.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Roles {
    actions: BTreeMap<ActionRole, String>,
    by_action: BTreeMap<String, ActionRole>,
    fluents: BTreeMap<FluentRole, String>,
    objects: BTreeMap<ObjectRole, String>,
    by_object: BTreeMap<String, ObjectRole>,
}

impl Roles {
    /// The roles of a description: those it declares, and by convention those whose own
    /// name it uses, each checked for its shape; a required role it lacks is an error
    /// that names it.
    pub fn of(d: &Description) -> Result<Roles, RoleError> {
        let mut r = Roles::default();
        for decl in &d.roles {
            r.declare(d, decl)?;
        }
        for role in ActionRole::ALL {
            if !r.actions.contains_key(&role) && fits_action(d, role.verb(), role).is_ok() {
                r.add_action(role, role.verb());
            }
        }
        for role in FluentRole::ALL {
            if !r.fluents.contains_key(&role) && fits_fluent(d, role.word(), role).is_ok() {
                r.fluents.insert(role, role.word().to_string());
            }
        }
        for role in ObjectRole::ALL {
            if !r.objects.contains_key(&role) && has_object(d, role.word()) {
                r.add_object(role, role.word());
            }
        }
        for role in FluentRole::ALL.into_iter().filter(|f| f.required()) {
            if !r.fluents.contains_key(&role) {
                return Err(RoleError::Missing {
                    role: role.word().into(),
                    what: describe_fluent(role).into(),
                });
            }
        }
        if !r.actions.contains_key(&ActionRole::MoveTo) {
            return Err(RoleError::Missing {
                role: ActionRole::MoveTo.verb().into(),
                what: "action that moves the robot to a place".into(),
            });
        }
        Ok(r)
    }

    fn declare(&mut self, d: &Description, decl: &RoleDecl) -> Result<(), RoleError> {
        let at = d.sources.locate(decl.span).to_string();
        let misfit = |why: String| RoleError::Misfit {
            at: at.clone(),
            name: decl.name.clone(),
            role: decl.role.clone(),
            why,
        };
        if let Some(role) = ActionRole::from_verb(&decl.role) {
            fits_action(d, &decl.name, role).map_err(misfit)?;
            self.add_action(role, &decl.name);
        } else if let Some(role) = FluentRole::ALL.into_iter().find(|f| f.word() == decl.role) {
            fits_fluent(d, &decl.name, role).map_err(misfit)?;
            self.fluents.insert(role, decl.name.clone());
        } else if let Some(role) = ObjectRole::ALL.into_iter().find(|o| o.word() == decl.role) {
            if !has_object(d, &decl.name) {
                return Err(misfit("the laws declare no such object".into()));
            }
            self.add_object(role, &decl.name);
        } else {
            let known: Vec<&str> = ActionRole::ALL
                .iter()
                .map(|r| r.verb())
                .chain(FluentRole::ALL.iter().map(|r| r.word()))
                .chain(ObjectRole::ALL.iter().map(|r| r.word()))
                .collect();
            return Err(RoleError::UnknownRole {
                at,
                role: decl.role.clone(),
                known: known.join(", "),
            });
        }
        Ok(())
    }

    fn add_action(&mut self, role: ActionRole, name: &str) {
        self.actions.insert(role, name.to_string());
        self.by_action.insert(name.to_string(), role);
    }

    fn add_object(&mut self, role: ObjectRole, name: &str) {
        self.objects.insert(role, name.to_string());
        self.by_object.insert(name.to_string(), role);
    }

    /// The domain's action that plays a role, if it has one.
    pub fn action(&self, role: ActionRole) -> Option<&str> {
        self.actions.get(&role).map(String::as_str)
    }

    /// The role of a domain action (by its name), if it plays one.
    pub fn role_of(&self, action: &str) -> Option<ActionRole> {
        self.by_action.get(action).copied()
    }

    /// Whether the domain action named `action` plays `role`.
    pub fn is(&self, action: &str, role: ActionRole) -> bool {
        self.role_of(action) == Some(role)
    }

    /// The robot's verb for a domain action: its role's, or its own name for an action
    /// that plays none.
    pub fn verb<'a>(&self, action: &'a str) -> &'a str {
        match self.role_of(action) {
            Some(role) => role.verb(),
            None => action,
        }
    }

    /// The domain's fluent that plays a role, if it has one (the required ones it
    /// always has).
    pub fn fluent(&self, role: FluentRole) -> Option<&str> {
        self.fluents.get(&role).map(String::as_str)
    }

    /// The ground fluent of a role with these arguments; `None` when the domain has no
    /// fluent of that role.
    pub fn term(&self, role: FluentRole, args: &[&str]) -> Option<Term> {
        let name = self.fluent(role)?;
        Some(Term::app(
            name.to_string(),
            args.iter().map(|a| Term::sym(*a)).collect(),
        ))
    }

    /// The robot's place fluent (`roboloc`): a required role.
    pub fn robot_at(&self) -> Term {
        Term::sym(self.fluent(FluentRole::RobotAt).unwrap_or_default())
    }

    /// Whether a ground fluent plays a role: its name is the role's.
    pub fn plays(&self, fluent: &Term, role: FluentRole) -> bool {
        self.fluent(role)
            .is_some_and(|n| fluent.name() == Some(n) && fluent.args().len() == role.arity())
    }

    /// The description's name for a name written in the roles' own words (as the parser
    /// writes goals and answers): `roboloc` is the butler's `whereami`. `None` for a
    /// name that is no role's, or that the description uses itself.
    pub fn rename(&self, name: &str) -> Option<String> {
        if let Some(role) = ActionRole::from_verb(name) {
            return self.action(role).filter(|n| *n != name).map(str::to_string);
        }
        let role = FluentRole::ALL.into_iter().find(|r| r.word() == name)?;
        self.fluent(role).filter(|n| *n != name).map(str::to_string)
    }

    /// The domain's object that plays a role, if it has one.
    pub fn object(&self, role: ObjectRole) -> Option<&str> {
        self.objects.get(&role).map(String::as_str)
    }

    /// The role of an object, if it plays one.
    pub fn object_role(&self, object: &str) -> Option<ObjectRole> {
        self.by_object.get(object).copied()
    }

    /// Whether an object is one of the robot's own holders (gripper, basket).
    pub fn is_carrier(&self, object: &str) -> bool {
        matches!(
            self.object_role(object),
            Some(ObjectRole::Gripper | ObjectRole::Basket)
        )
    }
}

impl fmt::Display for Roles {
    /// One line a role: `moveto: goto`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (r, n) in &self.actions {
            writeln!(f, "{}: {n}", r.verb())?;
        }
        for (r, n) in &self.fluents {
            writeln!(f, "{}: {n}", r.word())?;
        }
        for (r, n) in &self.objects {
            writeln!(f, "{}: {n}", r.word())?;
        }
        Ok(())
    }
}

fn describe_fluent(role: FluentRole) -> &'static str {
    match role {
        FluentRole::RobotAt => "fluent of where the robot is",
        FluentRole::Located => "fluent of where a thing is",
        FluentRole::BelievedAt => "fluent of where a thing is believed to be",
        _ => "fluent",
    }
}

/// The laws' constant `name` of `arity` arguments; else why not (another arity, or no
/// such `what` at all).
fn constant_for<'d>(
    d: &'d Description,
    name: &str,
    arity: usize,
    what: &str,
) -> Result<&'d steward_reasoner::bc::Constant, String> {
    d.constant(name, arity)
        .ok_or_else(|| match d.constants.iter().find(|c| c.name == name) {
            Some(c) => format!("it takes {} arguments, and the role {arity}", c.args.len()),
            None => format!("the laws declare no such {what}"),
        })
}

fn fits_action(d: &Description, name: &str, role: ActionRole) -> Result<(), String> {
    let c = constant_for(d, name, role.arity(), "action")?;
    if c.kind != ConstKind::Action {
        return Err(format!("it is a {}, not an action", c.kind.word()));
    }
    Ok(())
}

fn fits_fluent(d: &Description, name: &str, role: FluentRole) -> Result<(), String> {
    let c = constant_for(d, name, role.arity(), "fluent")?;
    if !c.kind.is_fluent() {
        return Err(format!("it is a {}, not a fluent", c.kind.word()));
    }
    if c.is_boolean(d) != role.boolean() {
        let want = if role.boolean() {
            "Boolean"
        } else {
            "one with values"
        };
        return Err(format!("the role wants a fluent that is {want}"));
    }
    Ok(())
}

fn has_object(d: &Description, name: &str) -> bool {
    let t = Term::sym(name);
    d.sorts.iter().any(|s| s.objects.contains(&t))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn laws(text: &str) -> Description {
        steward_reasoner::bc::parse_str(text, "laws.bc").unwrap_or_else(|e| panic!("{e}"))
    }

    const SMALL: &str = ":- sorts place; thing.
        :- objects hall, kitchen :: place; cup :: thing.
        :- constants
          here :: inertialFluent(place);
          spot(thing) :: inertialFluent(place);
          think(thing, place) :: inertialFluent;
          walk(place) :: action.
        :- variables P :: place.
        walk(P) causes here = P.
        ";

    #[test]
    fn declared_names_play_their_roles() {
        let d = laws(&format!(
            "{SMALL}:- roles walk :: moveto; here :: roboloc; spot :: objloc; think :: believeobjloc."
        ));
        let r = Roles::of(&d).unwrap();
        assert_eq!(r.action(ActionRole::MoveTo), Some("walk"));
        assert_eq!(r.verb("walk"), "moveto");
        assert_eq!(r.robot_at(), Term::sym("here"));
        assert_eq!(r.rename("believeobjloc").as_deref(), Some("think"));
        assert_eq!(r.action(ActionRole::Grasp), None);
    }

    #[test]
    fn a_missing_role_is_named_with_how_to_declare_it() {
        let d = laws(&format!(
            "{SMALL}:- roles walk :: moveto; spot :: objloc; think :: believeobjloc."
        ));
        let e = Roles::of(&d).unwrap_err();
        assert_eq!(
            e.to_string(),
            "the laws have no fluent of where the robot is (the role roboloc): declare the constant that plays it with ':- roles NAME :: roboloc.'"
        );
    }

    #[test]
    fn a_declaration_that_does_not_fit_says_where_and_why() {
        let d = laws(&format!("{SMALL}:- roles here :: moveto; walk :: roboloc."));
        let e = Roles::of(&d).unwrap_err().to_string();
        assert!(
            e.starts_with("laws.bc:10:18: here cannot play the role moveto:"),
            "{e}"
        );
        let d = laws(&format!("{SMALL}:- roles walk :: drive."));
        let e = Roles::of(&d).unwrap_err().to_string();
        assert!(
            e.starts_with("laws.bc:10:18: there is no role 'drive'; the roles are: askobjloc,"),
            "{e}"
        );
    }
}
