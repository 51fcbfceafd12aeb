//! Which slice of the grid one process plays (`--shard I/N`, or `--shard slurm` from a
//! Slurm job array's environment), and the split itself: a pure function of the cells'
//! expected work, every cell in exactly one slice.

/// What `--shard` names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShardArg {
    /// The `index`-th (from 0) of `count` slices.
    Fixed { index: usize, count: usize },
    /// `SLURM_ARRAY_TASK_ID` of `SLURM_ARRAY_TASK_COUNT` slices.
    Slurm,
}

/// `--shard I/N` (0 <= I < N) or `--shard slurm`.
pub fn parse_shard(s: &str) -> anyhow::Result<ShardArg> {
    if s == "slurm" {
        return Ok(ShardArg::Slurm);
    }
    let (i, n) = s.split_once('/').ok_or_else(|| anyhow::anyhow!("`{s}` is not I/N (e.g. 0/4) or `slurm`"))?;
    let num = |t: &str| t.trim().parse::<usize>().map_err(|e| anyhow::anyhow!("`{t}` in `{s}` is not a count: {e}"));
    let (index, count) = (num(i)?, num(n)?);
    if index >= count {
        return Err(anyhow::anyhow!("shard {index} of {count}: I counts from 0 and must be below N"));
    }
    Ok(ShardArg::Fixed { index, count })
}

impl ShardArg {
    /// `(I, N)`, reading Slurm's variables through `env` for `slurm`. A job array that does
    /// not number its tasks 0, 1, ..., N-1 (`--array=0-K`) is refused: its IDs would not
    /// name the slices.
    pub fn resolve(self, env: impl Fn(&str) -> Option<String>) -> anyhow::Result<(usize, usize)> {
        let (index, count) = match self {
            ShardArg::Fixed { index, count } => return Ok((index, count)),
            ShardArg::Slurm => ("SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT"),
        };
        let var = |name: &str| -> anyhow::Result<usize> {
            let value = env(name).ok_or_else(|| {
                anyhow::anyhow!("--shard slurm needs {name}, which Slurm sets in a job array's tasks (sbatch --array=0-K); it is not set")
            })?;
            value.trim().parse().map_err(|e| anyhow::anyhow!("{name}=`{value}` is not a count: {e}"))
        };
        let (i, n) = (var(index)?, var(count)?);
        let step_ok = env("SLURM_ARRAY_TASK_STEP").is_none_or(|s| s.trim() == "1");
        let min_ok = env("SLURM_ARRAY_TASK_MIN").is_none_or(|s| s.trim() == "0");
        if i >= n || !step_ok || !min_ok {
            return Err(anyhow::anyhow!(
                "--shard slurm: task {i} of an array of {n} tasks; number the array 0, 1, ..., N-1 (sbatch --array=0-{})",
                n.max(1) - 1
            ));
        }
        Ok((i, n))
    }
}

/// The slice each cell falls in, for cells of expected work `costs` split `count` ways:
/// the costliest first (ties in the grid's order), each to the slice with the least work
/// so far (ties to the lowest slice). A pure function of the costs: every node computes
/// the same split.
pub fn partition(costs: &[u128], count: usize) -> Vec<usize> {
    let mut order: Vec<usize> = (0..costs.len()).collect();
    order.sort_by(|&a, &b| costs[b].cmp(&costs[a]).then(a.cmp(&b)));
    let mut load = vec![0u128; count.max(1)];
    let mut slice = vec![0; costs.len()];
    for i in order {
        let lightest = (0..load.len()).min_by_key(|&s| (load[s], s)).expect("at least one slice");
        load[lightest] = load[lightest].saturating_add(costs[i]);
        slice[i] = lightest;
    }
    slice
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_cell_falls_in_exactly_one_slice_and_the_work_is_balanced() {
        let costs: Vec<u128> = (0..37).map(|i| 1000 + (i * 7919 % 13) as u128 * 500).collect();
        for count in 1..=12 {
            let slice = partition(&costs, count);
            assert_eq!(slice.len(), costs.len());
            assert!(slice.iter().all(|&s| s < count));
            let mut load = vec![0u128; count];
            slice.iter().zip(&costs).for_each(|(&s, &c)| load[s] += c);
            let (max, min) = (load.iter().max().unwrap(), load.iter().min().unwrap());
            assert!(max - min <= *costs.iter().max().unwrap(), "{count}: {load:?}");
            assert_eq!(partition(&costs, count), slice, "a pure function");
        }
    }

    #[test]
    fn the_flag_and_slurms_variables() {
        assert_eq!(parse_shard("2/4").unwrap(), ShardArg::Fixed { index: 2, count: 4 });
        assert!(parse_shard("4/4").unwrap_err().to_string().contains("below N"));
        assert!(parse_shard("x").is_err());
        let env = |vars: &'static [(&'static str, &'static str)]| {
            move |k: &str| vars.iter().find(|(n, _)| *n == k).map(|(_, v)| v.to_string())
        };
        let ok = env(&[("SLURM_ARRAY_TASK_ID", "3"), ("SLURM_ARRAY_TASK_COUNT", "4"), ("SLURM_ARRAY_TASK_MIN", "0")]);
        assert_eq!(ShardArg::Slurm.resolve(ok).unwrap(), (3, 4));
        let unset = ShardArg::Slurm.resolve(env(&[])).unwrap_err().to_string();
        assert!(unset.contains("SLURM_ARRAY_TASK_ID") && unset.contains("not set"), "{unset}");
        let from_one = env(&[("SLURM_ARRAY_TASK_ID", "4"), ("SLURM_ARRAY_TASK_COUNT", "4")]);
        assert!(ShardArg::Slurm.resolve(from_one).unwrap_err().to_string().contains("--array=0-3"));
    }
}
