//! The reasoner's names, in one place: the predicates of
//! `reasoner/domains/serve_drink.bc` that the parser's goals and answers use, each with
//! its parameters and whether it is Boolean. A test reads the domain file and checks
//! every name, arity and value type here against its `:- constants` section.

/// A fluent of the serve-drink domain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fluent {
    pub name: &'static str,
    /// How many parameters it has in the domain (`obtained(thing, person)`: 2).
    pub params: usize,
    /// Boolean fluents take no value argument in a goal; the others take one.
    pub boolean: bool,
}

/// The person received the thing from the robot.
pub const OBTAINED: Fluent = Fluent {
    name: "obtained",
    params: 2,
    boolean: true,
};
/// The robot carries the thing (in its gripper or basket).
pub const HOLDING: Fluent = Fluent {
    name: "holding",
    params: 1,
    boolean: true,
};
/// The robot saw the thing and measured how far it is.
pub const FOUND: Fluent = Fluent {
    name: "found",
    params: 1,
    boolean: true,
};
/// Where the robot is: a room, a piece of furniture or a person.
pub const ROBOLOC: Fluent = Fluent {
    name: "roboloc",
    params: 0,
    boolean: false,
};
/// Where a thing is.
pub const OBJLOC: Fluent = Fluent {
    name: "objloc",
    params: 1,
    boolean: false,
};
/// The robot believes the thing is at the location.
pub const BELIEVEOBJLOC: Fluent = Fluent {
    name: "believeobjloc",
    params: 2,
    boolean: true,
};
/// The thing was fetched from that furniture or room.
pub const FETCHEDFROM: Fluent = Fluent {
    name: "fetchedfrom",
    params: 2,
    boolean: true,
};
/// Nobody could say where the thing is: the robot must search.
pub const NEEDSEARCH: Fluent = Fluent {
    name: "needsearch",
    params: 1,
    boolean: true,
};

/// Every fluent the parser emits.
pub const FLUENTS: [Fluent; 8] = [
    OBTAINED,
    HOLDING,
    FOUND,
    ROBOLOC,
    OBJLOC,
    BELIEVEOBJLOC,
    FETCHEDFROM,
    NEEDSEARCH,
];

/// The head of a goal rule: `goal(1) :- ...`.
pub const GOAL: &str = "goal";
/// The last step of a plan, where a goal's final part holds.
pub const MAXSTEP: &str = "maxstep";

/// The domain's sorts of place, used as sort atoms of variables (`room(R)`).
pub const SORT_ROOM: &str = "room";
pub const SORT_FURNITURE: &str = "furniture";
pub const SORT_PERSON: &str = "person";
/// The sort every kind and category is a subsort of.
pub const SORT_THING: &str = "thing";
