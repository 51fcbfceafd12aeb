//! Settings chosen by name (`--method ps`, `cone = "pyramidal"`): each enum derives its
//! names with `strum` (kebab-case: `CtrlRange` is `ctrl-range`), and reading one back is
//! here, so every unknown name is the same one clear error listing the names there are.

use strum::VariantArray;

use crate::error::{Error, Result};

/// The variant of `T` whose name is `s`; else `unknown WHAT `s` (expected a, b or c)`.
pub(crate) fn parse_named<T>(s: &str, what: &str) -> Result<T>
where
    T: VariantArray + Copy + Into<&'static str>,
{
    T::VARIANTS.iter().copied().find(|v| (*v).into() == s).ok_or_else(|| {
        let names: Vec<&str> = T::VARIANTS.iter().map(|v| (*v).into()).collect();
        let expected = match names.split_last() {
            Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
            _ => names.join(""),
        };
        Error::InvalidConfig(format!("unknown {what} `{s}` (expected {expected})"))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Cone, Method};

    #[test]
    fn a_name_reads_back_and_an_unknown_one_lists_them_all() {
        assert_eq!(parse_named::<Method>("mppi", "method").unwrap(), Method::Mppi);
        let err = parse_named::<Method>("ilqr", "method").unwrap_err().to_string();
        assert!(err.ends_with("unknown method `ilqr` (expected cem, mppi or ps)"), "{err}");
        let err = parse_named::<Cone>("round", "friction cone").unwrap_err().to_string();
        assert!(err.ends_with("unknown friction cone `round` (expected pyramidal or elliptic)"), "{err}");
    }
}
