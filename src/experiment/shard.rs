//! Experiments past one machine: `--shard I/N` runs a disjoint slice of a
//! sweep, and `merge` joins the slices into exactly the bytes an unsharded
//! run writes.
//!
//! Every run of a sweep is named by its row's identity (world and
//! algorithm, [`key`]), and a shard owns the runs whose key hashes to it.
//! The sweep itself is built the same way in every shard and in the merge:
//! the same jobs in the same order. A shard runs only the jobs it owns and
//! keeps their rows; the merge runs none, and takes every row from the
//! shards. Everything downstream (means, fits, plots, Markdown) is then the
//! code of an unsharded run, fed the same rows, so the files cannot differ.
//! Runs that decide the sweep's shape (the circumference runs whose deepest
//! string picks Figure 5's lengths) are run whole by every shard.

use super::record::{HEADER, Row, parse_csv, write_csv};
use super::{Config, Which};
use std::collections::{BTreeMap, HashMap};
use std::sync::{Arc, Mutex};

/// Shard `index` (1-based) of `count`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// Parses `I/N`, 1 ≤ I ≤ N ≤ 10 000.
    pub fn parse(text: &str) -> Result<Shard, String> {
        let bad = || format!("--shard `{text}`: give I/N with 1 <= I <= N, e.g. --shard 2/8");
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count): (usize, usize) = (
            i.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if index == 0 || index > count || count > 10_000 {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// Whether this shard runs the job named `key`.
    pub fn owns(&self, key: &str) -> bool {
        (fnv1a(key) % self.count as u64) as usize == self.index - 1
    }

    /// The file a shard of `which` (a series name, or `all`) writes.
    pub fn file_name(&self, which: &str) -> String {
        format!("{which}.shard-{}-of-{}.csv", self.index, self.count)
    }
}

/// FNV-1a: a hash fixed by its definition, so that every machine and every
/// clew version splits a sweep the same way.
fn fnv1a(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// A run's identity: its world and its algorithm (with the string length),
/// written as in the CSV.
pub fn key(row: &Row) -> String {
    format!(
        "{},{},{},{},{},{},{}",
        row.scenario,
        row.rows,
        row.cols,
        row.holes,
        row.seed,
        row.algorithm,
        row.length.map(|l| l.to_string()).unwrap_or_default()
    )
}

/// Where an experiment's rows come from.
#[derive(Clone, Debug, Default)]
pub enum Rows {
    /// Every run is made here: an ordinary experiment.
    #[default]
    Run,
    /// Only the runs `shard` owns are made; their rows are kept in `kept`.
    /// The others stand in as placeholders, whose files are never written.
    Shard {
        shard: Shard,
        kept: Arc<Mutex<BTreeMap<String, Row>>>,
    },
    /// No run is made: every row comes from the shards' files.
    Merged(Arc<HashMap<String, Row>>),
}

/// Two configurations are alike whatever rows they hold: the sweep is what
/// they describe.
impl PartialEq for Rows {
    fn eq(&self, _: &Rows) -> bool {
        true
    }
}

impl Rows {
    /// A new shard of a sweep.
    pub fn shard(shard: Shard) -> Rows {
        Rows::Shard {
            shard,
            kept: Arc::default(),
        }
    }
}

/// The first line of a shard file: what it is a slice of, so that the
/// merge can rebuild exactly that sweep and refuse slices of different ones.
fn preamble(which: &str, shard: Shard, cfg: &Config) -> Result<String, String> {
    let sweep = ron::to_string(cfg).map_err(|e| format!("cannot write the sweep: {e}"))?;
    Ok(format!(
        "# clew experiment shard {}/{} of {which}; sweep {sweep}",
        shard.index, shard.count
    ))
}

/// The text of a shard file: the preamble, then the kept rows by key.
pub fn shard_file(which: &str, cfg: &Config) -> Result<String, String> {
    let Rows::Shard { shard, kept } = &cfg.rows else {
        return Err("not a sharded run".into());
    };
    let kept = kept.lock().unwrap_or_else(|e| e.into_inner());
    let rows: Vec<Row> = kept.values().cloned().collect();
    Ok(format!(
        "{}\n{}",
        preamble(which, *shard, cfg)?,
        write_csv(&rows)
    ))
}

/// One shard file, read back.
struct Slice {
    which: String,
    shard: Shard,
    sweep: String,
    cfg: Config,
    rows: Vec<Row>,
}

fn read_slice(origin: &str, text: &str) -> Result<Slice, String> {
    let (first, rest) = text
        .split_once('\n')
        .ok_or_else(|| format!("{origin}: line 1: not a clew shard file (no preamble)"))?;
    let body = first
        .strip_prefix("# clew experiment shard ")
        .ok_or_else(|| format!("{origin}: line 1: not a clew shard file"))?;
    let (head, sweep) = body
        .split_once("; sweep ")
        .ok_or_else(|| format!("{origin}: line 1: no sweep in the preamble"))?;
    let (shard, which) = head
        .split_once(" of ")
        .ok_or_else(|| format!("{origin}: line 1: no series in the preamble"))?;
    let shard = Shard::parse(shard).map_err(|e| format!("{origin}: line 1: {e}"))?;
    let cfg: Config = ron::from_str(sweep)
        .map_err(|e| format!("{origin}: line 1: the sweep does not read: {e}"))?;
    if !rest.starts_with(HEADER) {
        return Err(format!("{origin}: line 2: expected the header `{HEADER}`"));
    }
    // parse_csv counts from its own first line, which is line 2 here.
    let rows = parse_csv(rest).map_err(|e| {
        match e
            .strip_prefix("line ")
            .and_then(|r| r.split_once(':'))
            .and_then(|(n, m)| n.parse::<usize>().ok().map(|n| (n, m)))
        {
            Some((n, m)) => format!("{origin}: line {}:{m}", n + 1),
            None => format!("{origin}: {e}"),
        }
    })?;
    Ok(Slice {
        which: which.to_string(),
        shard,
        sweep: sweep.to_string(),
        cfg,
        rows,
    })
}

/// The sweep and series of a set of shard files, every row in hand; or why
/// the files are not the whole of one sweep.
pub fn merge(files: &[(String, String)]) -> Result<(Vec<Which>, Config), String> {
    let slices = files
        .iter()
        .map(|(origin, text)| read_slice(origin, text).map(|s| (origin.as_str(), s)))
        .collect::<Result<Vec<_>, String>>()?;
    let Some((first_origin, first)) = slices.first() else {
        return Err("no shard files given: pass the directories the shards wrote".into());
    };
    let count = first.shard.count;
    let mut seen: Vec<Option<&str>> = vec![None; count];
    let mut rows: HashMap<String, Row> = HashMap::new();
    for (origin, s) in &slices {
        if s.which != first.which || s.sweep != first.sweep || s.shard.count != count {
            return Err(format!(
                "{origin} is a shard of another sweep than {first_origin} (series, options or shard count differ): merge the shards of one run only"
            ));
        }
        if let Some(other) = seen[s.shard.index - 1].replace(origin) {
            return Err(format!(
                "{origin} and {other} are both shard {}/{count}: keep one",
                s.shard.index
            ));
        }
        for row in &s.rows {
            let k = key(row);
            if let Some(old) = rows.get(&k)
                && old != row
            {
                return Err(format!(
                    "{origin}: the run {k} differs from another shard's: were they made by different clew versions?"
                ));
            }
            rows.insert(k, row.clone());
        }
    }
    let missing: Vec<String> = (0..count)
        .filter(|&i| seen[i].is_none())
        .map(|i| format!("{}/{count}", i + 1))
        .collect();
    if !missing.is_empty() {
        let which = &first.which;
        return Err(match missing.as_slice() {
            [one] => format!(
                "shard {one} missing: run `clew experiment {which} --shard {one}` with the same options"
            ),
            _ => format!(
                "shards {} missing: run `clew experiment {which} --shard I/{count}` for each with the same options",
                missing.join(", ")
            ),
        });
    }
    let which = match first.which.as_str() {
        "all" => Which::ALL.to_vec(),
        name => vec![
            Which::EVERY
                .into_iter()
                .find(|w| w.name() == name)
                .ok_or_else(|| format!("{first_origin}: line 1: unknown series `{name}`"))?,
        ],
    };
    let mut cfg = first.cfg.clone();
    cfg.rows = Rows::Merged(Arc::new(rows));
    Ok((which, cfg))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_has_exactly_one_owner() {
        for count in [1, 2, 3, 8] {
            for k in ["lattice 3x3,3,3,0,0,fixed-epsilon,", "x", ""] {
                let owners = (1..=count)
                    .filter(|&index| Shard { index, count }.owns(k))
                    .count();
                assert_eq!(owners, 1);
            }
        }
    }

    #[test]
    fn shard_numbers_are_checked() {
        assert_eq!(Shard::parse("2/8"), Ok(Shard { index: 2, count: 8 }));
        for bad in ["0/3", "4/3", "1", "a/b", "1/0"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }
}
