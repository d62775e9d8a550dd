//! One exchange with a robot program: the greeting, then message by message
//! an action performed on the [`Robot`] and its answer, until `done` or
//! `give_up`, or until the robot fails (one line, `Halt::Fault`).

use super::Remote;
use super::message::{Action, Answer, Greeting, Senses, VERSION, Why};
use super::oracle::{MarkerKind, StringKind};
use super::process::{Child, PipeFault, status_text};
use crate::algo::Map;
use crate::body::{Halt, Robot, Step};
use crate::event::{Event, Half};
use std::time::{Duration, Instant};

/// How long a robot may take to exit once its input is closed.
const GRACE: Duration = Duration::from_millis(500);

/// What one message led to.
enum Next {
    Answer(Answer),
    End(Result<Map, Halt>),
}

/// How one run ended, beside its result.
pub(super) struct Ending {
    /// The robot's stderr, when collected.
    pub log: Option<Vec<u8>>,
    /// The shell could not run the command at all (exit status 126, not
    /// executable, or 127, not found) and the robot sent nothing.
    pub unrunnable: bool,
}

/// Runs the robot to its end.
pub(super) fn run(remote: &Remote, robot: &mut Robot) -> (Result<Map, Halt>, Ending) {
    let o = &remote.options;
    let mut child = match Child::spawn(&remote.command, o.stderr, remote.max_line()) {
        Ok(c) => c,
        Err(e) => {
            // `sh` itself did not start (no process, no memory): that may
            // pass, so it is not a verdict on the command.
            let ending = Ending {
                log: None,
                unrunnable: false,
            };
            return (Err(Halt::Fault(e)), ending);
        }
    };
    let mut s = Session {
        remote,
        child: &mut child,
        total_deadline: o.total_timeout.map(|t| Instant::now() + t),
        out: Vec::with_capacity(256),
        line: 0,
    };
    let result = s.exchange(robot);
    if let Err(Halt::Fault(why)) = &result {
        // Told to the robot too, best effort: it may already be gone.
        s.tell(&Answer {
            fault: Some(why.clone()),
            ..Answer::default()
        });
    }
    let spoke = s.line > 0;
    let status = child.finish(GRACE);
    let code = status.and_then(|st| st.code());
    let ending = Ending {
        log: child.take_log(),
        unrunnable: !spoke && code.is_some_and(super::process::shell_could_not_run),
    };
    (result, ending)
}

struct Session<'a> {
    remote: &'a Remote,
    child: &'a mut Child,
    total_deadline: Option<Instant>,
    /// The answer being written, reused.
    out: Vec<u8>,
    /// Lines received so far: the number of the current one.
    line: u64,
}

fn fault<T>(why: impl Into<String>) -> Result<T, Halt> {
    Err(Halt::Fault(why.into()))
}

impl Session<'_> {
    fn deadline(&self) -> Instant {
        let answer = Instant::now() + self.remote.options.answer_timeout;
        match self.total_deadline {
            Some(t) => t.min(answer),
            None => answer,
        }
    }

    fn pipe_fault(&mut self, f: PipeFault, waiting: &str) -> Halt {
        let writing = waiting.starts_with("while clew was writing");
        let o = &self.remote.options;
        Halt::Fault(match f {
            PipeFault::Closed => {
                let status = self.child.finish(GRACE);
                format!(
                    "the robot ended ({}) {waiting} (its stderr may say why)",
                    status_text(status)
                )
            }
            PipeFault::Timeout => match self.total_deadline {
                Some(t) if Instant::now() >= t => format!(
                    "the robot's run took longer than the whole-run limit of {} (--robot-timeout), {waiting}",
                    secs(o.total_timeout.unwrap_or_default())
                ),
                _ if writing => format!(
                    "the robot did not read its input for {} (--robot-timeout), {waiting}",
                    secs(o.answer_timeout)
                ),
                _ => format!(
                    "the robot did not answer within {} (--robot-timeout), {waiting}",
                    secs(o.answer_timeout)
                ),
            },
            PipeFault::TooLong(max) => format!(
                "the robot sent a line longer than {} without a newline (a flood), {waiting}",
                crate::fsio::size(max as u64)
            ),
            PipeFault::Io(e) => format!("the robot's pipe failed ({e}), {waiting}"),
        })
    }

    fn send<T: serde::Serialize>(&mut self, msg: &T) -> Result<(), Halt> {
        self.out.clear();
        serde_json::to_writer(&mut self.out, msg).expect("answers serialise");
        let deadline = self.deadline();
        let out = std::mem::take(&mut self.out);
        let sent = self.child.send(&out, deadline);
        self.out = out;
        sent.map_err(|f| self.pipe_fault(f, "while clew was writing to it"))
    }

    /// Sends, ignoring failure: for the last word to a failing robot.
    fn tell(&mut self, msg: &Answer) {
        self.out.clear();
        if serde_json::to_writer(&mut self.out, msg).is_ok() {
            let out = std::mem::take(&mut self.out);
            let _ = self
                .child
                .send(&out, Instant::now() + Duration::from_millis(100));
        }
    }

    fn exchange(&mut self, robot: &mut Robot) -> Result<Map, Halt> {
        self.set_up(robot)?;
        let oracle = &self.remote.oracle;
        let greeting = Greeting {
            protocol: "clew-robot",
            version: VERSION,
            oracle,
            senses: Senses::read(robot, oracle),
        };
        self.send(&greeting)?;
        loop {
            if self.total_deadline.is_some_and(|t| Instant::now() >= t) {
                return Err(self.pipe_fault(PipeFault::Timeout, "still running"));
            }
            let deadline = self.deadline();
            let waiting = if self.line == 0 {
                "before its first message".to_string()
            } else {
                format!("after line {}, before `done`", self.line)
            };
            let action = match self.child.recv(deadline) {
                Ok(bytes) => match serde_json::from_slice::<Action>(bytes) {
                    Ok(a) => Ok(a),
                    Err(e) => Err(format!(
                        "line {}: not a protocol message ({e}): `{}`",
                        self.line + 1,
                        crate::text::echo(&String::from_utf8_lossy(bytes))
                    )),
                },
                Err(f) => return Err(self.pipe_fault(f, &waiting)),
            };
            self.line += 1;
            let action = action.map_err(Halt::Fault)?;
            let line = self.line;
            let next = act(&self.remote.oracle, robot, action).map_err(|h| match h {
                Halt::Misuse(why) | Halt::Fault(why) => Halt::Fault(format!(
                    "line {line}: the robot broke a rule: {why}: `{}`",
                    crate::text::echo(&String::from_utf8_lossy(self.child.last_line()))
                )),
                other => other,
            })?;
            match next {
                Next::Answer(a) => self.send(&a)?,
                Next::End(result) => {
                    if result.is_ok() || matches!(result, Err(Halt::Cannot(_))) {
                        self.tell(&Answer {
                            ok: true,
                            end: Some(if result.is_ok() { "done" } else { "give_up" }),
                            ..Answer::default()
                        });
                    }
                    return result;
                }
            }
        }
    }

    /// A fixed oracle is in place before the greeting (MODEL.md §2): the
    /// string tied at the start pointing at door 0, or the marker put down.
    fn set_up(&mut self, robot: &mut Robot) -> Result<(), Halt> {
        let oracle = &self.remote.oracle;
        if oracle.fixed && oracle.string == StringKind::Epsilon && robot.degree() > 0 {
            robot.tie(Some(0))?;
        }
        if oracle.marker == MarkerKind::Fixed {
            robot.place_marker()?;
        }
        Ok(())
    }
}

fn secs(d: Duration) -> String {
    format!("{} s", d.as_secs_f64())
}

/// Performs one action. A rule the oracle or the world does not allow is a
/// fault (the caller adds the line); a `go` short of string is refused.
fn act(oracle: &super::Oracle, robot: &mut Robot, action: Action) -> Result<Next, Halt> {
    let senses = |robot: &Robot| {
        Next::Answer(Answer {
            ok: true,
            senses: Some(Senses::read(robot, oracle)),
            ..Answer::default()
        })
    };
    let no_string = || {
        fault(format!(
            "this robot has no string (--oracle {}); choose an oracle with one",
            oracle.name
        ))
    };
    let string = |moving: bool| -> Result<(), Halt> {
        if !oracle.has_string() {
            return no_string();
        }
        if moving && oracle.fixed {
            return fault(format!(
                "the string of --oracle {} is fixed: clew tied it at the start and it may not be moved",
                oracle.name
            ));
        }
        Ok(())
    };
    let marker = || -> Result<(), Halt> {
        match oracle.marker {
            MarkerKind::Movable => Ok(()),
            MarkerKind::Fixed => fault(format!(
                "the marker of --oracle {} is fixed: clew put it down at the start and it may not be moved",
                oracle.name
            )),
            MarkerKind::None => fault(format!(
                "this robot has no marker (--oracle {}); try --oracle marker",
                oracle.name
            )),
        }
    };
    let note = |robot: &mut Robot, e: Event| -> Result<Next, Halt> {
        robot.note(e)?;
        Ok(Next::Answer(Answer {
            ok: true,
            ..Answer::default()
        }))
    };
    match action {
        Action::Go { door, intent } => match robot.try_go(door, Why::intent(intent))? {
            Step::Moved => Ok(senses(robot)),
            Step::Refused => Ok(refused(robot, oracle, door, None)),
        },
        Action::Walk {
            doors,
            intent,
            until,
        } => {
            let intent = Why::intent(intent);
            for (k, &door) in doors.iter().enumerate() {
                if robot.try_go(door, intent)? == Step::Refused {
                    return Ok(refused(robot, oracle, door, Some(k)));
                }
                if let Some(sight) = until.iter().find(|s| s.seen(robot)) {
                    return Ok(Next::Answer(Answer {
                        ok: true,
                        walked: Some(k + 1),
                        stopped: Some(sight.name()),
                        senses: Some(Senses::read(robot, oracle)),
                        ..Answer::default()
                    }));
                }
            }
            Ok(Next::Answer(Answer {
                ok: true,
                walked: Some(doors.len()),
                senses: Some(Senses::read(robot, oracle)),
                ..Answer::default()
            }))
        }
        Action::Rewind => {
            string(false)?;
            robot.rewind()?;
            Ok(senses(robot))
        }
        Action::Tie { door } => {
            string(true)?;
            if door.is_some() && oracle.string != StringKind::Epsilon {
                return fault(
                    "only an ε string is tied pointing at a door; tie a long string with no `door`",
                );
            }
            robot.tie(door)?;
            Ok(senses(robot))
        }
        Action::Untie => {
            string(true)?;
            robot.untie()?;
            Ok(senses(robot))
        }
        Action::Drop => {
            string(true)?;
            robot.drop_end()?;
            Ok(senses(robot))
        }
        Action::PickUp => {
            string(true)?;
            robot.pick_up()?;
            Ok(senses(robot))
        }
        Action::Knot { door } => {
            string(false)?;
            if !oracle.knots {
                return fault(format!(
                    "a knot needs an unbounded string (--oracle knots-door, knots-vertex or knots-greedy), not --oracle {}",
                    oracle.name
                ));
            }
            let id = robot.knot(door)?;
            Ok(Next::Answer(Answer {
                ok: true,
                knot: Some(id),
                senses: Some(Senses::read(robot, oracle)),
                ..Answer::default()
            }))
        }
        Action::PlaceMarker => {
            marker()?;
            robot.place_marker()?;
            Ok(senses(robot))
        }
        Action::TakeMarker => {
            marker()?;
            robot.take_marker()?;
            Ok(senses(robot))
        }
        Action::Explore { v, door } => note(robot, Event::Explore { e: half(v, door) }),
        Action::Test {
            k,
            of,
            v,
            door,
            path,
        } => note(
            robot,
            Event::Test {
                k,
                of,
                h: half(v, door),
                path,
            },
        ),
        Action::Reject { case, after } => note(
            robot,
            Event::Reject {
                case: case.into(),
                after,
            },
        ),
        Action::Confirm => note(robot, Event::Confirm),
        Action::Visit { v } => note(robot, Event::Visit { v }),
        Action::NonLoop { degree } => note(robot, Event::NonLoop { degree }),
        Action::Loop {
            v,
            door,
            to_v,
            to_door,
        } => note(
            robot,
            Event::Loop {
                e: half(v, door),
                other: half(to_v, to_door),
            },
        ),
        Action::Defer { v, door } => note(robot, Event::Defer { e: half(v, door) }),
        Action::Recognise { v } => note(robot, Event::Recognise { v }),
        Action::Note { text } => note(
            robot,
            Event::Note {
                text: text.chars().take(crate::event::NOTE_MAX).collect(),
            },
        ),
        Action::Done { map } => {
            let map = map_of(&map).map_err(|why| {
                Halt::Fault(format!(
                    "the map sent with `done` has the wrong form: {why}"
                ))
            })?;
            robot.note(Event::Done)?;
            Ok(Next::End(Ok(map)))
        }
        Action::GiveUp { reason } => Ok(Next::End(Err(Halt::Cannot(format!(
            "the robot gave up: {}",
            if reason.is_empty() {
                "no reason given".to_string()
            } else {
                crate::text::echo(&reason)
            }
        ))))),
    }
}

fn half(v: u32, door: u32) -> Half {
    Half { v, door }
}

fn refused(robot: &Robot, oracle: &super::Oracle, door: usize, walked: Option<usize>) -> Next {
    Next::Answer(Answer {
        ok: false,
        refused: Some(format!(
            "go through door {door} needs more string than there is"
        )),
        walked,
        senses: Some(Senses::read(robot, oracle)),
        ..Answer::default()
    })
}

/// The robot's map from its exchange JSON: checked as any exchange file,
/// and in the robot's own numbering (vertex 0 the start, door 0 there the
/// start reference).
fn map_of(x: &crate::exchange::Exchange) -> Result<Map, String> {
    x.validate()?;
    if x.start != 0 || x.start_port != 0 {
        return Err(format!(
            "start {} and start_port {}: a robot's map has the start as vertex 0 and its door 0 as port 0",
            x.start, x.start_port
        ));
    }
    let doors: Vec<Vec<Option<Half>>> = x
        .vertices
        .iter()
        .map(|v| {
            v.doors
                .iter()
                .map(|d| d.map(|d| Half::new(d.to, d.door)))
                .collect()
        })
        .collect();
    Ok(Map::from_doors(&doors))
}
