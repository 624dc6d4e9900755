//! The JSON shapes of the command-line contract, built by hand.
//!
//! polynomial: `{"var", "coeffs", "exact"}` with coefficients from the
//! highest power down; complex number: `{"re", "im"}`.

use serde_json::{Value, json};
use zplane::poly::{Complex64, Poly, Q, Var, coeff::q_to_f64};

use crate::num;

/// The name of a variable as the JSON contract spells it.
pub(crate) fn var_name(v: Var) -> &'static str {
    v.name()
}

/// An exact polynomial: float coefficients and exact strings, highest power first.
pub(crate) fn poly_q(p: &Poly<Q>) -> Value {
    let desc = p.to_descending();
    json!({
        "var": var_name(p.var()),
        "coeffs": desc.iter().map(q_to_f64).collect::<Vec<_>>(),
        "exact": desc.iter().map(num::exact).collect::<Vec<_>>(),
    })
}

/// A complex number.
/// An exact complex algebraic number: its minimal polynomial (in `x`), the
/// isolating box with exact ends (`im` is `[0, 0]` for a real number), its
/// parts correctly rounded (`value`, [`ComplexAlgNum::to_c64`] of `a`, passed
/// in where already computed), and its printed form.
///
/// [`ComplexAlgNum::to_c64`]: zplane::sym::region::ComplexAlgNum::to_c64
pub(crate) fn algebraic(a: &zplane::sym::region::ComplexAlgNum, value: Complex64) -> Value {
    let ((re_lo, re_hi), (im_lo, im_hi)) = a.bounds();
    json!({
        "poly": a.minimal_poly().map_or(Value::Null, |p| poly_q(&p.with_var(Var::X))),
        "re": [num::exact(&re_lo), num::exact(&re_hi)],
        "im": [num::exact(&im_lo), num::exact(&im_hi)],
        "value": complex(value),
        "text": a.to_string(),
    })
}

pub(crate) fn complex(z: Complex64) -> Value {
    json!({ "re": z.re, "im": z.im })
}

/// An exact rational as a JSON number (lossy) — for fields the contract
/// declares as numbers.
pub(crate) fn number(q: &Q) -> Value {
    Value::from(q_to_f64(q))
}

/// Pretty-prints with two-space indentation, keeping arrays of numbers and
/// strings, and small objects of scalars (`{"re": 0.2, "im": 0.4}`), on one
/// line, so that coefficient lists read like the textbook's.
pub(crate) fn pretty(v: &Value) -> String {
    let mut out = String::new();
    write_value(v, 0, &mut out);
    out
}

fn is_scalar(v: &Value) -> bool {
    !matches!(v, Value::Array(_) | Value::Object(_))
}

fn is_flat(v: &Value) -> bool {
    match v {
        Value::Array(a) => a.iter().all(is_scalar),
        Value::Object(o) => o.len() <= 6 && o.values().all(is_scalar),
        _ => true,
    }
}

fn write_flat(v: &Value, out: &mut String) {
    match v {
        Value::Array(a) => {
            out.push('[');
            for (i, x) in a.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                out.push_str(&x.to_string());
            }
            out.push(']');
        }
        Value::Object(o) => {
            out.push('{');
            for (i, (k, x)) in o.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                out.push_str(&Value::from(k.as_str()).to_string());
                out.push_str(": ");
                out.push_str(&x.to_string());
            }
            out.push('}');
        }
        other => out.push_str(&other.to_string()),
    }
}

fn write_value(v: &Value, indent: usize, out: &mut String) {
    if is_flat(v) {
        return write_flat(v, out);
    }
    let pad = "  ".repeat(indent + 1);
    let (open, close) = if v.is_array() { ('[', ']') } else { ('{', '}') };
    out.push(open);
    out.push('\n');
    let items: Vec<(Option<&String>, &Value)> = match v {
        Value::Array(a) => a.iter().map(|x| (None, x)).collect(),
        Value::Object(o) => o.iter().map(|(k, x)| (Some(k), x)).collect(),
        _ => Vec::new(),
    };
    let n = items.len();
    for (i, (k, x)) in items.into_iter().enumerate() {
        out.push_str(&pad);
        if let Some(k) = k {
            out.push_str(&Value::from(k.as_str()).to_string());
            out.push_str(": ");
        }
        write_value(x, indent + 1, out);
        if i + 1 < n {
            out.push(',');
        }
        out.push('\n');
    }
    out.push_str(&"  ".repeat(indent));
    out.push(close);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pretty_keeps_flat_values_on_one_line() {
        let v = json!({"poly": {"var": "z", "coeffs": [1.0, -0.4], "exact": ["1", "-0.4"]},
                       "roots": [{"re": 0.4, "im": 0.0, "multiplicity": 1}], "empty": []});
        assert_eq!(
            pretty(&v),
            "{\n  \"empty\": [],\n  \"poly\": {\n    \"coeffs\": [1.0, -0.4],\n    \"exact\": [\"1\", \"-0.4\"],\n    \"var\": \"z\"\n  },\n  \"roots\": [\n    {\"im\": 0.0, \"multiplicity\": 1, \"re\": 0.4}\n  ]\n}"
        );
        // It is JSON: it parses back to the same value.
        assert_eq!(serde_json::from_str::<Value>(&pretty(&v)).unwrap(), v);
    }

    #[test]
    fn polynomial_shape_matches_the_contract() {
        // CLI.md's example: z^3 - 2.4z^2 + z - 0.4.
        let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
        assert_eq!(
            poly_q(&p).to_string(),
            r#"{"coeffs":[1.0,-2.4,1.0,-0.4],"exact":["1","-2.4","1","-0.4"],"var":"z"}"#
        );
    }
}
