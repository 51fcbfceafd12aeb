//! The commands `exercises/README.md` tells a learner to run, so that the tests of ex1
//! and ex2 run exactly those and the text cannot drift from what is checked.

/// `exercises/README.md`, as compiled in.
pub const README: &str = include_str!("../README.md");

/// How every command of an exercise starts in the README.
pub const COMMAND_PREFIX: &str = "cargo run --release -p mpc-cli --";

/// The `mpc` arguments of each `cargo run --release -p mpc-cli -- ARGS` line in the
/// README's section for `exercise` (from its `## {exercise}` heading to the next `## `),
/// in order.
pub fn commands(exercise: &str) -> Vec<Vec<String>> {
    commands_in(README, exercise)
}

/// [`commands`], in `readme`.
pub fn commands_in(readme: &str, exercise: &str) -> Vec<Vec<String>> {
    let heading = format!("## {exercise}");
    let section = readme
        .lines()
        .skip_while(|l| !l.starts_with(&heading))
        .enumerate()
        .take_while(|(i, l)| *i == 0 || !l.starts_with("## "))
        .map(|(_, l)| l);
    section
        .filter_map(|l| l.trim().strip_prefix(COMMAND_PREFIX))
        .map(|args| args.split_whitespace().map(str::to_string).collect())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_come_from_their_own_section_only() {
        let readme = "# X\n## ex1_a: one\n```sh\ncargo run --release -p mpc-cli -- --seed 0\n```\n\
                      cargo run --release -p mpc-cli -- --method mppi\n## ex2_b\n\
                      cargo run --release -p mpc-cli -- --break horizon\n";
        assert_eq!(commands_in(readme, "ex1_a"), vec![vec!["--seed", "0"], vec!["--method", "mppi"]]);
        assert_eq!(commands_in(readme, "ex2_b"), vec![vec!["--break", "horizon"]]);
        assert!(commands_in(readme, "ex3").is_empty());
    }
}
