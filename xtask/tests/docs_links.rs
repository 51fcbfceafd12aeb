//! The relative links of the README and the book (`docs/*.md`): every one names a file
//! that exists, and every `#anchor` into a markdown file names one of its headings.

use xtask::{check_links, read_docs, workspace_root, Doc};

#[test]
fn every_relative_link_of_the_docs_resolves() {
    let docs = read_docs(workspace_root()).unwrap_or_else(|e| panic!("the docs: {e}"));
    let problems = check_links(workspace_root(), &docs);
    assert!(problems.is_empty(), "broken links in the docs:\n{}", problems.join("\n"));
}

#[test]
fn a_broken_link_is_reported_with_its_file_and_line() {
    let text = "# Here\n\n\
        [fine](../exercises/README.md) [fine](../README.md#test) ![fine](poster.svg) [fine](#here) [web](https://example.com/x.md)\n\
        [gone](missing.md)\n\
        `[in code](missing.md)`\n\
        [no heading](../README.md#no-such-heading) [no heading](#nowhere)\n\
        ![gone](../docs/missing.png) [out](../../outside.md)\n";
    let docs = vec![Doc::new("docs/broken.md", text)];
    let problems = check_links(workspace_root(), &docs);
    assert_eq!(problems.len(), 5, "{problems:#?}");
    assert!(problems[0].starts_with("docs/broken.md:4: the link `missing.md` names no file"), "{}", problems[0]);
    assert!(problems[1]
        .starts_with("docs/broken.md:6: the link `../README.md#no-such-heading` names no heading of README.md"));
    assert!(problems[2].starts_with("docs/broken.md:6: the link `#nowhere` names no heading of docs/broken.md"));
    assert!(
        problems[3].contains(":7: the link `../docs/missing.png` names no file: docs/missing.png"),
        "{}",
        problems[3]
    );
    assert!(problems[4].contains(":7: the link `../../outside.md` climbs out"), "{}", problems[4]);
}
