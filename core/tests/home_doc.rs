//! The examples of `docs/home.md` are what they say: its arena reads, and its world
//! reads as a world of that arena.

use steward_core::{Home, World};
use steward_testkit::seeds;

/// The page's ```json blocks, in order.
fn examples() -> Vec<String> {
    let page = seeds::file("docs/home.md").text;
    let mut out = Vec::new();
    let mut block: Option<String> = None;
    for line in page.lines() {
        match (&mut block, line.trim_start()) {
            (None, "```json") => block = Some(String::new()),
            (Some(b), "```") => {
                out.push(std::mem::take(b));
                block = None;
            }
            (Some(b), _) => {
                b.push_str(line);
                b.push('\n');
            }
            (None, _) => {}
        }
    }
    out
}

#[test]
fn the_arena_and_the_world_of_the_page_read() {
    let examples = examples();
    assert_eq!(examples.len(), 2, "an arena and a world");
    let home = Home::parse(&examples[0], "docs/home.md").unwrap_or_else(|e| panic!("{e}"));
    assert!(home.waypoints().any(|w| w.beacon));
    assert!(home.kinds.iter().any(|k| k.instances.len() == 3));
    let world = World::parse(&examples[1], "docs/home.md", &home).unwrap_or_else(|e| panic!("{e}"));
    assert!(world.people.iter().any(|p| p.name.is_some()));
}
