//! The parameters of a sweep and its cases: the Cartesian product of the parameters' values in
//! the order the parameters are listed, the last varying fastest, numbered from 0.

use std::ops::Range;

use serde_json::Value;

/// Most values one range may give.
pub const MAX_RANGE_VALUES: usize = 10_000;

/// Most cases one sweep may have.
pub const MAX_CASES: usize = 1_000_000;

/// One parameter of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// Its name: the dotted path of the value it replaces in the base file (`manoeuvre.start_s`,
    /// `escort_controller.0.max_lever`).
    pub name: String,
    /// Its values, in order.
    pub values: Vec<Value>,
    /// Where the value it replaces is in the base file's text [bytes].
    pub target: Range<usize>,
}

/// Number of cases: the product of the parameters' value counts (one case with no parameter).
pub fn case_count(parameters: &[Parameter]) -> usize {
    parameters.iter().map(|p| p.values.len()).product()
}

/// The parameter values of case `index` (`None` past the last case), in the parameters' order.
pub fn case_values(parameters: &[Parameter], index: usize) -> Option<Vec<(String, Value)>> {
    if index >= case_count(parameters) {
        return None;
    }
    let mut rest = index;
    let mut out = Vec::with_capacity(parameters.len());
    for p in parameters.iter().rev() {
        let n = p.values.len();
        out.push((p.name.clone(), p.values.get(rest % n)?.clone()));
        rest /= n;
    }
    out.reverse();
    Some(out)
}

/// The values `from, from + step, …` up to `to` included (within a billionth of a step); each
/// rounded to 12 significant digits, so that a range by 0.1 gives 0.3 and not 0.30000000000000004.
pub fn range_values(from: f64, to: f64, step: f64) -> Result<Vec<f64>, String> {
    if !(from.is_finite() && to.is_finite() && step.is_finite()) {
        return Err("from, to and step must be finite numbers".into());
    }
    if step == 0.0 {
        return Err("step must not be 0".into());
    }
    let span = (to - from) / step;
    if span < -1e-9 {
        return Err(format!("step {step} goes away from `to` ({from} to {to}): give a step of the other sign"));
    }
    let steps = (span + 1e-9).floor();
    if steps + 1.0 > MAX_RANGE_VALUES as f64 {
        return Err(format!("the range gives {} values; a range may give at most {MAX_RANGE_VALUES}", steps + 1.0));
    }
    // `steps` is a whole number in [0, MAX_RANGE_VALUES).
    let n = steps as usize + 1;
    Ok((0..n).map(|i| round_12(from + i as f64 * step)).collect())
}

fn round_12(x: f64) -> f64 {
    format!("{x:.11e}").parse().unwrap_or(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parameter(name: &str, values: &[i64]) -> Parameter {
        Parameter { name: name.into(), values: values.iter().map(|v| Value::from(*v)).collect(), target: 0..0 }
    }

    #[test]
    fn the_last_parameter_varies_fastest() {
        let p = [parameter("a", &[1, 2]), parameter("b", &[10, 20, 30])];
        assert_eq!(case_count(&p), 6);
        let all: Vec<(i64, i64)> = (0..6)
            .map(|i| {
                let v = case_values(&p, i).unwrap();
                (v[0].1.as_i64().unwrap(), v[1].1.as_i64().unwrap())
            })
            .collect();
        assert_eq!(all, [(1, 10), (1, 20), (1, 30), (2, 10), (2, 20), (2, 30)]);
        assert!(case_values(&p, 6).is_none());
        assert_eq!(case_count(&[]), 1);
        assert_eq!(case_values(&[], 0), Some(vec![]));
    }

    #[test]
    fn ranges_include_their_end_and_read_as_written() {
        assert_eq!(range_values(6.0, 12.0, 1.0).unwrap(), [6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0]);
        assert_eq!(range_values(0.0, 0.3, 0.1).unwrap(), [0.0, 0.1, 0.2, 0.3]);
        assert_eq!(range_values(1.0, 0.0, -0.5).unwrap(), [1.0, 0.5, 0.0]);
        assert_eq!(range_values(5.0, 5.0, 1.0).unwrap(), [5.0]);
        assert_eq!(range_values(0.0, 1.0, 0.4).unwrap(), [0.0, 0.4, 0.8]);
        assert!(range_values(0.0, 1.0, 0.0).is_err());
        assert!(range_values(0.0, 1.0, -1.0).is_err());
        assert!(range_values(0.0, 1e9, 1.0).is_err());
    }
}
