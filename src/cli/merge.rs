//! `railvib merge FILE...`: the parts of a sharded sweep (`sweep --shard
//! K/N`, all JSON or all CSV) back into the document the whole sweep prints.
//! The parts must share the build, the scenario's hash and the sweep's
//! definition, and hold each part 1 … N once (`study::merge`); the merged
//! points must be the values the definition gives, in order.

use std::path::Path;

use serde::Serialize;
use serde::de::DeserializeOwned;

use super::args::MergeArgs;
use super::parts::{check_checksum, check_csv_rows, check_json_points};
use super::sweep::{
    CSV_CHECKSUM, SweepDefinition, SweepDocument, points_checksum, write_heatmap, write_json,
};
use crate::error::{Error, Result};
use crate::files::{MAX_DATA_BYTES, bytes, read_text};
use crate::model::hash::sha256_hex;
use crate::model::limits::MAX_MERGE_BYTES;
use crate::report::parse_comment;
use crate::study::merge::SHARDS;
use crate::study::{
    GridPoint, GridSpec, ModePoint, PeakGrid, PeakPoint, Shard, ShardPart, merge_shards,
};

fn read(path: &Path) -> Result<String> {
    // A part that cannot be read is a bad argument (exit 2), like a gap.
    read_text(path, MAX_DATA_BYTES).map_err(|e| {
        Error::invalid(
            path.display().to_string(),
            format!("unreadable ({e})"),
            format!(
                "a readable part of a sweep: a regular file of UTF-8 text, at most {}",
                bytes(MAX_DATA_BYTES)
            ),
        )
    })
}

fn not_a_part(source: &str, what: &str) -> Error {
    Error::invalid(
        source,
        what,
        "the JSON or CSV output of `railvib sweep` (with --shard K/N)",
    )
}

/// Merge and print.
pub fn merge(args: &MergeArgs) -> Result<String> {
    if let Some(path) = &args.svg {
        super::output::check("--svg", path)?;
    }
    let mut texts: Vec<(String, String)> = Vec::new();
    let mut total = 0u64;
    for p in &args.files {
        let text = read(p)?;
        total += text.len() as u64;
        if total > MAX_MERGE_BYTES {
            return Err(Error::invalid(
                SHARDS,
                format!("{} parts and more", texts.len() + 1),
                format!("parts of at most {} together", bytes(MAX_MERGE_BYTES)),
            ));
        }
        texts.push((p.display().to_string(), text));
    }
    let json = texts[0].1.trim_start().starts_with('{');
    for (source, text) in &texts {
        if text.trim_start().starts_with('{') != json {
            return Err(Error::invalid(
                source.as_str(),
                if json { "CSV" } else { "JSON" },
                format!(
                    "parts all in one format ({} is {})",
                    texts[0].0,
                    if json { "JSON" } else { "CSV" }
                ),
            ));
        }
    }
    if json {
        merge_json(&texts, args)
    } else if let Some(path) = &args.svg {
        Err(Error::invalid(
            "--svg",
            path.display(),
            "the JSON parts of a map (merge draws a heat map from JSON)",
        ))
    } else {
        merge_csv(&texts)
    }
}

/// Which kind of point a JSON part holds, from its definition.
fn merge_json(texts: &[(String, String)], args: &MergeArgs) -> Result<String> {
    #[derive(serde::Deserialize)]
    struct Head {
        sweep: SweepDefinition,
    }
    let (source, text) = &texts[0];
    let head: Head = serde_json::from_str(text)
        .map_err(|e| not_a_part(source, &format!("JSON without a sweep ({e})")))?;
    if head.sweep.axes.len() != 2
        && let Some(path) = &args.svg
    {
        return Err(Error::invalid(
            "--svg",
            path.display(),
            "the parts of a map (sweep --param2): a heat map has two axes",
        ));
    }
    match (head.sweep.axes.len(), head.sweep.quantity.as_str()) {
        (2, _) => {
            let whole = merge_typed::<GridPoint>(texts, |p| (p.value, p.value2))?;
            if let Some(path) = &args.svg {
                let grid = GridSpec {
                    x: whole.sweep.axes[0].clone(),
                    y: whole.sweep.axes[1].clone(),
                };
                let map = PeakGrid {
                    param: whole.param.clone(),
                    param2: whole.param2.clone().unwrap_or_default(),
                    points: whole.points.clone(),
                };
                write_heatmap(path, &grid, &map, args.map)?;
            }
            Ok(write_json(whole))
        }
        (_, "modes") => Ok(write_json(merge_typed::<ModePoint>(texts, |p| {
            (p.value, 0.0)
        })?)),
        _ => Ok(write_json(merge_typed::<PeakPoint>(texts, |p| {
            (p.value, 0.0)
        })?)),
    }
}

fn merge_typed<P: Serialize + DeserializeOwned>(
    texts: &[(String, String)],
    value_of: impl Fn(&P) -> (f64, f64),
) -> Result<SweepDocument<P>> {
    let mut docs = Vec::new();
    let mut parts = Vec::new();
    for (source, text) in texts {
        let doc: SweepDocument<P> = serde_json::from_str(text)
            .map_err(|e| not_a_part(source, &format!("not a sweep's JSON ({e})")))?;
        check_json_points(source, text, &doc.points)?;
        check_checksum(
            source,
            "points_sha256",
            doc.points_sha256.as_deref(),
            &points_checksum(&doc.points),
        )?;
        let total = doc
            .sweep
            .total()
            .map_err(|e| not_a_part(source, &format!("its sweep is not one railvib runs ({e})")))?;
        let identity = vec![
            ("railvib_version".to_string(), doc.railvib_version.clone()),
            ("scenario_hash".to_string(), doc.scenario_hash.clone()),
            (
                "sweep".to_string(),
                serde_json::to_string(&doc.sweep).expect("JSON"),
            ),
        ];
        let mut doc = doc;
        let points = std::mem::take(&mut doc.points);
        parts.push(ShardPart {
            source: source.clone(),
            identity,
            shard: doc.shard.unwrap_or(Shard::WHOLE),
            total,
            points,
        });
        docs.push(doc);
    }
    let points = merge_shards(parts)?;
    let mut whole = docs.swap_remove(0);
    check_values(&whole.sweep, points.iter().map(&value_of))?;
    whole.shard = None;
    whole.points = points;
    Ok(whole)
}

/// Refuse merged points whose values are not the definition's, in order
/// (a part edited, or computed by another sweep under the same definition).
fn check_values(def: &SweepDefinition, got: impl Iterator<Item = (f64, f64)>) -> Result<()> {
    for (i, (want, got)) in def.values()?.into_iter().zip(got).enumerate() {
        if want != got {
            return Err(Error::invalid(
                SHARDS,
                format!("point {} at {:?}", i + 1, got),
                format!("the sweep's value there, {want:?} (a part was edited)"),
            ));
        }
    }
    Ok(())
}

/// One CSV part: its comment line without the shard, its header, and its
/// points (the lines that share their leading value(s): one line a point,
/// or one per mode for a modes sweep).
struct CsvPart {
    comment: String,
    header: String,
    def: SweepDefinition,
    axes: usize,
    part: ShardPart<Vec<String>>,
}

fn parse_csv_part(source: &str, text: &str) -> Result<CsvPart> {
    let (first, body) = text.split_once('\n').unwrap_or((text, ""));
    let pairs = parse_comment(first)
        .ok_or_else(|| not_a_part(source, "CSV without its `# railvib_version=…` line"))?;
    let mut shard = Shard::WHOLE;
    let mut identity = Vec::new();
    let mut checksum = None;
    for (k, v) in &pairs {
        if k == "shard" {
            shard = Shard::parse(v).map_err(|_| not_a_part(source, &format!("shard={v}")))?;
        } else if k == CSV_CHECKSUM {
            checksum = Some(v.as_str());
        } else {
            identity.push((k.clone(), v.clone()));
        }
    }
    check_csv_rows(source, body)?;
    check_checksum(source, CSV_CHECKSUM, checksum, &sha256_hex(body.as_bytes()))?;
    let mut lines = body.lines();
    let axes = if identity.iter().any(|(k, _)| k == "param2") {
        2
    } else {
        1
    };
    let def = definition_of(&identity).map_err(|e| not_a_part(source, &e))?;
    let total = def
        .total()
        .map_err(|e| not_a_part(source, &format!("its sweep is not one railvib runs ({e})")))?;
    let header = lines.next().unwrap_or("").to_string();
    let mut points: Vec<Vec<String>> = Vec::new();
    let mut last_key: Option<String> = None;
    for line in lines {
        let key: String = line.split(',').take(axes).collect::<Vec<_>>().join(",");
        match (&last_key, points.last_mut()) {
            (Some(k), Some(rows)) if *k == key => rows.push(line.to_string()),
            _ => points.push(vec![line.to_string()]),
        }
        last_key = Some(key);
    }
    let comment: Vec<String> = identity.iter().map(|(k, v)| format!("{k}={v}")).collect();
    Ok(CsvPart {
        comment: format!("# {}", comment.join(" ")),
        header,
        def,
        axes,
        part: ShardPart {
            source: source.to_string(),
            identity,
            shard,
            total,
            points,
        },
    })
}

/// CSV parts: the comment line names the build, the scenario, the sweep and
/// the shard; the parts' points are merged under the one header they share.
fn merge_csv(texts: &[(String, String)]) -> Result<String> {
    let parsed = texts
        .iter()
        .map(|(source, text)| parse_csv_part(source, text))
        .collect::<Result<Vec<_>>>()?;
    // An empty part of a modes sweep has no columns of its own: the parts
    // with points must share their header, which is the sweep's.
    let mut with_points = parsed.iter().filter(|c| !c.part.points.is_empty());
    let header = match with_points.next() {
        Some(first) => {
            for other in with_points {
                if other.header != first.header {
                    return Err(Error::invalid(
                        other.part.source.as_str(),
                        format!("header {}", other.header),
                        format!(
                            "header {} as in {}: the parts of one sweep have one table",
                            first.header, first.part.source
                        ),
                    ));
                }
            }
            first.header.clone()
        }
        None => parsed[0].header.clone(),
    };
    let comment = parsed[0].comment.clone();
    let (def, axes) = (parsed[0].def.clone(), parsed[0].axes);
    let points = merge_shards(parsed.into_iter().map(|c| c.part).collect())?;
    // The merged points' leading values (the CSV writes them exactly, `{:e}`).
    let values = points.iter().map(|rows| {
        let mut cells = rows[0].split(',').map(|c| c.parse().unwrap_or(f64::NAN));
        let v = cells.next().unwrap_or(f64::NAN);
        (
            v,
            if axes == 2 {
                cells.next().unwrap_or(f64::NAN)
            } else {
                0.0
            },
        )
    });
    check_values(&def, values)?;
    let mut body = header + "\n";
    for line in points.iter().flatten() {
        body.push_str(line);
        body.push('\n');
    }
    let checksum = sha256_hex(body.as_bytes());
    Ok(format!("{comment} {CSV_CHECKSUM}={checksum}\n{body}"))
}

/// The sweep's definition from a CSV comment's pairs.
fn definition_of(pairs: &[(String, String)]) -> std::result::Result<SweepDefinition, String> {
    let get = |k: &str| {
        pairs
            .iter()
            .find(|(n, _)| n == k)
            .map(|(_, v)| v.clone())
            .ok_or_else(|| format!("no {k}= in its comment line"))
    };
    let num = |k: &str| -> std::result::Result<f64, String> {
        get(k)?.parse().map_err(|_| format!("{k} is not a number"))
    };
    let axis = |suffix: &str| -> std::result::Result<crate::study::SweepSpec, String> {
        Ok(crate::study::SweepSpec {
            param: get(&format!("param{suffix}"))?,
            from: num(&format!("from{suffix}"))?,
            to: num(&format!("to{suffix}"))?,
            points: get(&format!("points{suffix}"))?
                .parse()
                .map_err(|_| format!("points{suffix} is not a whole number"))?,
            log: get(&format!("log{suffix}"))? == "true",
        })
    };
    let mut axes = vec![axis("")?];
    if get("param2").is_ok() {
        axes.push(axis("2")?);
    }
    Ok(SweepDefinition {
        axes,
        quantity: get("quantity")?,
        method: get("method")?,
        scheme: get("scheme")?,
    })
}
