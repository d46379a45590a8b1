//! `run`'s outputs under the path policy of docs/files.md: `--json`, `--csv` and the figures of
//! `--plot` are compared by resolved identity (the same file spelt twice is refused before
//! solving), each checked writable before solving, `-` is standard output for `--json` and
//! `--csv`, a stream that exists (`/dev/null`, a FIFO with a reader) is written straight, and
//! the `--plot` directory is created only when the figures are written (a failed run leaves no
//! empty directory).

use super::error::{output_error, CliError};
use super::run::Solved;
use crate::io::{self, OutputKey};
use crate::plot::{self, RunPanel, FIGURE_FILES};
use std::path::{Path, PathBuf};

use super::args::RunArgs;

/// Whether `path` is `-`, standard output.
fn is_stdout(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// Whether `--json` or `--csv` writes to standard output.
pub(super) fn to_stdout(args: &RunArgs) -> bool {
    [&args.json, &args.csv]
        .iter()
        .any(|p| p.as_deref().is_some_and(is_stdout))
}

/// An existing character device or FIFO: written straight, so two outputs may name it.
fn is_stream(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| {
        use std::os::unix::fs::FileTypeExt;
        m.file_type().is_char_device() || m.file_type().is_fifo()
    })
}

/// Every output file of `run` with the flag it came from (`-` left out).
fn outputs(args: &RunArgs) -> Vec<(PathBuf, &'static str)> {
    let mut out = Vec::new();
    for (p, flag) in [(&args.json, "--json"), (&args.csv, "--csv")] {
        if let Some(p) = p.as_ref().filter(|p| !is_stdout(p)) {
            out.push((p.clone(), flag));
        }
    }
    if let Some(dir) = &args.plot {
        let svgs: Vec<PathBuf> = FIGURE_FILES.iter().map(|f| dir.join(f)).collect();
        let pngs = args.figures.png_paths(&svgs);
        out.extend(svgs.into_iter().chain(pngs).map(|p| (p, "--plot")));
    }
    out
}

/// Checks every output of `run` before solving: no file named twice (by resolved identity),
/// directories that exist (or, inside the `--plot` directory, will be created) and can be
/// written, nothing in the way that is not a regular file or a stream. Creates nothing.
pub(super) fn check_run_outputs(args: &RunArgs) -> Result<(), CliError> {
    if [&args.json, &args.csv]
        .iter()
        .all(|p| p.as_deref().is_some_and(is_stdout))
    {
        return Err(CliError::Input(
            "--json - and --csv -: both would go to standard output; write one of them to a file"
                .into(),
        ));
    }
    let plot_key = args.plot.as_deref().and_then(OutputKey::of);
    let plot_new = args.plot.as_deref().is_some_and(|d| !d.exists());
    if let Some(dir) = &args.plot {
        check_plot_dir(dir)?;
    }
    let mut seen: Vec<(OutputKey, String)> = Vec::new();
    for (path, flag) in outputs(args) {
        if is_stream(&path) {
            continue;
        }
        let named = format!("{flag} {}", path.display());
        let key = OutputKey::of(&path)
            .ok_or_else(|| CliError::Input(format!("{named}: not a file path")))?;
        if let Some((_, first)) = seen.iter().find(|(k, _)| *k == key) {
            return Err(CliError::Input(format!(
                "{first} and {named} are the same file"
            )));
        }
        seen.push((key.clone(), named));
        if plot_new && key.parent() == plot_key {
            continue; // its directory is the one --plot creates
        }
        io::ensure_writable_file(&path).map_err(|e| output_error(flag, e))?;
    }
    Ok(())
}

/// The `--plot` directory: an existing one must be a writable directory; a new one must have
/// an existing, writable ancestor to be created in (it is created only when writing).
fn check_plot_dir(dir: &Path) -> Result<(), CliError> {
    let wrap = |e| CliError::Io(format!("--plot: {e}"));
    if dir.exists() {
        return io::ensure_writable_dir(dir).map_err(wrap);
    }
    let base = dir
        .ancestors()
        .skip(1)
        .map(|a| match a.as_os_str().is_empty() {
            true => Path::new("."),
            false => a,
        })
        .find(|a| a.exists())
        .unwrap_or(Path::new("."));
    if !base.is_dir() {
        return Err(CliError::Io(format!(
            "--plot {}: cannot create: {} is not a directory",
            dir.display(),
            base.display()
        )));
    }
    io::ensure_writable_dir(base).map_err(wrap)
}

/// Writes `--json`, `--csv` and the figures of `--plot` all together or none of them, then
/// the data asked on standard output (`-`). The `--plot` directory is created here, and
/// removed again if it was created and the write failed.
pub(super) fn write_outputs(
    args: &RunArgs,
    main: &Solved,
    rigid: Option<&Solved>,
    other: Option<&Solved>,
) -> Result<(), CliError> {
    let json = || serde_json::to_string_pretty(&main.report).expect("report serialises");
    let mut files: Vec<(PathBuf, Vec<u8>, &str)> = Vec::new();
    let mut stdout = None;
    for (p, flag) in [(&args.json, "--json"), (&args.csv, "--csv")] {
        let Some(p) = p else { continue };
        let bytes = match flag {
            "--json" => json().into_bytes(),
            _ => main.report.csv().into_bytes(),
        };
        match is_stdout(p) {
            true if flag == "--json" => stdout = Some([bytes, b"\n".to_vec()].concat()),
            true => stdout = Some(bytes),
            false => files.push((p.clone(), bytes, flag)),
        }
    }
    let mut created = None;
    if let (Some(dir), Some(panel)) = (&args.plot, main.panel()) {
        let letters = args.panel_letters;
        let panel = RunPanel { letters, ..panel };
        let rigid_panel = rigid
            .and_then(|r| r.panel())
            .map(|p| RunPanel { letters, ..p });
        let other_panel = other
            .and_then(|r| r.panel())
            .map(|p| RunPanel { letters, ..p });
        let mut figures: Vec<(PathBuf, Vec<u8>)> =
            plot::render(&panel, rigid_panel.as_ref(), other_panel.as_ref())?
                .into_iter()
                .map(|(name, svg)| (dir.join(name), svg.into_bytes()))
                .collect();
        args.figures.add_pngs(&mut figures)?;
        if !dir.exists() {
            std::fs::create_dir_all(dir).map_err(|source| {
                output_error(
                    "--plot",
                    io::IoError::CreateDir {
                        dir: dir.clone(),
                        source,
                    },
                )
            })?;
            created = Some(dir);
        }
        files.extend(figures.into_iter().map(|(p, b)| (p, b, "--plot")));
    }
    let refs: Vec<(&Path, &[u8])> = files
        .iter()
        .map(|(p, b, _)| (p.as_path(), b.as_slice()))
        .collect();
    if let Err(e) = io::write_all_atomic(&refs) {
        if let Some(dir) = created {
            let _ = std::fs::remove_dir(dir); // only if empty
        }
        let flag = files
            .iter()
            .find(|(p, _, _)| p == e.path())
            .map_or("run", |(_, _, f)| *f);
        return Err(output_error(flag, e));
    }
    for (p, _, _) in &files {
        say!("wrote {}", p.display());
    }
    if let Some(bytes) = stdout {
        super::output::data(&bytes);
    }
    Ok(())
}
