//! The world's tests: the file read and written, checked against its arena, and made
//! from a seed the same way every time.

use super::*;
use crate::home::tests::SMALL;
use std::path::Path;

fn small() -> Home {
    Home::parse(SMALL, "small.json").unwrap_or_else(|e| panic!("{e}"))
}

const WORLD: &str = r#"{
  "version": 1,
  "about": ["the plums on the top shelf, Ann at the door, a guest beside her"],
  "objects": [
    { "id": "plum_a", "kind": "plum", "on": "shelf1", "offset": { "x": 0.1, "y": 0 }, "plane": 1 }
  ],
  "people": [
    { "id": "ann", "pose": { "x": 3.5, "y": 2, "theta": -1.57 }, "gesture": "waving",
      "posture": "standing", "clothes": [ { "colour": "red", "garment": "coat" } ] },
    { "id": "guest1", "name": "Sam", "pose": { "x": 3, "y": 2, "theta": -1.57 } }
  ]
}"#;

fn err(text: &str) -> String {
    World::parse(text, "w.json", &small())
        .unwrap_err()
        .to_string()
}

#[test]
fn a_world_file_reads_and_writes_back_the_same() {
    let world = World::parse(WORLD, "w.json", &small()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(world.objects[0].plane, Some(1));
    assert_eq!(world.people[1].name.as_deref(), Some("Sam"));
    let back = World::parse(&world.to_json(), "again.json", &small()).unwrap();
    assert_eq!(back, world);
}

#[test]
fn a_world_names_what_its_arena_has() {
    let text = WORLD.replace("\"kind\": \"plum\"", "\"kind\": \"pear\"");
    assert_eq!(err(&text), "w.json: objects[0].kind: unknown kind 'pear'");
    let text = WORLD.replace("\"on\": \"shelf1\"", "\"on\": \"door1\"");
    assert_eq!(
        err(&text),
        "w.json: objects[0].on: unknown furniture 'door1'"
    );
    let text = WORLD.replace("\"plane\": 1", "\"plane\": 2");
    assert_eq!(
        err(&text),
        "w.json: objects[0].plane: shelf1 has 2 plane(s), counted from 0"
    );
    let text = WORLD.replace("\"name\": \"Sam\", ", "");
    assert_eq!(
        err(&text),
        "w.json: people[1]: a guest needs the name they give when asked"
    );
    let text = WORLD.replace("\"id\": \"guest1\"", "\"id\": \"door1\"");
    assert_eq!(
        err(&text),
        "w.json: people[1].id: 'door1' cannot be a guest's symbol"
    );
    let no_guests =
        Home::parse(&SMALL.replace("\"guests\": true", "\"guests\": false"), "s").unwrap();
    let e = World::parse(WORLD, "w.json", &no_guests)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "w.json: people[1].id: 'guest1' is not a person of the arena, which has no guests"
    );
}

#[test]
fn a_world_of_another_version_is_refused_as_such() {
    let text = WORLD.replacen("\"version\": 1", "\"version\": 3", 1);
    assert_eq!(
        err(&text),
        "w.json: world file version 3, but this steward reads version 1"
    );
    let e = World::parse("{\"version\": 1,\n \"objects\": [}", "w.json", &small()).unwrap_err();
    assert!(matches!(e, DataError::Syntax { line: 2, .. }), "{e}");
}

#[test]
fn a_world_from_a_seed_is_the_same_every_time_and_fits_its_arena() {
    let home = small();
    let world = World::generate(&home, 7);
    assert_eq!(world, World::generate(&home, 7));
    world
        .check(&home, "generated")
        .unwrap_or_else(|e| panic!("{e}"));
    // Every instance is a thing, on its category's usual placement.
    let ids: Vec<&str> = world.objects.iter().map(|o| o.id.as_str()).collect();
    assert_eq!(ids, ["plum_1", "plum_2", "loaf_1", "loaf_2"]);
    assert!(world.objects.iter().all(|o| o.on == "shelf1"));
    // Ann and two guests, at the only beacon, apart from each other.
    assert_eq!(world.people.len(), 3);
    assert_eq!(world.people[0].id, "ann");
    assert!(world.people[1..].iter().all(|p| p.name.is_some()));
    let (a, b) = (&world.people[0].pose, &world.people[1].pose);
    assert!((a.x - b.x).hypot(a.y - b.y) > 0.5, "{a} {b}");
    let seeds: Vec<World> = (0..8).map(|s| World::generate(&home, s)).collect();
    assert!(
        seeds.iter().any(|w| *w != world),
        "the seed changes the world"
    );
}

#[test]
fn the_papers_world_is_its_home_files_truth() {
    let world = World::paper();
    assert_eq!(world.objects.len(), 5);
    assert_eq!(world.objects[0].id, "pepsi_can");
    assert_eq!(world.people[0].id, "alice");
}

fn eindhoven() -> Home {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/arenas/eindhoven2024.json"
    );
    Home::load(Path::new(path)).unwrap_or_else(|e| panic!("{e}"))
}

/// A command's needs: two drinks on the dinner table, a fruit somewhere usual, Sophie
/// in the living room, two waving people and one in a blue t shirt at the couch.
fn needs() -> Needs {
    Needs {
        things: vec![
            ThingNeed::new("drink", Some("dinnertable1")).times(2),
            ThingNeed::new("fruit", None),
        ],
        people: vec![
            PersonNeed::named("sophie", "livingroom1"),
            PersonNeed::looking(Look::Gesture("waving".into()), "couch1").times(2),
            PersonNeed::looking(
                Look::Dress {
                    colour: "blue".into(),
                    garment: "tshirt".into(),
                },
                "couch1",
            ),
        ],
        start: Some("instructionpoint1".into()),
        ..Needs::default()
    }
}

#[test]
fn a_world_for_a_command_has_what_it_needs_where_the_needs_say() {
    let home = eindhoven();
    let world = World::generate_for(&home, 11, &needs()).unwrap_or_else(|e| panic!("{e}"));
    world.check(&home, "made").unwrap_or_else(|e| panic!("{e}"));
    let drinks = kinds_of(&home, "drink");
    let on_table = world
        .objects
        .iter()
        .filter(|o| o.on == "dinnertable1" && drinks.contains(&o.kind.as_str()))
        .count();
    assert!(on_table >= 2, "{on_table} drinks on the dinner table");
    let fruit = kinds_of(&home, "fruit");
    assert!(
        world
            .objects
            .iter()
            .any(|o| o.on == "coffeetable1" && fruit.contains(&o.kind.as_str()))
    );
    let sophie = world
        .people
        .iter()
        .find(|p| p.id == "sophie")
        .expect("Sophie is there");
    let room = home.room("livingroom1").unwrap();
    assert!((room.min.x..=room.max.x).contains(&sophie.pose.x));
    assert!((room.min.y..=room.max.y).contains(&sophie.pose.y));
    // Exactly two wave at the couch, one wears a blue t shirt, and the bystander there
    // matches neither; the operator waits ahead of the robot at the instruction point.
    let couch = home.location("couch1").unwrap();
    let at_couch: Vec<&PersonTruth> = world
        .people
        .iter()
        .filter(|p| (p.pose.x - couch.pose.x).abs() < 1.9 && (p.pose.y - couch.pose.y).abs() < 1.3)
        .collect();
    assert!(at_couch.len() >= 4, "{at_couch:?}");
    let waving = Look::Gesture("waving".into());
    let blue = Look::parse("dress(blue, tshirt)").unwrap();
    assert_eq!(at_couch.iter().filter(|p| waving.of(p)).count(), 2);
    assert_eq!(at_couch.iter().filter(|p| blue.of(p)).count(), 1);
    assert_eq!(
        world.robot.as_ref().map(|r| r.start.as_str()),
        Some("instructionpoint1")
    );
    let operator = world
        .people
        .iter()
        .find(|p| p.id == OPERATOR)
        .expect("the operator");
    let start = &world.robot.as_ref().unwrap().pose;
    assert!((operator.pose.x - start.x).hypot(operator.pose.y - start.y) < 1.5);
    // Nobody but the people asked for and the bystanders.
    assert_eq!(world.people.len(), 1 + 3 + 2 + 1);
}

#[test]
fn a_world_for_a_command_is_the_same_for_a_seed_and_another_for_another() {
    let home = eindhoven();
    let a = World::generate_for(&home, 3, &needs()).unwrap();
    assert_eq!(a, World::generate_for(&home, 3, &needs()).unwrap());
    let others: Vec<World> = (4..10)
        .map(|s| World::generate_for(&home, s, &needs()).unwrap())
        .collect();
    assert!(others.iter().any(|w| *w != a), "the seed changes the world");
    // Written and read back, a world made for a command is the same world (to the
    // precision JSON numbers are read back with).
    let back = World::parse(&a.to_json(), "made.json", &home).unwrap();
    let ids = |w: &World| -> Vec<(String, String)> {
        w.objects
            .iter()
            .map(|o| (o.id.clone(), o.on.clone()))
            .chain(
                w.people
                    .iter()
                    .map(|p| (p.id.clone(), format!("{:?} {:?}", p.gesture, p.clothes))),
            )
            .collect()
    };
    assert_eq!(ids(&back), ids(&a));
    assert_eq!(back.robot, a.robot);
}

#[test]
fn needs_the_arena_cannot_meet_are_refused_with_the_need_named() {
    let home = eindhoven();
    let bad = |needs: Needs| {
        World::generate_for(&home, 1, &needs)
            .unwrap_err()
            .to_string()
    };
    let thing = Needs {
        things: vec![ThingNeed::new("spaceship", None)],
        ..Needs::default()
    };
    assert_eq!(
        bad(thing),
        format!(
            "<needs>: things[0].class: 'spaceship' is no kind or category of {}",
            home.name
        )
    );
    let person = Needs {
        people: vec![PersonNeed::named("sophie", "garage1")],
        ..Needs::default()
    };
    assert!(bad(person).starts_with("<needs>: people[0].at: 'garage1' is no room or location"));
    let twice = Needs {
        people: vec![PersonNeed::named("sophie", "office1").times(2)],
        ..Needs::default()
    };
    assert_eq!(
        bad(twice),
        "<needs>: people[0].name: sophie is needed twice"
    );
}

#[test]
fn looks_are_the_laws_words_whatever_the_world_writes() {
    assert_eq!(look_term("raising the left arm"), "raisingleft");
    assert_eq!(look_term("pointing to the right"), "pointingright");
    assert_eq!(look_term("t shirt"), "tshirt");
    assert_eq!(
        Look::parse("sitting"),
        Some(Look::Posture("sitting".into()))
    );
    assert_eq!(
        Look::parse("raising their right arm"),
        Some(Look::Gesture("raisingright".into()))
    );
    assert_eq!(Look::parse("flying"), None);
}
