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
