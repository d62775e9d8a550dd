use clap::Parser;
use std::process::ExitCode;

// Every command prints through `cli::out`, which applies one rule to
// standard output and error: a closed pipe ends the command quietly with
// exit 141, any other write error is one line and exit 1, never a panic, and
// control characters in what is printed are shown, not obeyed. Shadowing the
// std macros here makes that hold for every command, present and future,
// without each remembering it.
macro_rules! println {
    () => {
        $crate::cli::out::print(format_args!("\n"))
    };
    ($($arg:tt)*) => {
        $crate::cli::out::print(format_args!("{}\n", format_args!($($arg)*)))
    };
}

macro_rules! print {
    ($($arg:tt)*) => {
        $crate::cli::out::print(format_args!($($arg)*))
    };
}

macro_rules! eprintln {
    ($($arg:tt)*) => {
        $crate::cli::out::note(format_args!("{}\n", format_args!($($arg)*)))
    };
}

mod cli;

fn main() -> ExitCode {
    // Lossy: a non-UTF-8 argument must not panic here; clap reports it.
    let args: Vec<String> = std::env::args_os()
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let e = cli::suggest::with_suggestion(e, &args);
            if !cli::usage::is_error(&e) {
                // Help and --version exit 0; help for a bare group, 2.
                e.exit();
            }
            eprintln!("clew: {}", cli::usage::one_line(&e));
            return ExitCode::from(2);
        }
    };
    let result = cli::main(cli);
    cli::out::flush();
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            if !f.message.is_empty() {
                eprintln!("clew: {}", f.message);
            }
            ExitCode::from(f.code)
        }
    }
}
