//! A typo in a command name gets a suggestion even where clap's own
//! similarity test finds none: clap scores `rnu` against `run` too low,
//! while an edit distance of one transposition is the commonest typo there is.

use clap::CommandFactory;
use clap::error::{ContextKind, ContextValue, ErrorKind};

/// `e` with a suggested subcommand added when clap had none to give.
pub fn with_suggestion(mut e: clap::Error, args: &[String]) -> clap::Error {
    if e.kind() != ErrorKind::InvalidSubcommand || e.get(ContextKind::SuggestedSubcommand).is_some()
    {
        return e;
    }
    let Some(ContextValue::String(typed)) = e.get(ContextKind::InvalidSubcommand).cloned() else {
        return e;
    };
    if let Some(best) = closest(&candidates(args, &typed), &typed) {
        e.insert(
            ContextKind::SuggestedSubcommand,
            ContextValue::Strings(vec![best]),
        );
    }
    e
}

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

/// The subcommands of the command that `typed` was given to: the tokens
/// before it that name subcommands lead down from the root.
fn candidates(args: &[String], typed: &str) -> Vec<String> {
    let mut cmd = super::Cli::command();
    for arg in args.iter().skip(1) {
        if arg == typed {
            break;
        }
        if let Some(sub) = cmd.find_subcommand(arg).cloned() {
            cmd = sub;
        }
    }
    cmd.get_subcommands()
        .map(|s| s.get_name().to_string())
        .collect()
}

/// The candidate within two edits (transpositions count as one) of
/// `typed`; ties go to the earlier candidate, which is the order of `--help`.
fn closest(candidates: &[String], typed: &str) -> Option<String> {
    candidates
        .iter()
        .map(|c| (strsim::damerau_levenshtein(c, typed), c))
        .filter(|&(d, c)| d <= 2 && d < c.len())
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| c.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transpositions_and_near_misses_are_suggested() {
        let names: Vec<String> = ["run", "replay", "step", "scenario"]
            .map(String::from)
            .to_vec();
        assert_eq!(closest(&names, "rnu").as_deref(), Some("run"));
        assert_eq!(closest(&names, "stpe").as_deref(), Some("step"));
        assert_eq!(closest(&names, "senario").as_deref(), Some("scenario"));
        assert_eq!(closest(&names, "xyzzy"), None);
    }
}
