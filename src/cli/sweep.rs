//! `railvib sweep`: one parameter over a range, peaks or modes per point; or
//! two (`--param2`), a map of peaks and MSE errors, with `--svg` its heat
//! map; `--shard K/N` computes one interleaved part (`study::shard`), which
//! `railvib merge` recombines.
//!
//! Every document says what it is: the build and the scenario's hash
//! (`report::provenance`), the sweep's definition, and for a part its
//! shard. A whole sweep's JSON and CSV are its merged parts' exactly (the
//! JSON's solver times aside), since both are written by [`write_json`] and
//! [`write_csv`] from the same records.

use serde::{Deserialize, Serialize};

use super::args::{DataFormat, PeakArg, Quantity, SweepArgs};
use super::output;
use super::progress::ProgressBar;
use super::run::options;
use super::scenario::resolve;
use crate::error::{Error, Result};
use crate::model::hash::sha256_hex;
use crate::report::{self, Provenance};
use crate::study::grid::{GridSpec, PeakGrid, grid_peaks};
use crate::study::heatmap::{MapField, heatmap_svg};
use crate::study::{
    GridPoint, ModePoint, PeakPoint, PointRuns, Shard, SweepControl, SweepSpec, sweep_modes_shard,
    sweep_peaks_shard,
};

/// What every part of one sweep shares besides the build and the scenario:
/// its axes (one, or two for a map) and how each point is run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepDefinition {
    /// The swept keys and their values (the second, when present, is a map's y).
    pub axes: Vec<SweepSpec>,
    /// `peaks` or `modes`.
    pub quantity: String,
    /// `exact`, `mse` or `both`.
    pub method: String,
    /// `fast` or `reference`.
    pub scheme: String,
}

impl SweepDefinition {
    /// Points in the whole sweep.
    pub fn total(&self) -> Result<usize> {
        Ok(self.values()?.len())
    }

    /// Every point's (value, value2), in the sweep's order (value2 is 0 for
    /// a one-parameter sweep).
    pub fn values(&self) -> Result<Vec<(f64, f64)>> {
        match self.axes.as_slice() {
            [x] => Ok(x.values()?.into_iter().map(|v| (v, 0.0)).collect()),
            [x, y] => GridSpec {
                x: x.clone(),
                y: y.clone(),
            }
            .pairs(),
            _ => Err(Error::invalid(
                "sweep.axes",
                self.axes.len(),
                "one or two axes",
            )),
        }
    }

    /// The CSV comment's pairs for the definition (values hold no spaces).
    pub fn pairs(&self) -> Vec<(&'static str, String)> {
        let mut out = Vec::new();
        let names = [
            ["param", "from", "to", "points", "log"],
            ["param2", "from2", "to2", "points2", "log2"],
        ];
        for (axis, n) in self.axes.iter().zip(names) {
            out.push((n[0], axis.param.clone()));
            out.push((n[1], axis.from.to_string()));
            out.push((n[2], axis.to.to_string()));
            out.push((n[3], axis.points.to_string()));
            out.push((n[4], axis.log.to_string()));
        }
        out.push(("quantity", self.quantity.clone()));
        out.push(("method", self.method.clone()));
        out.push(("scheme", self.scheme.clone()));
        out
    }
}

/// A sweep's JSON document (docs/CLI.md), `P` its kind of point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepDocument<P> {
    /// The build (`report::railvib_version`).
    pub railvib_version: String,
    /// The base scenario's hash (`model::hash`).
    pub scenario_hash: String,
    /// The sweep's definition.
    pub sweep: SweepDefinition,
    /// Which part this is; absent for the whole sweep.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<Shard>,
    /// The (first) swept key.
    pub param: String,
    /// The second key of a map.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub param2: Option<String>,
    /// The points, in the sweep's order.
    pub points: Vec<P>,
    /// [`points_checksum`] of the points, set by [`write_json`]: `merge`
    /// refuses a part whose points do not match it. Absent in the parts of
    /// builds before it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points_sha256: Option<String>,
}

/// The key of a CSV sweep's checksum in its comment line: the SHA-256 of
/// everything after that line (the header and the rows).
pub const CSV_CHECKSUM: &str = "body_sha256";

/// The SHA-256 (hex) of `points` as compact JSON, the fields in their
/// declared order: what a JSON sweep's `points_sha256` holds.
pub fn points_checksum<P: Serialize>(points: &[P]) -> String {
    sha256_hex(serde_json::to_string(points).expect("JSON").as_bytes())
}

/// The one way a sweep's JSON is written, with the checksum of its points.
pub fn write_json<P: Serialize>(mut doc: SweepDocument<P>) -> String {
    doc.points_sha256 = Some(points_checksum(&doc.points));
    serde_json::to_string_pretty(&doc).expect("JSON") + "\n"
}

/// The one way a sweep's CSV is written: the comment line (build, scenario,
/// definition, the shard of a part and the body's checksum), then the
/// header and the rows.
pub fn write_csv(
    provenance: &Provenance,
    def: &SweepDefinition,
    shard: Option<Shard>,
    table: &str,
) -> String {
    let mut extra = def.pairs();
    if let Some(s) = shard {
        extra.push(("shard", s.to_string()));
    }
    extra.push((CSV_CHECKSUM, sha256_hex(table.as_bytes())));
    provenance.csv_comment(&extra) + table
}

fn method_name(args: &SweepArgs) -> String {
    use clap::ValueEnum;
    let name = |v: Option<clap::builder::PossibleValue>| {
        v.map(|p| p.get_name().to_string()).unwrap_or_default()
    };
    name(args.solve.method.to_possible_value())
}

fn scheme_name(args: &SweepArgs) -> String {
    use clap::ValueEnum;
    args.solve
        .scheme
        .to_possible_value()
        .map(|p| p.get_name().to_string())
        .unwrap_or_default()
}

fn quantity_name(q: Quantity) -> String {
    use clap::ValueEnum;
    q.to_possible_value()
        .map(|p| p.get_name().to_string())
        .unwrap_or_default()
}

/// The second axis from its flags.
fn second_axis(args: &SweepArgs) -> Option<SweepSpec> {
    let param = args.param2.clone()?;
    Some(SweepSpec {
        param,
        from: args.from2.unwrap_or(f64::NAN),
        to: args.to2.unwrap_or(f64::NAN),
        points: args.points2.unwrap_or(0),
        log: args.log2,
    })
}

/// What a sweep's output says besides its points, and how it is written.
struct Output {
    provenance: Provenance,
    def: SweepDefinition,
    shard: Option<Shard>,
    param: String,
    format: DataFormat,
}

impl Output {
    /// The JSON document of `points` (`param2`: a map's y key), or the CSV
    /// of its `table`.
    fn write<P: Serialize>(&self, param2: Option<String>, points: Vec<P>, table: &str) -> String {
        match self.format {
            DataFormat::Json => write_json(SweepDocument {
                railvib_version: self.provenance.railvib_version.clone(),
                scenario_hash: self.provenance.scenario_hash.clone(),
                sweep: self.def.clone(),
                shard: self.shard,
                param: self.param.clone(),
                param2,
                points,
                points_sha256: None,
            }),
            DataFormat::Csv => write_csv(&self.provenance, &self.def, self.shard, table),
        }
    }
}

/// Sweep and format.
pub fn sweep(args: &SweepArgs) -> Result<String> {
    let s = resolve(&args.scenario, args.solve.modes.as_deref(), args.solve.rtol)?;
    let spec = SweepSpec {
        param: args.param.clone(),
        from: args.from,
        to: args.to,
        points: args.points,
        log: args.log,
    };
    let y = second_axis(args);
    if y.is_some() && args.quantity == Quantity::Modes {
        return Err(Error::invalid(
            "--quantity",
            "modes",
            "peaks with --param2 (a map tabulates peaks and MSE errors)",
        ));
    }
    let out = Output {
        provenance: Provenance::of(&s),
        def: SweepDefinition {
            axes: std::iter::once(spec.clone()).chain(y.clone()).collect(),
            quantity: quantity_name(args.quantity),
            method: method_name(args),
            scheme: scheme_name(args),
        },
        shard: args.shard.as_deref().map(Shard::parse).transpose()?,
        param: spec.param.clone(),
        format: args.format,
    };
    let part = out.shard.unwrap_or(Shard::WHOLE);
    if let Some(path) = &args.svg {
        if y.is_some() && !part.is_whole() {
            return Err(Error::invalid(
                "--svg",
                path.display(),
                "a whole map: `railvib merge --svg FILE` draws the merged parts",
            ));
        }
        output::check("--svg", path)?;
    }
    let label = match &y {
        Some(y) => format!("map {} × {}", spec.param, y.param),
        None => format!("sweep {}", spec.param),
    };
    let bar = ProgressBar::new(&label, args.quiet);
    let progress = |done: usize, total: usize| bar.update(done, total);
    let control = SweepControl {
        cancel: None,
        progress: Some(&progress),
    };
    let opts = options(&args.solve, false);
    let how = PointRuns {
        methods: args.solve.method.into(),
        options: &opts,
        max_total_steps: args.max_total_steps,
        control,
    };
    if let Some(y) = y {
        let grid = GridSpec { x: spec, y };
        let result = grid_peaks(&s, &grid, part, how)?;
        finite_points(&result.param, &result.points, |p| p.value)?;
        if let Some(path) = &args.svg {
            write_heatmap(path, &grid, &result, args.map)?;
        }
        let table = grid_csv(&result);
        return Ok(out.write(Some(grid.y.param), result.points, &table));
    }
    Ok(match args.quantity {
        Quantity::Modes => {
            let result = sweep_modes_shard(&s, &spec, part)?;
            finite_points(&result.param, &result.points, |p| p.value)?;
            let table = modes_csv(&result.param, &result.points);
            out.write(None, result.points, &table)
        }
        Quantity::Peaks => {
            let result = sweep_peaks_shard(&s, &spec, part, how)?;
            finite_points(&result.param, &result.points, |p| p.value)?;
            let table = peaks_csv(&result.param, &result.points);
            out.write(None, result.points, &table)
        }
    })
}

/// Refuse points with a number that is not finite (JSON would print it as
/// null), naming the point and the field.
fn finite_points<P: Serialize>(
    param: &str,
    points: &[P],
    value_of: impl Fn(&P) -> f64,
) -> Result<()> {
    for p in points {
        report::require_finite(
            &format!("the point {param} = {:e}:", value_of(p)),
            p,
            "the point's values are beyond what the model computes in double precision",
        )?;
    }
    Ok(())
}

/// Draw the heat map of a whole map into `path`.
pub fn write_heatmap(
    path: &std::path::Path,
    grid: &GridSpec,
    result: &PeakGrid,
    peak: PeakArg,
) -> Result<()> {
    let svg = heatmap_svg(grid, result, map_field(peak))?;
    output::write("--svg", path, &svg)
}

fn map_field(arg: PeakArg) -> MapField {
    match arg {
        PeakArg::BeamDisplacement => MapField::BeamDisplacement,
        PeakArg::ContactDisplacement => MapField::ContactDisplacement,
        PeakArg::MidspanDisplacement => MapField::MidspanDisplacement,
        PeakArg::OscillatorAcceleration => MapField::OscillatorAcceleration,
    }
}

/// The peaks table: the swept value, then each method's run fields.
pub fn peaks_csv(param: &str, points: &[PeakPoint]) -> String {
    let mut header = vec![param.to_string()];
    for m in ["exact", "mse"] {
        header.extend(report::run_columns().iter().map(|f| format!("{m}_{f}")));
    }
    let rows = points.iter().map(|p| {
        let mut row = vec![format!("{:e}", p.value)];
        row.extend(report::run_cells(p.runs.exact.as_ref()));
        row.extend(report::run_cells(p.runs.mse.as_ref()));
        row
    });
    report::csv(&header, rows)
}

/// The map table: both values, each method's run fields, the MSE errors.
fn grid_csv(result: &PeakGrid) -> String {
    let mut header = vec![result.param.clone(), result.param2.clone()];
    for m in ["exact", "mse"] {
        header.extend(report::run_columns().iter().map(|f| format!("{m}_{f}")));
    }
    let errors = MapField::ALL.map(|f| format!("mse_error_{}", f.name()));
    header.extend(errors);
    let rows = result.points.iter().map(|p: &GridPoint| {
        let mut row = vec![format!("{:e}", p.value), format!("{:e}", p.value2)];
        row.extend(report::run_cells(p.runs.exact.as_ref()));
        row.extend(report::run_cells(p.runs.mse.as_ref()));
        for f in MapField::ALL {
            row.push(f.of(p).map(|e| format!("{e:e}")).unwrap_or_default());
        }
        row
    });
    report::csv(&header, rows)
}

fn modes_csv(param: &str, points: &[ModePoint]) -> String {
    let Some(first) = points.first().and_then(|p| p.modes.first()) else {
        return report::csv(&[param], Vec::new());
    };
    let mut header = vec![param.to_string()];
    header.extend(report::columns_of(first));
    let rows = points.iter().flat_map(|p| {
        p.modes.iter().map(move |r| {
            let mut row = vec![format!("{:e}", p.value)];
            row.extend(report::cells_of(r));
            row
        })
    });
    report::csv(&header, rows)
}
