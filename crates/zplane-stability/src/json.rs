//! The JSON shape shared by the tests (CLI.md, `stability`):
//! `{"table": [[...]], "rows": [...], "conditions": [{text, holds}], "verdict", ...}`.

use serde_json::{Value, json};

use crate::coeff::WorkCoeff;
use crate::table::Table;
use crate::verdict::{Criterion, Verdict};

/// The verdict as JSON: `{"verdict", "outside", "on_boundary"}` (counts null when unknown).
///
/// # Examples
/// ```
/// use zplane_stability::{json::verdict_json, Verdict};
/// let v = verdict_json(&Verdict::Unstable { outside: 1, on_boundary: 0 });
/// assert_eq!(v, serde_json::json!({ "verdict": "unstable", "outside": 1, "on_boundary": 0 }));
/// assert!(verdict_json(&Verdict::Conditional)["outside"].is_null());
/// ```
#[must_use]
pub fn verdict_json(v: &Verdict) -> Value {
    let mut o =
        json!({ "verdict": v.name(), "outside": v.outside(), "on_boundary": v.on_boundary() });
    if let Verdict::TooCloseToCall { test, criterion } = v {
        o["undecided"] = json!({ "test": test, "criterion": criterion });
    }
    o
}

/// One test's JSON object; `extra`'s fields are merged in.
pub(crate) fn test_json<W: WorkCoeff>(
    table: &Table,
    criteria: &[Criterion<W>],
    verdict: &Verdict,
    extra: Value,
) -> Value {
    let mut o = verdict_json(verdict);
    o["table"] = json!(table.rows_text());
    o["values"] = json!(table.rows_f64());
    o["rows"] = table.to_json()["rows"].clone();
    o["notes"] = json!(table.notes);
    o["conditions"] = Value::Array(criteria.iter().map(Criterion::to_json).collect());
    if let (Value::Object(m), Value::Object(e)) = (&mut o, extra) {
        m.extend(e);
    }
    o
}
