//! The world's tests: the file read and written, checked against its arena, and made
//! from a seed the same way every time.

use super::*;
use crate::home::tests::SMALL;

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
