//! The coefficients as JSON, for `zplane motor --json`.

use serde_json::{Map, Value as Json, json};

use super::format::{DIGITS, format_value};
use crate::{DcMotor, ParamName, Prose, Quantity, Value};

fn number(x: f64) -> Json {
    // JSON has no NaN or infinity.
    serde_json::Number::from_f64(x).map_or(Json::Null, Json::Number)
}

/// A value as JSON: a number; `{"re", "im"}` for a complex number (the CLI's
/// complex shape); `{"var", "coeffs"}` for a coefficient list, highest power
/// first; an array for a series. A non-finite number is `null`.
///
/// ```
/// use zplane_motor::{report::value_json, Value};
/// assert_eq!(value_json(&Value::Real(2.5)), serde_json::json!(2.5));
/// assert_eq!(
///     value_json(&Value::Coeffs { var: "z", values: vec![1.0, -0.5] }),
///     serde_json::json!({"var": "z", "coeffs": [1.0, -0.5]})
/// );
/// ```
#[must_use]
pub fn value_json(v: &Value) -> Json {
    match v {
        Value::Real(x) => number(*x),
        Value::Complex { re, im } => json!({"re": number(*re), "im": number(*im)}),
        Value::Coeffs { var, values } => {
            json!({"var": var, "coeffs": values.iter().map(|x| number(*x)).collect::<Vec<_>>()})
        }
        Value::Series(y) => Json::Array(y.iter().map(|x| number(*x)).collect()),
    }
}

/// One quantity as a JSON object: `id` (the golden record), `value`,
/// `text` (the value as the text table prints it), `unit` (or null),
/// `latex`, and `seed` (`{printed, agrees, note}` or null).
///
/// # Examples
/// ```
/// use zplane_motor::{report::quantity_json, Quantity, Value};
/// use zplane_poly::expr::Expr;
/// let j = quantity_json(&Quantity::new("000.B1.wn", "wn", Expr::symbol("omega_n"), Value::Real(2.5)).unit("rad/s"));
/// assert_eq!(j["id"], "000.B1.wn");
/// assert_eq!(j["unit"], "rad/s");
/// assert!(j["seed"].is_null());
/// assert_eq!(j["latex"], "\\omega_{n}");
/// ```
#[must_use]
pub fn quantity_json(q: &Quantity) -> Json {
    json!({
        "id": q.id,
        "value": value_json(&q.value),
        "text": format_value(&q.value),
        "unit": q.unit,
        "latex": q.latex(),
        "seed": q.seed.as_ref().map(|s| json!({
            "printed": s.printed.text(),
            "agrees": s.agrees,
            "note": s.note.as_ref().map(Prose::text),
        })),
    })
}

/// The motor's parameters as JSON: `{"Rp": {"exact": "13/5", "value": 2.6,
/// "unit": "ohm"}, …}`, keyed by the names `--set` takes.
///
/// # Examples
/// ```
/// use zplane_motor::{report::motor_json, DcMotor};
/// let j = motor_json(&DcMotor::default());
/// assert_eq!(j["Rp"]["exact"], "13/5");
/// assert_eq!(j["T"]["unit"], "s");
/// ```
#[must_use]
pub fn motor_json(m: &DcMotor) -> Json {
    let mut map = Map::new();
    for p in ParamName::ALL {
        map.insert(
            p.as_str().to_string(),
            json!({
                "exact": m.param(p).to_string(),
                "value": number(m.get_f64(p)),
                "unit": param_unit(p),
            }),
        );
    }
    Json::Object(map)
}

/// The unit of a motor parameter.
#[must_use]
pub(crate) fn param_unit(p: ParamName) -> &'static str {
    match p {
        ParamName::Rp => "ohm",
        ParamName::Lp => "H",
        ParamName::Kt => "N·m/A",
        ParamName::Ke => "V·s/rad",
        ParamName::Jm => "kg·m²",
        ParamName::T => "s",
    }
}

/// The JSON document of `zplane motor --json` for a list of quantities:
/// `{"motor": {…}, "seed_motor": bool, "digits": 10, "quantities": {name:
/// {id, value, text, unit, latex, seed}, …}}`. `seed_motor` says whether the
/// motor is the seeds' own, the only one the `seed` fields describe.
///
/// ```
/// use zplane_motor::{report::quantities_json, DcMotor, Quantity, Value};
/// let qs = [Quantity::plain("000.B1.wn", "B1.wn", Value::Real(551.2494617))];
/// let j = quantities_json(&DcMotor::default(), &qs);
/// assert_eq!(j["quantities"]["B1.wn"]["value"], serde_json::json!(551.2494617));
/// assert_eq!(j["motor"]["Rp"]["exact"], "13/5");
/// assert_eq!(j["seed_motor"], true);
/// ```
#[must_use]
pub fn quantities_json(m: &DcMotor, quantities: &[Quantity]) -> Json {
    let mut map = Map::new();
    for q in quantities {
        map.insert(q.name.clone(), quantity_json(q));
    }
    json!({
        "motor": motor_json(m),
        "seed_motor": *m == DcMotor::default(),
        "digits": DIGITS,
        "quantities": Json::Object(map),
    })
}
