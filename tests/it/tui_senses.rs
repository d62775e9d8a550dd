//! The senses panel shows only what the robot senses: its source may call
//! only the body's sensing methods (the ones a `Robot` offers an algorithm)
//! and may not name the world, a vertex, a port or the observer's map.

#[test]
fn the_senses_panel_reads_only_senses() {
    let src = std::fs::read_to_string("src/tui/widgets/senses.rs").unwrap();
    let code: String = src
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n");
    let allowed = [
        "degree",
        "segments",
        "string_doors",
        "tied_here",
        "free_end_here",
        "knots_here",
        "string_here",
        "holding",
        "marker_here",
        "carries_marker",
        "costs",
    ];
    let mut calls = 0;
    for (i, _) in code.match_indices("body.") {
        let name: String = code[i + 5..]
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        assert!(
            allowed.contains(&name.as_str()),
            "the senses panel reads body.{name}, which is not a sense"
        );
        calls += 1;
    }
    assert!(calls >= 6, "the panel reads the senses through `body.`");
    for word in [
        "world",
        "image",
        "map()",
        ".at()",
        "ref_port",
        "port_of",
        "activity",
        "body.string()",
    ] {
        assert!(!code.contains(word), "the senses panel names `{word}`");
    }
}
