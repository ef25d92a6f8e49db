//! The reasoner's names, in one place: the predicates of
//! `reasoner/domains/serve_drink.bc` that the parser's goals and answers use, each with
//! its parameters and whether it is Boolean, and, apart from them, those of the GPSR
//! laws (people, talk, counting), which are agreed with the laws' author in
//! `docs/parser.md`. A test reads the serve-drink domain file and checks every name,
//! arity and value type of [`FLUENTS`] against its `:- constants` section.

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

/// A Boolean fluent of the GPSR laws.
const fn gpsr(name: &'static str, params: usize) -> Fluent {
    Fluent {
        name,
        params,
        boolean: true,
    }
}

/// The GPSR laws' names: the robot believes the person is at a room or location.
pub const BELIEVEPERSONAT: Fluent = gpsr("believepersonat", 2);
/// The robot believes the person looks so: a gesture, a posture or `dress(Colour,Garment)`.
pub const BELIEVELOOKS: Fluent = gpsr("believelooks", 2);
/// The robot knows who the person is: it asked the name.
pub const IDENTIFIED: Fluent = gpsr("identified", 1);
pub const GREETED: Fluent = gpsr("greeted", 1);
/// The person was told a talk topic (`time`, `teamname`, ...).
pub const TOLD: Fluent = gpsr("told", 2);
/// `toldinfo(P,W,Q)`: P was told the name, pose or gesture (W) of the person Q.
pub const TOLDINFO: Fluent = gpsr("toldinfo", 3);
/// The person asked a question or a quiz and got an answer.
pub const ANSWERED: Fluent = gpsr("answered", 1);
/// `followed(P,L)`: the robot followed P to L, or until told to stop (`none`).
pub const FOLLOWED: Fluent = gpsr("followed", 2);
/// `guided(P,L)`: the robot led P to L.
pub const GUIDED: Fluent = gpsr("guided", 2);
/// `toldcount(P,C,L)`: P was told how many things of the kind or category C are at L.
pub const TOLDCOUNT: Fluent = gpsr("toldcount", 3);
/// `toldpeoplecount(P,D,R)`: P was told how many people who look so are in R.
pub const TOLDPEOPLECOUNT: Fluent = gpsr("toldpeoplecount", 3);
/// `toldextreme(P,S,C,L)`: P was told which thing of C at L is the S-est.
pub const TOLDEXTREME: Fluent = gpsr("toldextreme", 4);

/// Every fluent of the GPSR laws the parser emits: not in `serve_drink.bc`, whose
/// goals never use them.
pub const GPSR_FLUENTS: [Fluent; 12] = [
    BELIEVEPERSONAT,
    BELIEVELOOKS,
    IDENTIFIED,
    GREETED,
    TOLD,
    TOLDINFO,
    ANSWERED,
    FOLLOWED,
    GUIDED,
    TOLDCOUNT,
    TOLDPEOPLECOUNT,
    TOLDEXTREME,
];

/// The GPSR laws' word for "no place": `followed(P,none)` is following with no end
/// point given.
pub const NONE: &str = "none";
/// The function term of clothes, `dress(red,tshirt)`.
pub const DRESS: &str = "dress";
/// The class of `toldcount` and `toldextreme` for any thing: "the biggest object".
pub const OBJECT: &str = "object";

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
