//! `cargo run -p xtask -- regions | render | check`: the source regions the README
//! shows, their fingerprints, and the README's code panels.

use std::fs;
use std::process::ExitCode;

use xtask::{check_readme, find_regions, render_readme, workspace_root, README};

const USAGE: &str = "usage: cargo run -p xtask -- <command>

commands:
  regions   print each marked region: NAME SHA256 FILE:FIRST-LAST
  render    rewrite the README's code panels from the source, in place
  check     exit 1, naming the region, when a README panel differs from its region";

fn run(command: &str) -> Result<ExitCode, String> {
    let root = workspace_root();
    let regions = find_regions(root)?;
    let readme_path = root.join(README);
    let read_readme = || fs::read_to_string(&readme_path).map_err(|e| format!("{}: {e}", readme_path.display()));
    match command {
        "regions" => {
            let width = regions.iter().map(|r| r.name.len()).max().unwrap_or(0);
            for r in &regions {
                println!("{:width$}  {}  {}:{}-{}", r.name, r.sha256(), r.file, r.first_line, r.last_line);
            }
            Ok(ExitCode::SUCCESS)
        }
        "render" => {
            let readme = read_readme()?;
            let rendered = render_readme(&readme, &regions)?;
            if rendered != readme {
                fs::write(&readme_path, &rendered).map_err(|e| format!("{}: {e}", readme_path.display()))?;
                println!("{README}: panels re-rendered");
            } else {
                println!("{README}: panels already match the source");
            }
            // a region with no panel yet is reported, not silently left out
            let problems = check_readme(&rendered, &regions);
            problems.iter().for_each(|p| eprintln!("error: {p}"));
            Ok(if problems.is_empty() { ExitCode::SUCCESS } else { ExitCode::FAILURE })
        }
        "check" => {
            let problems = check_readme(&read_readme()?, &regions);
            problems.iter().for_each(|p| eprintln!("error: {p}"));
            if problems.is_empty() {
                println!("{README}: {} panels match their regions", regions.len());
            }
            Ok(if problems.is_empty() { ExitCode::SUCCESS } else { ExitCode::FAILURE })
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
