//! The roles themselves: what an action does, what a fluent says and what an object is
//! for the executive, each with the word that names it by convention.

/// What an action does, for the executive: the robot's verbs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum ActionRole {
    /// HRI: asks a person (argument 2) where a thing (argument 1) is; the answer is
    /// facts of where it is believed to be.
    AskWhere,
    /// HRI: asks a person what it can do for them.
    AskOrder,
    /// Sensing: looks for a thing standing still; not seeing it is evidence.
    Look,
    /// Sensing and moving: moves closer to a thing, or round to its other side.
    ApproachNear,
    ApproachFar,
    /// Sensing: finds the planes of the furniture in front of the robot.
    FindPlanes,
    /// Moves the base to a place.
    MoveTo,
    /// Carries: grasps a thing.
    Grasp,
    /// Puts the lifter at a plane's height, lifts what the gripper holds, steps back.
    SetLifter,
    Lift,
    StepBack,
    /// Carries: puts the grasped thing into the basket.
    Stow,
    /// Puts a carried thing down where the robot stands.
    PutDown,
    /// Hands a carried thing (argument 1) over to a person (argument 2).
    HandOver,
    /// Sensing: at a site, looks at the people there (the GPSR laws).
    LookForPeople,
    /// Sensing: at a placement, looks at every thing on it.
    Survey,
    /// HRI: at a site, asks around for a person by name.
    Meet,
    /// HRI: asks the person in front their name.
    AskName,
    /// HRI, to the person in front: a greeting, a topic, an answer to their question,
    /// what the robot found out about someone, a count, the extreme thing.
    Greet,
    Say,
    AnswerQuestion,
    TellInfo,
    TellCount,
    TellPeopleCount,
    TellExtreme,
    /// With a person: follows them to a site (or until they stop), leads them to one.
    Follow,
    Guide,
    /// HRI: asks the person in front to free the robot's stuck arm.
    AskHelp,
}

impl ActionRole {
    pub const ALL: [ActionRole; 28] = [
        ActionRole::AskWhere,
        ActionRole::AskOrder,
        ActionRole::Look,
        ActionRole::ApproachNear,
        ActionRole::ApproachFar,
        ActionRole::FindPlanes,
        ActionRole::MoveTo,
        ActionRole::Grasp,
        ActionRole::SetLifter,
        ActionRole::Lift,
        ActionRole::StepBack,
        ActionRole::Stow,
        ActionRole::PutDown,
        ActionRole::HandOver,
        ActionRole::LookForPeople,
        ActionRole::Survey,
        ActionRole::Meet,
        ActionRole::AskName,
        ActionRole::Greet,
        ActionRole::Say,
        ActionRole::AnswerQuestion,
        ActionRole::TellInfo,
        ActionRole::TellCount,
        ActionRole::TellPeopleCount,
        ActionRole::TellExtreme,
        ActionRole::Follow,
        ActionRole::Guide,
        ActionRole::AskHelp,
    ];

    /// The robot's verb for it, which is also the role's name in a declaration and the
    /// name the convention looks for.
    pub fn verb(self) -> &'static str {
        match self {
            ActionRole::AskWhere => "askobjloc",
            ActionRole::AskOrder => "askorder",
            ActionRole::Look => "checkdistance",
            ActionRole::ApproachNear => "adjustpose",
            ActionRole::ApproachFar => "adjustgotopose",
            ActionRole::FindPlanes => "detplane",
            ActionRole::MoveTo => "moveto",
            ActionRole::Grasp => "fetch",
            ActionRole::SetLifter => "setlifterheight",
            ActionRole::Lift => "liftup",
            ActionRole::StepBack => "stepback",
            ActionRole::Stow => "putinbasket",
            ActionRole::PutDown => "putdown",
            ActionRole::HandOver => "handover",
            ActionRole::LookForPeople => "lookforpeople",
            ActionRole::Survey => "survey",
            ActionRole::Meet => "meet",
            ActionRole::AskName => "askname",
            ActionRole::Greet => "greet",
            ActionRole::Say => "say",
            ActionRole::AnswerQuestion => "answerquestion",
            ActionRole::TellInfo => "tellinfo",
            ActionRole::TellCount => "tellcount",
            ActionRole::TellPeopleCount => "tellpeoplecount",
            ActionRole::TellExtreme => "tellextreme",
            ActionRole::Follow => "follow",
            ActionRole::Guide => "guide",
            ActionRole::AskHelp => "askhelp",
        }
    }

    pub fn arity(self) -> usize {
        match self {
            ActionRole::AskWhere
            | ActionRole::HandOver
            | ActionRole::Say
            | ActionRole::Follow
            | ActionRole::Guide => 2,
            ActionRole::TellInfo | ActionRole::TellCount | ActionRole::TellPeopleCount => 3,
            ActionRole::TellExtreme => 4,
            ActionRole::Lift | ActionRole::StepBack => 0,
            _ => 1,
        }
    }

    /// Whether the action is one of the serve-drink domain's, which every robot of the
    /// protocol does; the others are the GPSR laws'.
    pub fn serve_drink(self) -> bool {
        ActionRole::ALL[..14].contains(&self)
    }

    /// Whether the action works the gripper or the basket: while it runs, what the hand
    /// and the basket report is its own doing, not news.
    pub fn uses_hands(self) -> bool {
        matches!(
            self,
            ActionRole::Grasp | ActionRole::Stow | ActionRole::HandOver | ActionRole::PutDown
        )
    }

    pub(super) fn from_verb(verb: &str) -> Option<ActionRole> {
        ActionRole::ALL.into_iter().find(|r| r.verb() == verb)
    }
}

/// What a fluent says, for the executive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FluentRole {
    /// Definite: where the robot is (`roboloc = P`).
    RobotAt,
    /// Definite: the gripper holds nothing.
    HandEmpty,
    /// Definite: a thing (argument 1) was handed to a person (argument 2).
    Obtained,
    /// Possible world: where a thing is (`objloc(O) = H`), open until observed.
    Located,
    /// Belief: a thing (1) is believed at a location (2).
    BelievedAt,
    /// Possible world: a plane is where the robot stands.
    PlaneThere,
    /// Belief: a plane is known there.
    PlaneBelieved,
    /// Possible world: how far a thing is from the gripper (`distance(O) = D`).
    Distance,
    /// Belief: a thing (1) is believed at a distance class (2).
    BelievedDistance,
    /// Belief: nobody knows where a thing is; it must be searched for.
    NeedsSearch,
    /// Belief: a thing (1) was looked for at furniture (2) and not found.
    Searched,
    /// What goals ask for: the robot holds a thing; it has found a thing (seen and
    /// measured it); it took a thing (1) from a place (2).
    Holding,
    Found,
    FetchedFrom,
    /// Definite: the robot asked a person (2) about a thing (1), in this order; a new
    /// order may ask again.
    Asked,
    /// Possible world: where a person is (`personat(P) = S`, a room or a spot).
    PersonAt,
    /// Belief: a person (1) is believed at a site (2).
    BelievedPersonAt,
    /// Possible world: a person (1) looks so (2); belief: they were seen to.
    Looks,
    /// Belief: a person (1) was seen to look so (2: a gesture, a posture, a garment).
    BelievedLooks,
    /// Belief: the robot knows who a person is (it asked); it saw how they look.
    Identified,
    Observed,
    /// Belief: the robot looked at the people of a site (1); at every thing on a
    /// placement (1).
    LookedAt,
    Surveyed,
    /// Definite: the plane the lifter is set to (`lifterheight = Pl`, or `none`); what
    /// the gripper holds is lifted; the robot stepped back from the furniture.
    LifterAt,
    Lifted,
    SteppedBack,
    /// Definite: the arm is stuck (the hand says so) until a person frees it.
    ArmStuck,
}

impl FluentRole {
    pub const ALL: [FluentRole; 27] = [
        FluentRole::RobotAt,
        FluentRole::HandEmpty,
        FluentRole::Obtained,
        FluentRole::Located,
        FluentRole::BelievedAt,
        FluentRole::PlaneThere,
        FluentRole::PlaneBelieved,
        FluentRole::Distance,
        FluentRole::BelievedDistance,
        FluentRole::NeedsSearch,
        FluentRole::Searched,
        FluentRole::Holding,
        FluentRole::Found,
        FluentRole::FetchedFrom,
        FluentRole::Asked,
        FluentRole::PersonAt,
        FluentRole::BelievedPersonAt,
        FluentRole::Looks,
        FluentRole::BelievedLooks,
        FluentRole::Identified,
        FluentRole::Observed,
        FluentRole::LookedAt,
        FluentRole::Surveyed,
        FluentRole::LifterAt,
        FluentRole::Lifted,
        FluentRole::SteppedBack,
        FluentRole::ArmStuck,
    ];

    /// The role's name in a declaration, and the name the convention looks for.
    pub fn word(self) -> &'static str {
        match self {
            FluentRole::RobotAt => "roboloc",
            FluentRole::HandEmpty => "gripperempty",
            FluentRole::Obtained => "obtained",
            FluentRole::Located => "objloc",
            FluentRole::BelievedAt => "believeobjloc",
            FluentRole::PlaneThere => "at",
            FluentRole::PlaneBelieved => "believeplat",
            FluentRole::Distance => "distance",
            FluentRole::BelievedDistance => "believedistance",
            FluentRole::NeedsSearch => "needsearch",
            FluentRole::Searched => "searched",
            FluentRole::Holding => "holding",
            FluentRole::Found => "found",
            FluentRole::FetchedFrom => "fetchedfrom",
            FluentRole::Asked => "asked",
            FluentRole::PersonAt => "personat",
            FluentRole::BelievedPersonAt => "believepersonat",
            FluentRole::Looks => "looks",
            FluentRole::BelievedLooks => "believelooks",
            FluentRole::Identified => "identified",
            FluentRole::Observed => "observed",
            FluentRole::LookedAt => "lookedat",
            FluentRole::Surveyed => "surveyed",
            FluentRole::LifterAt => "lifterheight",
            FluentRole::Lifted => "lifted",
            FluentRole::SteppedBack => "steppedback",
            FluentRole::ArmStuck => "armstuck",
        }
    }

    pub fn arity(self) -> usize {
        match self {
            FluentRole::RobotAt
            | FluentRole::HandEmpty
            | FluentRole::LifterAt
            | FluentRole::Lifted
            | FluentRole::SteppedBack
            | FluentRole::ArmStuck => 0,
            FluentRole::Obtained
            | FluentRole::BelievedAt
            | FluentRole::BelievedDistance
            | FluentRole::Searched
            | FluentRole::FetchedFrom
            | FluentRole::Asked
            | FluentRole::BelievedPersonAt
            | FluentRole::Looks
            | FluentRole::BelievedLooks => 2,
            _ => 1,
        }
    }

    /// Whether the fluent is Boolean; the others have a value (a place, a holder, a
    /// distance class).
    pub fn boolean(self) -> bool {
        !matches!(
            self,
            FluentRole::RobotAt
                | FluentRole::Located
                | FluentRole::Distance
                | FluentRole::PersonAt
                | FluentRole::LifterAt
        )
    }

    /// Whether the executive cannot work without it.
    pub fn required(self) -> bool {
        matches!(
            self,
            FluentRole::RobotAt | FluentRole::Located | FluentRole::BelievedAt
        )
    }
}

/// Objects the executive must recognise: where a carried thing is, and the classes of
/// distance that grounding sorts what it sees into.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum ObjectRole {
    /// The holder that is the robot's gripper, and the one that is its basket.
    Gripper,
    Basket,
    /// Where a thing that slipped out of the basket lies (the laws may have none).
    Floor,
    /// Within the arm's reach; near enough to move closer; farther.
    WithinReach,
    Near,
    Far,
}

impl ObjectRole {
    pub const ALL: [ObjectRole; 6] = [
        ObjectRole::Gripper,
        ObjectRole::Basket,
        ObjectRole::Floor,
        ObjectRole::WithinReach,
        ObjectRole::Near,
        ObjectRole::Far,
    ];

    pub fn word(self) -> &'static str {
        match self {
            ObjectRole::Gripper => "gripper",
            ObjectRole::Basket => "basket",
            ObjectRole::Floor => "floor",
            ObjectRole::WithinReach => "prefetch",
            ObjectRole::Near => "distadjust",
            ObjectRole::Far => "distgoto",
        }
    }
}
