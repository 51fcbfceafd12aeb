//! The budget's layout of a results table: one row per line of `mpc budget --json` (a
//! method and preset at the smallest N that held every seed), as docs/fewer-rollouts.md
//! reads it. A block `<!-- results budget: FILE -->` is rendered so. The lines' wall
//! times are left out: one run's clock is not a speed figure (benchmarks time episodes).

/// The header of a budget table, and its rule.
const HEADER: &str = "| method | preset | iters | N | model mj_steps | share of default | mean cost | first upright |\n|---|---|---|---|---|---|---|---|\n";

/// The table of the lines in `files` (each a name and its text), in their order.
pub fn budget_table(files: &[(&str, String)]) -> Result<String, String> {
    let mut out = String::from(HEADER);
    for (name, text) in files {
        for (at, row) in crate::results::json_lines(name, text)? {
            let text = |key: &str| row[key].as_str().ok_or_else(|| format!("{at}: no `{key}`"));
            let whole = |key: &str| row[key].as_u64().ok_or_else(|| format!("{at}: no whole `{key}`"));
            let number = |key: &str| row[key].as_f64().ok_or_else(|| format!("{at}: no `{key}`"));
            let (method, preset) = (text("method")?.to_uppercase(), text("preset")?);
            let (iters, samples, steps) = (whole("iters")?, whole("samples")?, whole("model_mj_steps")?);
            let (share, cost, first) =
                (number("share_of_default")?, number("mean_cost")?, number("first_upright_mean")?);
            let steps = crate::results::thousands(steps);
            out += &format!(
                "| {method} | {preset} | {iters} | {samples} | {steps} | {:.1}% | {cost:.3} | {first:.1} |\n",
                100.0 * share
            );
        }
    }
    Ok(out)
}
