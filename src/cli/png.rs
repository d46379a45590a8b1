//! `--format png` and `--png-width`: a PNG written beside each SVG, rasterised from the same
//! drawing (`plot::png`), for slides and papers.

use super::error::CliError;
use clap::{Args, ValueEnum};
use std::path::{Path, PathBuf};

/// The figures' format: SVG alone, or a PNG beside each SVG too.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, ValueEnum)]
pub enum Format {
    #[default]
    Svg,
    Png,
}

/// The figure-format flags shared by `run --plot`, `sweep`, `plot` and `compare`.
#[derive(Debug, Clone, Default, Args)]
pub struct FigureArgs {
    /// `png`: write a PNG beside each SVG too (the same drawing, rasterised; the SVG is kept,
    /// it carries the hover text).
    #[arg(long, value_enum, default_value = "svg")]
    pub format: Format,
    /// Width of each PNG in pixels, 200 to 8000 (default: twice the SVG's width).
    #[arg(long, value_name = "PX")]
    pub png_width: Option<u32>,
}

impl FigureArgs {
    /// Checks `--png-width` (its range; only with `--format png`).
    pub fn check(&self) -> Result<(), CliError> {
        match (self.png_width, self.format) {
            (Some(w), _) if !(200..=8000).contains(&w) => Err(CliError::Input(format!(
                "--png-width = {w}: must be in [200, 8000] pixels"
            ))),
            (Some(_), Format::Svg) => Err(CliError::Input(
                "--png-width: applies to --format png only".into(),
            )),
            _ => Ok(()),
        }
    }

    /// The PNG paths of these SVG paths (none with `--format svg`).
    pub fn png_paths(&self, svgs: &[PathBuf]) -> Vec<PathBuf> {
        match self.format {
            Format::Svg => Vec::new(),
            Format::Png => svgs.iter().map(|p| p.with_extension("png")).collect(),
        }
    }

    /// The PNGs of the SVG files among `files` (path, bytes), appended after them.
    pub fn add_pngs(&self, files: &mut Vec<(PathBuf, Vec<u8>)>) -> Result<(), CliError> {
        if self.format == Format::Svg {
            return Ok(());
        }
        let mut pngs = Vec::new();
        for (path, bytes) in files.iter() {
            if path.extension().is_some_and(|e| e == "svg") {
                let svg = std::str::from_utf8(bytes).map_err(|e| CliError::Io(e.to_string()))?;
                let png = crate::plot::png::svg_to_png(svg, self.png_width)
                    .map_err(|e| CliError::Io(format!("{}: {e}", path.display())))?;
                pngs.push((path.with_extension("png"), png));
            }
        }
        files.extend(pngs);
        Ok(())
    }
}

/// Before a sweep: with `--format png`, a font to draw with and, at the PNG beside each SVG
/// of `results`, nothing that is not a regular file, so that a sweep does not run to fail
/// only at its pictures.
pub fn preflight(figures: &FigureArgs, results: &[PathBuf]) -> Result<(), CliError> {
    if figures.format == Format::Svg {
        return Ok(());
    }
    crate::plot::png::can_rasterise()?;
    for svg in results
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "svg"))
    {
        crate::io::refuse_special(&svg.with_extension("png"))?;
    }
    Ok(())
}

/// The pairs of `files` as the all-or-none writer takes them.
pub fn as_refs(files: &[(PathBuf, Vec<u8>)]) -> Vec<(&Path, &[u8])> {
    files
        .iter()
        .map(|(p, b)| (p.as_path(), b.as_slice()))
        .collect()
}

/// The PNGs of the SVGs a sweep wrote (`files`), rasterised from those files and written
/// together, all or none; their paths printed.
pub fn pngs_of_written(figures: &FigureArgs, files: &[PathBuf]) -> Result<(), CliError> {
    if figures.format == Format::Svg {
        return Ok(());
    }
    let mut out = Vec::new();
    for p in files
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "svg"))
    {
        let bytes = std::fs::read(p).map_err(|e| CliError::Io(format!("{}: {e}", p.display())))?;
        out.push((p.clone(), bytes));
    }
    figures.add_pngs(&mut out)?;
    out.retain(|(p, _)| p.extension().is_some_and(|e| e == "png"));
    crate::io::write_all_atomic(&as_refs(&out))?;
    let names: Vec<String> = out.iter().map(|(p, _)| p.display().to_string()).collect();
    say!("wrote {}", names.join(", "));
    Ok(())
}
