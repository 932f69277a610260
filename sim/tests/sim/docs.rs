//! The README and the user guide quote the examples that `cargo run --example` runs: the same
//! code, up to formatting (the examples are `rustfmt`ed, the quotes are kept narrow).

/// The first `rust` block after `heading` in `doc`.
fn block<'a>(doc: &'a str, heading: &str) -> &'a str {
    let at = doc.find(heading).expect("the heading");
    let start = doc[at..].find("```rust\n").expect("a rust block") + at + "```rust\n".len();
    let end = doc[start..].find("```").expect("its end") + start;
    &doc[start..end]
}

/// Everything but white space, and without trailing commas before a closing brace (rustfmt adds
/// them when it breaks a line).
fn squeeze(code: &str) -> String {
    let s: String = code.chars().filter(|c| !c.is_whitespace()).collect();
    s.replace(",}", "}")
        .replace(",)", ")")
        .replace(",{", "{")
        .replace(",]", "]")
}

fn quoted(doc: &str, heading: &str, example: &str, what: &str) {
    let example = squeeze(example);
    for line in block(doc, heading).lines() {
        let l = squeeze(line);
        let l = l.trim_end_matches(',');
        assert!(
            example.contains(l),
            "{what} quotes a line the example does not have: {line}"
        );
    }
    // and the example has nothing the quote lacks, but its `fn main` and final print
    let quote = squeeze(block(doc, heading));
    let body = example
        .split_once("fnmain(){")
        .map(|(uses, rest)| format!("{uses}{}", rest.trim_end_matches("println!(\"ok\");}")))
        .unwrap();
    let uses_and_body = body.replace("//!", "");
    assert!(
        uses_and_body.ends_with(&quote[quote.len().saturating_sub(80)..]),
        "{what}: the example goes on past the quote"
    );
}

#[test]
fn the_readme_quotes_the_quick_start_example() {
    quoted(
        include_str!("../../../README.md"),
        "## Quick start in Rust",
        include_str!("../../examples/quick_start.rs"),
        "README.md",
    );
}

#[test]
fn the_guide_quotes_the_heading_example() {
    quoted(
        include_str!("../../../docs/guide.md"),
        "## Writing your own controller",
        include_str!("../../../dynamics/examples/heading.rs"),
        "docs/guide.md",
    );
}

#[test]
fn the_group_guide_quotes_the_yaw_depth_example() {
    let doc = include_str!("../../../docs/adding-a-group.md");
    // the guide hides the group's own code behind `# ` (it is shown in step 1 and 2)
    let at = doc.find("## 3. Test it with the kit").unwrap();
    let unhidden: String = doc[at..]
        .lines()
        .map(|l| l.strip_prefix("# ").unwrap_or(l))
        .map(|l| format!("{l}\n"))
        .collect();
    let example = squeeze(include_str!("../../../lie/examples/yaw_depth.rs"));
    for line in block(&unhidden, "```rust")
        .lines()
        .filter(|l| !l.starts_with("//"))
    {
        let l = squeeze(line);
        let l = l.trim_end_matches(',');
        assert!(
            example.contains(l),
            "docs/adding-a-group.md quotes a line the example does not have: {line}"
        );
    }
}

/// The README's Slurm section is the job file itself, verbatim.
#[test]
fn the_readme_shows_the_slurm_job_file() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let job = std::fs::read_to_string(root.join("sim/scripts/sweep.sbatch")).unwrap();
    let section = &readme[readme.find("## Sweeps on a cluster").expect("the section")..];
    assert!(
        section.contains(&format!("```bash\n{job}```")),
        "the README's Slurm block is not sim/scripts/sweep.sbatch"
    );
}

/// Every relative link and image in the README and `docs/` names a file that exists, relative to
/// the file that links it (links to a heading, `#…`, and absolute addresses are not checked).
#[test]
fn every_relative_link_in_the_readme_and_docs_resolves() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = vec![root.join("README.md")];
    let mut docs: Vec<_> = std::fs::read_dir(root.join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.sort();
    files.extend(docs);
    let mut broken = Vec::new();
    let mut checked = 0;
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        let dir = file.parent().unwrap();
        for (at, _) in text.match_indices("](") {
            let rest = &text[at + 2..];
            let Some(end) = rest.find(')') else { continue };
            let target = &rest[..end];
            if target.contains(char::is_whitespace)
                || target.starts_with('#')
                || target.contains("://")
                || target.starts_with("mailto:")
            {
                continue;
            }
            let path = target.split('#').next().unwrap();
            checked += 1;
            if !dir.join(path).exists() {
                broken.push(format!("{}: {target}", file.display()));
            }
        }
    }
    assert!(checked > 20, "only {checked} links found");
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}
