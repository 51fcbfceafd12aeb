//! `cargo run -p xtask -- regions | render | check | links`: the source regions the docs
//! show, their fingerprints, the code panels of `README.md` and `docs/*.md`, and the
//! docs' relative links.

use std::fs;
use std::process::ExitCode;

use xtask::{
    check_docs, check_links, check_results, find_regions, read_docs, render_docs, render_results, workspace_root,
};

const USAGE: &str = "usage: cargo run -p xtask -- <command>

commands:
  regions   print each marked region: NAME SHA256 FILE:FIRST-LAST
  render    rewrite the code panels of README.md and docs/*.md from the source, and their
            results tables from docs/results/, in place
  check     exit 1, naming file, line and region, when a panel differs from its region,
            a region has no panel or two, a results table differs from its files, or a
            relative link of the docs does not resolve
  links     exit 1, naming file and line, when a relative link of the docs does not resolve";

fn report(problems: &[String]) -> ExitCode {
    problems.iter().for_each(|p| eprintln!("error: {p}"));
    if problems.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

fn run(command: &str) -> Result<ExitCode, String> {
    let root = workspace_root();
    let regions = find_regions(root)?;
    match command {
        "regions" => {
            let width = regions.iter().map(|r| r.name.len()).max().unwrap_or(0);
            for r in &regions {
                println!("{:width$}  {}  {}:{}-{}", r.name, r.sha256(), r.file, r.first_line, r.last_line);
            }
            Ok(ExitCode::SUCCESS)
        }
        "render" => {
            let docs = read_docs(root)?;
            let rendered = render_docs(&docs, &regions)?;
            let rendered = rendered.iter().map(|doc| render_results(root, doc)).collect::<Result<Vec<_>, _>>()?;
            for (doc, new) in docs.iter().zip(&rendered) {
                if new.text != doc.text {
                    let path = root.join(&new.path);
                    fs::write(&path, &new.text).map_err(|e| format!("{}: {e}", path.display()))?;
                    println!("{}: panels and results tables re-rendered", new.path);
                }
            }
            if rendered == docs {
                println!("{} files: panels already match the source", docs.len());
            }
            // a region with no panel yet is reported, not silently left out
            Ok(report(&check_docs(&rendered, &regions)))
        }
        "check" => {
            let docs = read_docs(root)?;
            let mut problems = check_docs(&docs, &regions);
            problems.extend(check_results(root, &docs));
            problems.extend(check_links(root, &docs));
            if problems.is_empty() {
                println!(
                    "{} panels match their regions, every results table its files, and every relative link of {} files resolves",
                    regions.len(),
                    docs.len()
                );
            }
            Ok(report(&problems))
        }
        "links" => {
            let docs = read_docs(root)?;
            let problems = check_links(root, &docs);
            if problems.is_empty() {
                println!("every relative link of {} files resolves", docs.len());
            }
            Ok(report(&problems))
        }
        _ => {
            eprintln!("{USAGE}");
            Ok(ExitCode::from(2))
        }
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [command] = args.as_slice() else {
        eprintln!("{USAGE}");
        return ExitCode::from(2);
    };
    run(command).unwrap_or_else(|e| {
        eprintln!("error: {e}");
        ExitCode::FAILURE
    })
}
