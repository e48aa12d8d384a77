//! `railvib presets`: the embedded and user presets, one line each.

use serde_json::json;

use super::args::{ListFormat, PresetsArgs};
use super::table;
use crate::error::Result;
use crate::model::preset::{PresetSource, list_presets};

/// The listing as text or JSON.
pub fn presets(args: &PresetsArgs) -> Result<String> {
    let entries = list_presets()?;
    Ok(match args.format {
        ListFormat::Json => {
            let list: Vec<_> = entries
                .iter()
                .map(|e| {
                    let (source, path) = match &e.source {
                        PresetSource::Embedded => ("embedded", None),
                        PresetSource::User(p) => ("user", Some(p.display().to_string())),
                    };
                    json!({"name": e.name, "source": source, "path": path, "description": e.description})
                })
                .collect();
            serde_json::to_string_pretty(&list).expect("JSON of strings") + "\n"
        }
        ListFormat::Text => {
            let rows: Vec<Vec<String>> = entries
                .iter()
                .map(|e| {
                    let source = match e.source {
                        PresetSource::Embedded => "embedded",
                        PresetSource::User(_) => "user",
                    };
                    vec![e.name.clone(), source.to_string(), e.description.clone()]
                })
                .collect();
            table::render_aligned(&["name", "source", "description"], &rows, 3)
        }
    })
}
