//! A usage error (a bad argument, an unknown option or subcommand) in one
//! line, as clew's other errors are; help and `--version` as clap prints
//! them.

use clap::error::ErrorKind;

/// Whether `e` is a usage error, not help or a version asked for.
pub fn is_error(e: &clap::Error) -> bool {
    !matches!(
        e.kind(),
        ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    )
}

/// A usage error in one line, as clew's other errors are: clap's message,
/// its tips in brackets, and the usage line of the command it was given to.
pub fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let mut message = String::new();
    let (mut tips, mut usage) = (Vec::new(), None);
    for line in text.lines().map(str::trim) {
        if let Some(m) = line.strip_prefix("error: ") {
            message = m.to_string();
        } else if let Some(t) = line.strip_prefix("tip: ") {
            tips.push(t.to_string());
        } else if let Some(u) = line.strip_prefix("Usage: ") {
            usage = Some(u.to_string());
        }
    }
    if message.is_empty() {
        message = text
            .lines()
            .next()
            .unwrap_or("bad usage")
            .trim()
            .to_string();
    }
    for tip in tips {
        message.push_str(&format!(" ({tip})"));
    }
    match usage {
        Some(u) => format!("{message}; usage: {u}"),
        None => message,
    }
}
