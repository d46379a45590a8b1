//! `--shard`: `K/N`, or K and N from the environment of a batch system, so that a job array
//! needs no shell arithmetic: `auto` reads Slurm's SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT
//! and SLURM_ARRAY_TASK_MIN, which Slurm sets in every array task (an array 1-N, or 0-(N-1), or
//! any evenly stepped range: K counts from SLURM_ARRAY_TASK_MIN in steps of
//! SLURM_ARRAY_TASK_STEP, at least 1); `auto:ID/COUNT` reads the two named
//! variables with K from 1; `auto0:ID/COUNT` with K from 0 (HTCondor's `$(Process)`).

use super::error::{flag_error, CliError};
use crate::sweep::shard::Shard;

/// `--shard`, resolved against the process environment.
pub fn parse_shard(text: Option<&str>) -> Result<Option<Shard>, CliError> {
    text.map(|t| resolve(t, &|v| std::env::var(v).ok()))
        .transpose()
}

/// `--shard text` with environment variables looked up by `env`.
pub fn resolve(text: &str, env: &dyn Fn(&str) -> Option<String>) -> Result<Shard, CliError> {
    let t = text.trim();
    if t == "auto" {
        return slurm(env);
    }
    for (prefix, base) in [("auto0:", 0), ("auto:", 1)] {
        if let Some(pair) = t.strip_prefix(prefix) {
            let bad = || {
                CliError::Input(format!(
                    "--shard {text}: must be {prefix}ID_VAR/COUNT_VAR, two environment variable names"
                ))
            };
            let (id, count) = pair.split_once('/').ok_or_else(bad)?;
            if id.is_empty() || count.is_empty() {
                return Err(bad());
            }
            let k = number(text, id, env)?;
            let n = number(text, count, env)?;
            let raw = k;
            let k = k.saturating_add(1) - base;
            return shard(text, k, n).map_err(|_| out_of_range(text, id, raw, n));
        }
    }
    t.parse::<Shard>().map_err(flag_error)
}

/// Slurm's job array: the task's place in an evenly stepped range of task ids.
fn slurm(env: &dyn Fn(&str) -> Option<String>) -> Result<Shard, CliError> {
    const ID: &str = "SLURM_ARRAY_TASK_ID";
    let id = number("auto", ID, env)?;
    let n = number("auto", "SLURM_ARRAY_TASK_COUNT", env)?;
    // Without the array's first id, task 0 of a 0-based array and task 1 of a 1-based one
    // look alike (both once became shard 1, and shard N was never computed): required.
    let Some(min) = optional("SLURM_ARRAY_TASK_MIN", env)? else {
        return Err(CliError::Input(format!(
            "--shard auto: SLURM_ARRAY_TASK_MIN is not set, so {ID} = {id} could be of an array from 0 or from 1; \
             use --shard auto:{ID}/SLURM_ARRAY_TASK_COUNT (ids from 1) or auto0:{ID}/SLURM_ARRAY_TASK_COUNT (from 0)"
        )));
    };
    let step = optional("SLURM_ARRAY_TASK_STEP", env)?.unwrap_or(1);
    if step == 0 {
        return Err(CliError::Input(
            "--shard auto: SLURM_ARRAY_TASK_STEP = 0: must be an integer >= 1".into(),
        ));
    }
    let offset = id.checked_sub(min).filter(|d| d % step == 0);
    let k = offset.map(|d| d / step + 1);
    match k.map(|k| shard("auto", k, n)) {
        Some(Ok(s)) => Ok(s),
        _ => Err(CliError::Input(format!(
            "--shard auto: {ID} = {id} is not one of {n} tasks from SLURM_ARRAY_TASK_MIN = {min} \
             in steps of {step}; submit the array as --array=1-{n} (or 0-{}), or give --shard K/N",
            n.saturating_sub(1)
        ))),
    }
}

fn shard(text: &str, k: u64, n: u64) -> Result<Shard, CliError> {
    format!("{k}/{n}")
        .parse::<Shard>()
        .map_err(|e| CliError::Input(format!("--shard {text}: gives {k}/{n}: {}", e.allowed)))
}

fn out_of_range(text: &str, var: &str, value: u64, n: u64) -> CliError {
    CliError::Input(format!(
        "--shard {text}: {var} = {value} is outside the {n} shards (1-based with auto:, 0-based with auto0:)"
    ))
}

/// The integer in environment variable `var`; absent or not a number is an error naming it.
fn number(text: &str, var: &str, env: &dyn Fn(&str) -> Option<String>) -> Result<u64, CliError> {
    let Some(v) = env(var) else {
        let hint = match text {
            "auto" => " (not inside a Slurm job array? use --shard K/N, or auto:ID_VAR/COUNT_VAR)",
            _ => "",
        };
        return Err(CliError::Input(format!(
            "--shard {text}: environment variable {var} is not set{hint}"
        )));
    };
    v.trim().parse().map_err(|_| {
        CliError::Input(format!(
            "--shard {text}: environment variable {var} = {v:?}: must be a non-negative integer"
        ))
    })
}

fn optional(var: &str, env: &dyn Fn(&str) -> Option<String>) -> Result<Option<u64>, CliError> {
    match env(var) {
        Some(_) => number("auto", var, env).map(Some),
        None => Ok(None),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with(vars: &[(&str, &str)], text: &str) -> Result<Shard, String> {
        let vars: Vec<(String, String)> = vars
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect();
        let env = move |v: &str| vars.iter().find(|(k, _)| k == v).map(|(_, x)| x.clone());
        resolve(text, &env).map_err(|e| e.to_string())
    }

    #[test]
    fn slurm_arrays_from_1_from_0_and_stepped() {
        let s = |id: &str, min: Option<&str>, step: Option<&str>| {
            let mut v = vec![("SLURM_ARRAY_TASK_ID", id), ("SLURM_ARRAY_TASK_COUNT", "4")];
            v.extend(min.map(|m| ("SLURM_ARRAY_TASK_MIN", m)));
            v.extend(step.map(|m| ("SLURM_ARRAY_TASK_STEP", m)));
            with(&v, "auto")
        };
        assert_eq!(s("3", Some("1"), None), Ok(Shard { k: 3, n: 4 }));
        // Issue 25: without the array's first id, 0 and 1 both became shard 1.
        for id in ["0", "1", "3"] {
            let e = s(id, None, None).unwrap_err();
            assert!(e.contains("SLURM_ARRAY_TASK_MIN is not set"), "{e}");
        }
        let e = s("3", Some("1"), Some("0")).unwrap_err();
        assert!(e.contains("SLURM_ARRAY_TASK_STEP = 0: must be"), "{e}");
        assert_eq!(s("3", Some("0"), Some("1")), Ok(Shard { k: 4, n: 4 }));
        assert_eq!(s("0", Some("0"), None), Ok(Shard { k: 1, n: 4 }));
        assert_eq!(s("3", Some("0"), None), Ok(Shard { k: 4, n: 4 }));
        assert_eq!(s("15", Some("10"), Some("5")), Ok(Shard { k: 2, n: 4 }));
        for (id, min, step) in [
            ("4", Some("0"), None),
            ("5", Some("1"), None),
            ("12", Some("10"), Some("5")),
        ] {
            let e = s(id, min, step).unwrap_err();
            assert!(e.contains("--shard auto: SLURM_ARRAY_TASK_ID"), "{e}");
        }
    }

    #[test]
    fn absent_or_bad_variables_are_named() {
        let e = with(&[], "auto").unwrap_err();
        assert!(
            e.contains("SLURM_ARRAY_TASK_ID is not set (not inside a Slurm job array?"),
            "{e}"
        );
        let e = with(&[("SLURM_ARRAY_TASK_ID", "x")], "auto").unwrap_err();
        assert!(
            e.contains("SLURM_ARRAY_TASK_ID = \"x\": must be a non-negative integer"),
            "{e}"
        );
        let e = with(&[("P", "1")], "auto0:P/N").unwrap_err();
        assert!(
            e.contains("--shard auto0:P/N: environment variable N is not set"),
            "{e}"
        );
        assert!(with(&[], "auto:P")
            .unwrap_err()
            .contains("ID_VAR/COUNT_VAR"));
    }

    #[test]
    fn named_pairs_from_1_and_from_0() {
        let vars = [("P", "0"), ("N", "3"), ("K", "3")];
        assert_eq!(with(&vars, "auto0:P/N"), Ok(Shard { k: 1, n: 3 }));
        assert_eq!(with(&vars, "auto:K/N"), Ok(Shard { k: 3, n: 3 }));
        let e = with(&vars, "auto:P/N").unwrap_err();
        assert!(e.contains("P = 0 is outside the 3 shards"), "{e}");
        let e = with(&vars, "auto0:K/N").unwrap_err();
        assert!(e.contains("K = 3 is outside the 3 shards"), "{e}");
        assert_eq!(with(&[], "2/5"), Ok(Shard { k: 2, n: 5 }));
    }
}
