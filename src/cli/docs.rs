//! What the program says about itself: `sweeps` (the shipped sweep files), `completions SHELL`
//! (clap_complete) and `man [COMMAND]` (clap_mangen), all on stdout.

use super::args::{CompletionsArgs, ManArgs};
use super::error::CliError;
use super::Cli;
use crate::sweep::{shipped, spec};
use clap::CommandFactory;

/// `plate-impact sweeps`: name, grid and what each shipped sweep maps.
pub fn sweeps() -> Result<i32, CliError> {
    say!("shipped sweeps (run one with `plate-impact sweep NAME`; a file of that name wins):");
    for s in shipped::SHIPPED {
        let plan = spec::parse(s.text, s.name)?;
        let g = &plan.grid;
        say!(
            "  {:<16} {:>3} x {:<3} {:<24} {:<16} {}",
            s.name,
            g.x.len(),
            g.y.len(),
            format!("{} x {}", g.x.input, g.y.input),
            crate::report::ModelLabel(plan.template.modes).short(),
            s.about
        );
    }
    Ok(0)
}

/// `plate-impact completions SHELL`.
pub fn completions(args: &CompletionsArgs) -> Result<i32, CliError> {
    let mut cmd = Cli::command();
    let mut buf = Vec::new();
    clap_complete::generate(args.shell, &mut cmd, "plate-impact", &mut buf);
    say!("{}", String::from_utf8_lossy(&buf).trim_end());
    Ok(0)
}

/// `plate-impact man [COMMAND]`.
pub fn man(args: &ManArgs) -> Result<i32, CliError> {
    let mut cmd = Cli::command();
    cmd.build();
    let page = match &args.command {
        None => cmd,
        Some(name) => {
            let names: Vec<String> = cmd
                .get_subcommands()
                .map(|c| c.get_name().to_string())
                .collect();
            let sub = cmd.find_subcommand(name).cloned().ok_or_else(|| {
                CliError::Input(format!(
                    "man {name}: no such command (one of {})",
                    names.join(", ")
                ))
            })?;
            // A one-shot command: the page name lives as long as the process.
            sub.name(&*format!("plate-impact-{name}").leak())
        }
    };
    let mut buf = Vec::new();
    clap_mangen::Man::new(page)
        .render(&mut buf)
        .map_err(|e| CliError::Io(format!("man: {e}")))?;
    say!("{}", String::from_utf8_lossy(&buf).trim_end());
    Ok(0)
}
