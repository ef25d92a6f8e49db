//! The constants of the logical form: every name the lexicon's meanings use and the
//! interpreter reads, in one list, so that a lexicon entry with a misspelt constant
//! fails a test instead of failing to mean anything.
//!
//! A logical form is a beta-normal [`Term`](steward_grammar::Term) built from these
//! constants and the home's symbols (`pepsi`, `kitchen1`, `alice`). The forms are
//! documented with examples in `docs/parser.md`.

/// Noun phrases: descriptions and pronouns.
pub const A: &str = "a";
pub const THE: &str = "the";
pub const ALL: &str = "all";
pub const ME: &str = "me";
pub const I: &str = "i";
pub const YOU: &str = "you";
pub const IT: &str = "it";
pub const THEM: &str = "them";
pub const HIM: &str = "him";
pub const HER: &str = "her";
pub const LOC: &str = "loc";
pub const EXCEPT: &str = "except";
/// A number of things, `number(two, n)`: as many distinct things of the noun.
pub const NUMBER: &str = "number";
/// The number words `number` takes, and their values.
pub const NUMBERS: &[(&str, usize)] = &[("two", 2), ("three", 3), ("four", 4), ("five", 5)];

/// Nouns of the domain's sorts ("a person", "a room", "a piece of furniture"), and
/// any thing at all ("the biggest object").
pub const PERSON: &str = "person";
pub const ROOM: &str = "room";
pub const FURNITURE: &str = "furniture";
pub const OBJECT: &str = "object";

/// People described: `desc(person, gesture(waving))`, `desc(person, posture(sitting))`,
/// `desc(person, dress(red, garment(tshirt)))`; what can be told of one, `info(name, NP)`; the
/// question one asks, `questionof(NP)`.
pub const DESC: &str = "desc";
pub const GESTURE: &str = "gesture";
pub const POSTURE: &str = "posture";
pub const DRESS: &str = "dress";
pub const GARMENT: &str = "garment";
pub const INFO: &str = "info";
pub const QUESTIONOF: &str = "questionof";

/// Talk and comparison: `topic(time)`, `most(heaviest, drink)`, "what is NP":
/// `which(NP)`.
pub const TOPIC: &str = "topic";
pub const MOST: &str = "most";
pub const WHICH: &str = "which";

/// The particle of "pick it up".
pub const UP: &str = "up";

/// Prepositions of place, wrapping a noun phrase: `on(the(diningtable1))`.
pub const ON: &str = "on";
pub const IN: &str = "in";
pub const AT: &str = "at";
pub const FROM: &str = "from";
pub const WITH: &str = "with";
/// Negation of a place: `not(on(the(cabinet1)))`.
pub const NOT: &str = "not";

/// Conjunctions: `and` and `then` both order the parts of a command.
pub const AND: &str = "and";
pub const THEN: &str = "then";

/// Commands the reasoner can act on.
pub const BRING: &str = "bring";
pub const TAKE: &str = "take";
pub const FIND: &str = "find";
pub const GO: &str = "go";
pub const PUT: &str = "put";
/// Commands it cannot act on yet.
pub const FOLLOW: &str = "follow";
pub const GUIDE: &str = "guide";
pub const MEET: &str = "meet";
pub const GREET: &str = "greet";
pub const INTRODUCE: &str = "introduce";
pub const COUNT: &str = "count";
pub const TELL: &str = "tell";
/// Telling with no one named: to the person the command is about, else the speaker.
pub const SAY: &str = "say";
pub const ANSWER: &str = "answer";
/// A thing to do that the robot cannot do: `cannot(open, x)`, its verb as data.
pub const CANNOT: &str = "cannot";

/// A filler of speech ("uh", "please"), dropped before parsing.
pub const FILLER: &str = "filler";

/// A command said as someone: `as(alice, bring(a(coke), me))`, "I am Alice, bring me a
/// coke".
pub const AS: &str = "as";

/// Statements.
pub const IS: &str = "is";
pub const BE: &str = "be";
pub const HAS: &str = "has";
pub const DONTKNOW: &str = "dontknow";

/// Interjections.
pub const YES: &str = "yes";
pub const NO: &str = "no";
pub const HELLO: &str = "hello";
pub const THANKS: &str = "thanks";
pub const BYE: &str = "bye";
/// "stop", "never mind", "cancel the order": stop what the robot does for the speaker.
pub const STOP: &str = "stop";

/// Questions to the robot.
pub const WHEREIS: &str = "whereis";
pub const DOING: &str = "doing";
pub const KNOWLEDGE: &str = "knowledge";
pub const ABILITIES: &str = "abilities";
pub const IDENTITY: &str = "identity";
pub const HAVE: &str = "have";
pub const SEEN: &str = "seen";
pub const ISAT: &str = "isat";
pub const HOWMANY: &str = "howmany";

/// Things to talk about that are no topic of the laws' (`topic(...)`): a question to
/// answer, and what the robot cannot tell yet ("a joke", "your name").
pub const TOPICS: &[&str] = &["question", "joke", "weather", "yourname", "news"];

/// Every constant above.
pub const CONSTANTS: &[&str] = &[
    A, THE, ALL, ME, I, YOU, IT, THEM, HIM, HER, LOC, EXCEPT, PERSON, ROOM, FURNITURE, ON, IN, AT,
    FROM, WITH, NOT, AND, THEN, BRING, TAKE, FIND, GO, PUT, FOLLOW, GUIDE, MEET, GREET, INTRODUCE,
    COUNT, TELL, SAY, ANSWER, IS, BE, HAS, DONTKNOW, YES, NO, HELLO, THANKS, BYE, STOP, WHEREIS,
    DOING, KNOWLEDGE, ABILITIES, IDENTITY, HAVE, SEEN, ISAT, HOWMANY, UP, AS, OBJECT, DESC,
    GESTURE, POSTURE, DRESS, GARMENT, INFO, QUESTIONOF, TOPIC, MOST, WHICH, FILLER, CANNOT, NUMBER,
];

/// The arguments of a constant that are data, not constants of the logical form: the
/// lexicon spells the laws' symbols there (`gesture(waving)`, `dress(red, garment(tshirt))`,
/// `topic(time)`, `info(name, x)`, `most(heaviest, n)`), and the interpreter takes them
/// as they are. Their positions, counted from 0.
pub fn data_args(head: &str) -> &'static [usize] {
    match head {
        GESTURE | POSTURE | TOPIC | GARMENT | INFO | MOST | DRESS | CANNOT | NUMBER => &[0],
        _ => &[],
    }
}

/// Whether `name` is a constant of the logical form.
pub fn is_constant(name: &str) -> bool {
    CONSTANTS.contains(&name) || TOPICS.contains(&name)
}

/// Names a home may not use as symbols: they would read as a pronoun or a sort noun
/// where the home's symbol stands in a logical form.
pub fn is_reserved(symbol: &str) -> bool {
    [
        A, THE, ALL, ME, I, YOU, IT, THEM, HIM, HER, PERSON, ROOM, FURNITURE, OBJECT,
    ]
    .contains(&symbol)
        || TOPICS.contains(&symbol)
}
