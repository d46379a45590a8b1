//! What the command line reports when it cannot go on (exit status 2), and how the library's
//! typed errors are worded for it: an input value named by its flag, an output path by the flag
//! it came from, and the flag that avoids a clash.

use crate::error::InputError;
use crate::io::IoError;
use crate::plot::PlotError;
use crate::sweep::checkpoint::CheckpointError;
use crate::sweep::driver::SweepError;
use crate::sweep::shard::MergeError;
use crate::sweep::spec::SpecError;
use thiserror::Error;

/// Bad input or a failed write, as the command line reports it.
#[derive(Debug, Error)]
pub enum CliError {
    /// Bad input: exit status 2.
    #[error("{0}")]
    Input(String),
    /// Could not write an output: exit status 2 (nothing half-written is left).
    #[error("{0}")]
    Io(String),
}

/// "--flag-name" for a canonical field name.
pub fn flag(field: &str) -> String {
    format!("--{}", field.replace('_', "-"))
}

/// An input value named by its flag: `--alpha-deg = 45: must be in (0, 20]`.
pub fn flag_error(e: InputError) -> CliError {
    CliError::Input(format!("{} = {}: {}", flag(&e.field), e.value, e.allowed))
}

/// An output error of the file or directory given by `flag`: `--json out/r.json: ...`.
pub fn output_error(flag: &str, e: IoError) -> CliError {
    CliError::Io(format!("{flag} {e}"))
}

impl From<IoError> for CliError {
    fn from(e: IoError) -> Self {
        match e {
            IoError::OverwritesInput { .. } => {
                CliError::Input(format!("{e}; use another --out-dir or name"))
            }
            IoError::Read { .. } | IoError::NotRegular { .. } => CliError::Input(e.to_string()),
            e => CliError::Io(e.to_string()),
        }
    }
}

impl From<SpecError> for CliError {
    fn from(e: SpecError) -> Self {
        CliError::Input(e.to_string())
    }
}

impl From<PlotError> for CliError {
    fn from(e: PlotError) -> Self {
        CliError::Io(e.to_string())
    }
}

impl From<SweepError> for CliError {
    fn from(e: SweepError) -> Self {
        match e {
            SweepError::Io(e) => e.into(),
            SweepError::Checkpoint(e) => e.into(),
            SweepError::Busy { .. } => {
                CliError::Io(format!("{e}; wait for it or use another --out-dir"))
            }
            SweepError::Figures(e) => CliError::Io(e),
            SweepError::CheckpointExists { .. } => CliError::Input(format!(
                "{e}; rerun with --resume to continue it, or with --fresh to discard it and start over"
            )),
            SweepError::Interrupted { .. } | SweepError::Cancelled => CliError::Io(e.to_string()),
        }
    }
}

impl From<CheckpointError> for CliError {
    fn from(e: CheckpointError) -> Self {
        match e {
            CheckpointError::ForeignSpec { .. }
            | CheckpointError::OtherGenerator { .. }
            | CheckpointError::Header { .. } => CliError::Input(format!(
                "{e}; rerun with --fresh to discard it, or use another --out-dir"
            )),
            CheckpointError::Write { .. } | CheckpointError::WriterPanicked => {
                CliError::Io(e.to_string())
            }
            e => CliError::Input(e.to_string()),
        }
    }
}

impl From<MergeError> for CliError {
    fn from(e: MergeError) -> Self {
        match e {
            MergeError::RefineDiffers { name, first } => CliError::Input(format!(
                "{name}: its --refine setting differs from {first}'s"
            )),
            e => CliError::Input(e.to_string()),
        }
    }
}
